#include "core/mesh_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <tuple>

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
#include <tiny_obj_loader.h>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/error.hpp"
#include "core/mesh_frames.hpp"
#include "core/scene_validation.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

// uv beyond 2^14 step by 1/512 or more in float: a whole texel of a 512² texture.
constexpr float kMaxImportedUv = 16384.0f;

std::string lower_extension(std::string_view name) {
    std::string extension = fs::path(name).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return extension;
}

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
    throw Error(fmt::format("mesh file '{}': {}", path.string(), what));
}

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// --- OBJ -----------------------------------------------------------------------------------

Mesh read_obj(const fs::path& path, ImportedAttributes& given) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    config.mtl_search_path = "";  // materials come from --material, not the .mtl
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path.string(), config)) {
        std::string error = reader.Error();
        error.erase(std::remove(error.begin(), error.end(), '\n'), error.end());
        fail(path, error.empty() ? "cannot be read as OBJ" : error);
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    Mesh mesh;
    std::map<std::tuple<int, int, int>, unsigned> merged;  // (v, vt, vn) -> vertex
    bool any_normal = false;
    bool every_normal = true;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const std::vector<tinyobj::index_t>& indices = shape.mesh.indices;
        for (std::size_t corner = 0; corner + 2 < indices.size(); corner += 3) {
            glm::uvec3 triangle;
            for (int k = 0; k < 3; ++k) {
                const tinyobj::index_t& i = indices[corner + std::size_t(k)];
                if (i.texcoord_index < 0) {
                    fail(path, "a face has no texture coordinates (vt): a displacement needs uv");
                }
                const auto [it, added] =
                    merged.try_emplace({i.vertex_index, i.texcoord_index, i.normal_index},
                                       unsigned(mesh.vertices.size()));
                if (added) {
                    Vertex v;
                    const float* p = &attrib.vertices[3 * std::size_t(i.vertex_index)];
                    const float* t = &attrib.texcoords[2 * std::size_t(i.texcoord_index)];
                    v.position = glm::vec3(p[0], p[1], p[2]);
                    v.uv = glm::vec2(t[0], t[1]);
                    if (i.normal_index >= 0) {
                        const float* n = &attrib.normals[3 * std::size_t(i.normal_index)];
                        v.normal = glm::vec3(n[0], n[1], n[2]);
                        any_normal = true;
                    } else {
                        every_normal = false;
                    }
                    mesh.vertices.push_back(v);
                }
                triangle[k] = it->second;
            }
            mesh.triangles.push_back(triangle);
        }
    }
    if (any_normal && !every_normal) {
        fail(path, "some faces have normals (vn) and some have none; give all or none");
    }
    given.normals = any_normal;
    return mesh;
}

// --- glTF ----------------------------------------------------------------------------------

// Images are not decoded: the texture comes from --material.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
    return true;
}

// Accessor `index` as `components` floats per element (VEC2 2, VEC3 3, VEC4 4).
std::vector<float> read_floats(const tinygltf::Model& model, int index, int components,
                               const fs::path& path, const char* what) {
    if (index < 0 || index >= int(model.accessors.size())) {
        fail(path, fmt::format("{}: no accessor {}", what, index));
    }
    const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT ||
        tinygltf::GetNumComponentsInType(std::uint32_t(a.type)) != components) {
        fail(path, fmt::format("{} is not {} floats per vertex (normalized integers and other "
                               "types are not read)",
                               what, components));
    }
    if (a.sparse.isSparse || a.bufferView < 0 || a.bufferView >= int(model.bufferViews.size())) {
        fail(path, fmt::format("{}: sparse or bufferless accessors are not read", what));
    }
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(a.bufferView)];
    const tinygltf::Buffer& buffer = model.buffers[std::size_t(view.buffer)];
    const std::size_t element = sizeof(float) * std::size_t(components);
    const std::size_t stride = view.byteStride > 0 ? view.byteStride : element;
    const std::size_t start = view.byteOffset + a.byteOffset;
    if (a.count > 0 &&
        (stride < element || start + stride * (a.count - 1) + element >
                                 std::min(buffer.data.size(), view.byteOffset + view.byteLength))) {
        fail(path, fmt::format("{}: the accessor runs past its buffer", what));
    }
    std::vector<float> out(a.count * std::size_t(components));
    for (std::size_t i = 0; i < a.count; ++i) {
        std::memcpy(&out[i * std::size_t(components)], &buffer.data[start + i * stride], element);
    }
    return out;
}

std::vector<unsigned> read_indices(const tinygltf::Model& model, int index, std::size_t vertices,
                                   const fs::path& path) {
    std::vector<unsigned> out;
    if (index < 0) {
        for (std::size_t i = 0; i < vertices; ++i) {
            out.push_back(unsigned(i));
        }
        return out;
    }
    const tinygltf::Accessor& a = model.accessors.at(std::size_t(index));
    const int size = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                     : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                     : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                                 : 0;
    if (size == 0 || a.type != TINYGLTF_TYPE_SCALAR || a.bufferView < 0 ||
        a.bufferView >= int(model.bufferViews.size())) {
        fail(path, "indices are not unsigned integers in a buffer");
    }
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(a.bufferView)];
    const tinygltf::Buffer& buffer = model.buffers[std::size_t(view.buffer)];
    const std::size_t start = view.byteOffset + a.byteOffset;
    if (start + a.count * std::size_t(size) > buffer.data.size()) {
        fail(path, "the indices run past their buffer");
    }
    for (std::size_t i = 0; i < a.count; ++i) {
        std::uint32_t value = 0;
        std::memcpy(&value, &buffer.data[start + i * std::size_t(size)], std::size_t(size));
        if (value >= vertices) {
            fail(path,
                 fmt::format("index {} is beyond the primitive's {} vertices", value, vertices));
        }
        out.push_back(value);
    }
    return out;
}

glm::mat4 node_matrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) {
            m[i / 4][i % 4] = float(node.matrix[std::size_t(i)]);  // column-major, as glTF
        }
        return m;
    }
    glm::mat4 m(1.0f);
    if (node.translation.size() == 3) {
        m = glm::translate(
            m, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (node.rotation.size() == 4) {  // x, y, z, w
        m *= glm::mat4_cast(glm::quat(float(node.rotation[3]), float(node.rotation[0]),
                                      float(node.rotation[1]), float(node.rotation[2])));
    }
    if (node.scale.size() == 3) {
        m = glm::scale(m, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
    }
    return m;
}

// Appends the triangle primitives of glTF mesh `index`, placed by `world`.
void append_gltf_mesh(const tinygltf::Model& model, int index, const glm::mat4& world,
                      const fs::path& path, Mesh& mesh, ImportedAttributes& given, bool& first) {
    const glm::mat3 linear(world);
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
    const bool mirrored = glm::determinant(linear) < 0.0f;
    for (const tinygltf::Primitive& p : model.meshes.at(std::size_t(index)).primitives) {
        if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES) {
            continue;  // points, lines, strips: not a surface to displace
        }
        const auto attribute = [&](const char* name) {
            const auto it = p.attributes.find(name);
            return it == p.attributes.end() ? -1 : it->second;
        };
        if (attribute("TEXCOORD_0") < 0) {
            fail(path, "a primitive has no TEXCOORD_0: a displacement needs uv");
        }
        const std::vector<float> positions =
            read_floats(model, attribute("POSITION"), 3, path, "POSITION");
        const std::size_t count = positions.size() / 3;
        const std::vector<float> uvs =
            read_floats(model, attribute("TEXCOORD_0"), 2, path, "TEXCOORD_0");
        const bool normals = attribute("NORMAL") >= 0;
        const bool tangents = normals && attribute("TANGENT") >= 0;
        const std::vector<float> n =
            normals ? read_floats(model, attribute("NORMAL"), 3, path, "NORMAL") : positions;
        const std::vector<float> t =
            tangents ? read_floats(model, attribute("TANGENT"), 4, path, "TANGENT")
                     : std::vector<float>(count * 4, 0.0f);
        if (uvs.size() / 2 != count || n.size() / 3 != count || t.size() / 4 != count) {
            fail(path, "a primitive's attributes have different vertex counts");
        }
        // One rule for the whole file: the frames are estimated where any primitive lacks them.
        given.normals = first ? normals : given.normals && normals;
        given.tangents = first ? tangents : given.tangents && tangents;
        first = false;
        const unsigned base = unsigned(mesh.vertices.size());
        for (std::size_t i = 0; i < count; ++i) {
            Vertex v;
            v.position = glm::vec3(world * glm::vec4(positions[3 * i], positions[3 * i + 1],
                                                     positions[3 * i + 2], 1.0f));
            v.uv = glm::vec2(uvs[2 * i], 1.0f - uvs[2 * i + 1]);  // glTF's v runs down
            v.normal = normal_matrix * glm::vec3(n[3 * i], n[3 * i + 1], n[3 * i + 2]);
            v.tangent = linear * glm::vec3(t[4 * i], t[4 * i + 1], t[4 * i + 2]);
            // Flipping v flips the bitangent; a mirroring node flips it once more.
            v.bitangent_sign =
                (t[4 * i + 3] < 0.0f ? -1.0f : 1.0f) * -1.0f * (mirrored ? -1.0f : 1.0f);
            mesh.vertices.push_back(v);
        }
        const std::vector<unsigned> indices = read_indices(model, p.indices, count, path);
        for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
            // A mirroring transform turns counter-clockwise faces clockwise (glTF 2.0, 3.7.4).
            mesh.triangles.emplace_back(base + indices[i], base + indices[i + (mirrored ? 2 : 1)],
                                        base + indices[i + (mirrored ? 1 : 2)]);
        }
    }
}

Mesh read_gltf(const fs::path& path, ImportedAttributes& given) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skip_image, nullptr);
    tinygltf::Model model;
    std::string error, warning;
    const bool ok = lower_extension(path.string()) == ".glb"
                        ? loader.LoadBinaryFromFile(&model, &error, &warning, path.string())
                        : loader.LoadASCIIFromFile(&model, &error, &warning, path.string());
    if (!ok) {
        std::replace(error.begin(), error.end(), '\n', ' ');
        fail(path, error.empty() ? "cannot be read as glTF" : error);
    }
    Mesh mesh;
    bool first = true;
    const std::function<void(int, const glm::mat4&, int)> visit =
        [&](int node, const glm::mat4& parent, int depth) {
            if (node < 0 || node >= int(model.nodes.size()) || depth > 64) {
                fail(path, "a node is out of range or the node tree is deeper than 64 (a cycle?)");
            }
            const tinygltf::Node& n = model.nodes[std::size_t(node)];
            const glm::mat4 world = parent * node_matrix(n);
            if (n.mesh >= 0) {
                append_gltf_mesh(model, n.mesh, world, path, mesh, given, first);
            }
            for (const int child : n.children) {
                visit(child, world, depth + 1);
            }
        };
    if (!model.scenes.empty()) {
        const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
        for (const int node : model.scenes.at(std::size_t(scene)).nodes) {
            visit(node, glm::mat4(1.0f), 0);
        }
    } else {
        for (int m = 0; m < int(model.meshes.size()); ++m) {
            append_gltf_mesh(model, m, glm::mat4(1.0f), path, mesh, given, first);
        }
    }
    return mesh;
}

}  // namespace

bool is_mesh_file(std::string_view name) {
    const std::string extension = lower_extension(name);
    return extension == ".obj" || extension == ".gltf" || extension == ".glb";
}

Mesh import_mesh(const fs::path& path) {
    if (!fs::is_regular_file(path)) {
        fail(path, "no such file");
    }
    ImportedAttributes given;
    Mesh mesh =
        lower_extension(path.string()) == ".obj" ? read_obj(path, given) : read_gltf(path, given);
    if (mesh.triangles.empty()) {
        fail(path, "has no triangles");
    }
    for (const Vertex& v : mesh.vertices) {
        if (!finite(v.position) || !std::isfinite(v.uv.x) || !std::isfinite(v.uv.y) ||
            !finite(v.normal) || !finite(v.tangent)) {
            fail(path, "a vertex has a non-finite position, uv, normal or tangent");
        }
        // Within the scene's coordinate bound (core/scene_validation.hpp), uv within what a
        // float resolves to a texel of a large texture.
        if (glm::any(glm::greaterThan(glm::abs(v.position), glm::vec3(kMaxCoordinate))) ||
            std::fabs(v.uv.x) > kMaxImportedUv || std::fabs(v.uv.y) > kMaxImportedUv) {
            fail(path, fmt::format("a vertex lies beyond {:g} world units or its uv beyond {:g}",
                                   kMaxCoordinate, kMaxImportedUv));
        }
        // A zero normal, or a tangent along its normal, is no frame: estimate them all.
        given.normals = given.normals && glm::length(v.normal) > 0.0f;
        given.tangents = given.tangents && given.normals &&
                         glm::length(glm::cross(v.normal, v.tangent)) >
                             1e-6f * glm::length(v.normal) * glm::length(v.tangent);
    }
    for (Vertex& v : mesh.vertices) {
        if (given.normals) {
            v.normal = glm::normalize(v.normal);
        }
        if (given.tangents) {
            v.tangent = glm::normalize(v.tangent - v.normal * glm::dot(v.normal, v.tangent));
        }
    }
    try {
        complete_imported_frames(mesh, given);
    } catch (const Error& e) {
        fail(path, e.what());
    }
    return mesh;
}

}  // namespace parallax

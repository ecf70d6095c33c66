// Mesh files the import tests write: a latitude-longitude unit sphere as Wavefront OBJ (with or
// without normals, with a uv period that may not wrap at the seam) and as glTF 2.0 with
// normals and tangents in an embedded base64 buffer, so the tests know every exact value.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/glm_config.hpp"

namespace parallax::testing {

// Vertex (i, j) of a columns x rows latitude-longitude unit sphere: i around from +z towards
// +x, j from the south pole (-y) to the north; u = i / columns * u_period, v = j / rows.
struct SpherePoint {
    glm::vec3 position;
    glm::vec2 uv;
};

// The seam's copies (i = 0 and columns) and each pole's have bit-identical positions, as an
// exporter writes them.
inline SpherePoint sphere_point(int i, int j, int columns, int rows, float u_period) {
    const double phi = 2.0 * std::numbers::pi * (i % columns) / columns;
    const double theta = std::numbers::pi * j / rows;  // from the south pole
    glm::vec3 p(float(std::sin(theta) * std::sin(phi)), float(-std::cos(theta)),
                float(std::sin(theta) * std::cos(phi)));
    if (j == 0 || j == rows) {
        p = glm::vec3(0.0f, j == 0 ? -1.0f : 1.0f, 0.0f);
    }
    return {p, glm::vec2(float(i) / float(columns) * u_period, float(j) / float(rows))};
}

// The triangles of the grid, counter-clockwise from outside (dP/du x dP/dv points out), none
// degenerate: at the poles, where a quad's two corners coincide, one triangle of it.
inline std::vector<glm::uvec3> sphere_triangles(int columns, int rows) {
    std::vector<glm::uvec3> t;
    const auto index = [&](int i, int j) { return unsigned(j * (columns + 1) + i); };
    for (int j = 0; j < rows; ++j) {
        for (int i = 0; i < columns; ++i) {
            if (j > 0) {
                t.emplace_back(index(i, j), index(i + 1, j), index(i + 1, j + 1));
            }
            if (j + 1 < rows) {
                t.emplace_back(index(i, j), index(i + 1, j + 1), index(i, j + 1));
            }
        }
    }
    return t;
}

inline void write_obj_sphere(const std::filesystem::path& path, int columns, int rows, bool normals,
                             float u_period = 1.0f) {
    std::ofstream out(path);
    out << "# unit sphere, " << columns << " x " << rows << "\n";
    for (int j = 0; j <= rows; ++j) {
        for (int i = 0; i <= columns; ++i) {
            const SpherePoint s = sphere_point(i, j, columns, rows, u_period);
            out.precision(9);  // floats round-trip: the seam's copies stay equal
            out << "v " << s.position.x << " " << s.position.y << " " << s.position.z << "\n";
            out << "vt " << s.uv.x << " " << s.uv.y << "\n";
            if (normals) {
                out << "vn " << s.position.x << " " << s.position.y << " " << s.position.z << "\n";
            }
        }
    }
    for (const glm::uvec3& t : sphere_triangles(columns, rows)) {
        out << "f";
        for (int k = 0; k < 3; ++k) {
            const unsigned i = t[k] + 1;
            out << " " << i << "/" << i;
            if (normals) {
                out << "/" << i;
            }
        }
        out << "\n";
    }
}

inline std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const unsigned a = bytes[i];
        const unsigned b = i + 1 < bytes.size() ? bytes[i + 1] : 0;
        const unsigned c = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const unsigned n = (a << 16) | (b << 8) | c;
        out += table[(n >> 18) & 63];
        out += table[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? table[n & 63] : '=';
    }
    return out;
}

// The sphere as glTF 2.0: POSITION, NORMAL, TANGENT and TEXCOORD_0, uint32 indices, one node
// scaled by `scale` and moved by `offset`; `binary` gets the buffer, and the JSON names it by
// `buffer_uri` (empty: the .glb's own BIN chunk). glTF's v runs down the image, so the file's
// texcoord is (u, 1 - v) and its bitangent N x T * w must point south: w = -1.
inline std::string gltf_sphere_json(int columns, int rows, float scale, glm::vec3 offset,
                                    std::vector<unsigned char>& binary,
                                    const std::string& buffer_uri) {
    std::vector<float> positions, normals, tangents, uvs;
    for (int j = 0; j <= rows; ++j) {
        for (int i = 0; i <= columns; ++i) {
            const SpherePoint s = sphere_point(i, j, columns, rows, 1.0f);
            positions.insert(positions.end(), {s.position.x, s.position.y, s.position.z});
            normals.insert(normals.end(), {s.position.x, s.position.y, s.position.z});
            const double phi = 2.0 * std::numbers::pi * i / columns;
            tangents.insert(tangents.end(),
                            {float(std::cos(phi)), 0.0f, float(-std::sin(phi)), -1.0f});
            uvs.insert(uvs.end(), {s.uv.x, 1.0f - s.uv.y});
        }
    }
    std::vector<std::uint32_t> indices;
    for (const glm::uvec3& t : sphere_triangles(columns, rows)) {
        indices.insert(indices.end(), {t.x, t.y, t.z});
    }
    binary.clear();
    const auto append = [&](const void* data, std::size_t size) {
        const std::size_t at = binary.size();
        binary.resize(at + size);
        std::memcpy(&binary[at], data, size);
        return at;
    };
    const std::size_t p = append(positions.data(), positions.size() * 4);
    const std::size_t n = append(normals.data(), normals.size() * 4);
    const std::size_t t = append(tangents.data(), tangents.size() * 4);
    const std::size_t u = append(uvs.data(), uvs.size() * 4);
    const std::size_t x = append(indices.data(), indices.size() * 4);
    const std::size_t count = positions.size() / 3;
    const auto view = [&](std::size_t at, std::size_t length) {
        return "{\"buffer\": 0, \"byteOffset\": " + std::to_string(at) +
               ", \"byteLength\": " + std::to_string(length) + "}";
    };
    const auto accessor = [&](int view_index, int component, std::size_t elements,
                              const char* type) {
        return "{\"bufferView\": " + std::to_string(view_index) +
               ", \"componentType\": " + std::to_string(component) +
               ", \"count\": " + std::to_string(elements) + ", \"type\": \"" + type + "\"}";
    };
    std::ostringstream out;
    out << "{\"asset\": {\"version\": \"2.0\"}, \"scene\": 0, \"scenes\": [{\"nodes\": [0]}],\n"
        << "\"nodes\": [{\"mesh\": 0, \"scale\": [" << scale << ", " << scale << ", " << scale
        << "], \"translation\": [" << offset.x << ", " << offset.y << ", " << offset.z << "]}],\n"
        << "\"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 0, \"NORMAL\": 1, "
           "\"TANGENT\": 2, \"TEXCOORD_0\": 3}, \"indices\": 4}]}],\n"
        << "\"buffers\": [{\"byteLength\": " << binary.size()
        << (buffer_uri.empty() ? "" : ", \"uri\": \"" + buffer_uri + "\"") << "}],\n"
        << "\"bufferViews\": [" << view(p, positions.size() * 4) << ", "
        << view(n, normals.size() * 4) << ", " << view(t, tangents.size() * 4) << ", "
        << view(u, uvs.size() * 4) << ", " << view(x, indices.size() * 4) << "],\n"
        << "\"accessors\": [" << accessor(0, 5126, count, "VEC3") << ", "
        << accessor(1, 5126, count, "VEC3") << ", " << accessor(2, 5126, count, "VEC4") << ", "
        << accessor(3, 5126, count, "VEC2") << ", " << accessor(4, 5125, indices.size(), "SCALAR")
        << "]}\n";
    return out.str();
}

// The sphere as a .gltf, its buffer embedded as a base64 data URI.
inline void write_gltf_sphere(const std::filesystem::path& path, int columns, int rows,
                              float scale = 1.0f, glm::vec3 offset = glm::vec3(0.0f)) {
    std::vector<unsigned char> binary;
    std::vector<unsigned char> ignored;
    gltf_sphere_json(columns, rows, scale, offset, binary, "");  // the bytes, for the URI
    std::ofstream(path) << gltf_sphere_json(
        columns, rows, scale, offset, ignored,
        "data:application/octet-stream;base64," + base64(binary));
}

// The sphere as a .glb: the 12-byte header, the JSON chunk (padded with spaces) and the BIN
// chunk (padded with zeros), each a multiple of 4 bytes (glTF 2.0, "Binary glTF Layout").
inline void write_glb_sphere(const std::filesystem::path& path, int columns, int rows) {
    std::vector<unsigned char> binary;
    std::string json = gltf_sphere_json(columns, rows, 1.0f, glm::vec3(0.0f), binary, "");
    json.resize((json.size() + 3) / 4 * 4, ' ');
    binary.resize((binary.size() + 3) / 4 * 4, 0);
    const auto u32 = [](std::ofstream& out, std::uint32_t v) {
        out.write(reinterpret_cast<const char*>(&v), 4);  // little-endian, as x86 is
    };
    std::ofstream out(path, std::ios::binary);
    u32(out, 0x46546C67u);  // "glTF"
    u32(out, 2u);
    u32(out, std::uint32_t(12 + 8 + json.size() + 8 + binary.size()));
    u32(out, std::uint32_t(json.size()));
    u32(out, 0x4E4F534Au);  // "JSON"
    out.write(json.data(), std::streamsize(json.size()));
    u32(out, std::uint32_t(binary.size()));
    u32(out, 0x004E4942u);  // "BIN\0"
    out.write(reinterpret_cast<const char*>(binary.data()), std::streamsize(binary.size()));
}

}  // namespace parallax::testing

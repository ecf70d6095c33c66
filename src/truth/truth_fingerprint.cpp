#include "truth/truth_fingerprint.hpp"

#include <fmt/format.h>

namespace parallax {
namespace {

void append(std::string& out, const std::string& clause) {
    out += (out.empty() ? "" : "; ") + clause;
}

template <typename T>
void compare(std::string& out, const char* what, const T& truth, const T& scene) {
    if (!(truth == scene)) {
        append(out, fmt::format("{} {} (truth) vs {}", what, truth, scene));
    }
}

}  // namespace

TruthFingerprint truth_fingerprint(const Scene& scene, const TruthOptions& options) {
    TruthFingerprint f;
    f.material_name = scene.material.name;
    f.material_hash = scene.material.hash;
    f.texture_size =
        glm::ivec2(scene.texture.levels.at(0).width, scene.texture.levels.at(0).height);
    f.mesh_name = scene.mesh.name;
    f.mesh_segments = scene.description.mesh_segments;
    f.mesh_vertices = scene.mesh.vertices.size();
    f.mesh_triangles = scene.mesh.triangles.size();
    f.model = scene.mesh.model;
    f.uv_transform = scene.uv_transform;
    f.depth_scale = scene.description.depth_scale;
    f.vertices_per_texel = options.vertices_per_texel;
    return f;
}

std::string fingerprint_differences(const TruthFingerprint& truth, const TruthFingerprint& scene) {
    std::string out;
    compare(out, "material", truth.material_name, scene.material_name);
    compare(out, "material hash", fmt::format("{:016x}", truth.material_hash),
            fmt::format("{:016x}", scene.material_hash));
    compare(out, "texture size", fmt::format("{}x{}", truth.texture_size.x, truth.texture_size.y),
            fmt::format("{}x{}", scene.texture_size.x, scene.texture_size.y));
    compare(out, "mesh", truth.mesh_name, scene.mesh_name);
    compare(out, "mesh segments", truth.mesh_segments, scene.mesh_segments);
    compare(out, "mesh vertices", truth.mesh_vertices, scene.mesh_vertices);
    compare(out, "mesh triangles", truth.mesh_triangles, scene.mesh_triangles);
    if (truth.model != scene.model) {
        append(out, "the model matrix differs");
    }
    if (truth.uv_transform != scene.uv_transform) {
        append(out, fmt::format("the uv transform differs (uv tiling {} (truth) vs {})",
                                truth.uv_transform[0][0], scene.uv_transform[0][0]));
    }
    compare(out, "depth scale", truth.depth_scale, scene.depth_scale);
    compare(out, "vertices per texel", truth.vertices_per_texel, scene.vertices_per_texel);
    return out;
}

}  // namespace parallax

// What a TruthScene was built from: everything that shapes the micro-mesh (material, mesh, uv
// tiling, depth scale, density), and nothing that does not (camera, light, image size,
// technique), so one truth serves every view of the same surface and render_truth can refuse a
// scene whose surface differs.
#pragma once

#include <cstdint>
#include <string>

#include "core/scene.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax {

struct TruthFingerprint {
    std::string material_name;
    std::uint64_t material_hash = 0;
    glm::ivec2 texture_size{0};  // level 0, texels
    std::string mesh_name;
    int mesh_segments = 0;
    std::size_t mesh_vertices = 0;  // with the triangle count, guards a mesh built by hand
    std::size_t mesh_triangles = 0;
    glm::mat4 model{1.0f};
    glm::mat3 uv_transform{1.0f};  // what uv_tiling became
    float depth_scale = 0.0f;      // uv units
    float vertices_per_texel = 0.0f;
};

TruthFingerprint truth_fingerprint(const Scene& scene, const TruthOptions& options);

// "" when equal; else one clause per differing field, e.g. "depth scale 0.05 (truth) vs 0.1".
std::string fingerprint_differences(const TruthFingerprint& truth, const TruthFingerprint& scene);

}  // namespace parallax

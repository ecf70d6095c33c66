// Triangle setup of the CPU rasterizer: a world-space triangle with its per-vertex varyings,
// clipped against the near plane in clip space, projected to the screen, back faces culled.
#pragma once

#include <cstdint>

#include <vector>

#include "core/glm_config.hpp"

namespace parallax {

// What the rasterizer interpolates (perspective-correct) across a triangle.
struct Varyings {
    glm::vec3 world_position;
    glm::vec3 normal;
    glm::vec3 tangent;
    glm::vec2 uv;
    float bitangent_sign = 1.0f;
    float uv_scale = 1.0f;  // world length of one uv unit
    glm::vec3 shape{0.0f};  // shape operator in the tangent frame, 1/uv units (mesh.hpp)
};

Varyings mix(const Varyings& a, const Varyings& b, float t);
// a * wa + b * wb + c * wc, for barycentric weights.
Varyings blend(const Varyings& a, const Varyings& b, const Varyings& c, glm::vec3 weights);

// Screen positions are snapped to 1/256 pixel, as GL rasterizers snap to sub-pixel precision,
// so that coverage can be decided exactly in integers (rasterizer.hpp, covers).
inline constexpr int kSubpixelBits = 8;
// Products of two snapped coordinates of a far off-screen vertex exceed 64 bits; g++ and clang
// have a 128-bit integer (__extension__: it is not ISO C++).
__extension__ typedef __int128 Int128;

struct ScreenTriangle {
    // Pixels, x right, y down; pixel (i, j) has its centre at (i + .5, j + .5). Interpolation
    // uses these, coverage the snapped `fixed` positions, as GL rasterizers (llvmpipe's among
    // them) snap for coverage but set up attribute interpolation in float.
    glm::vec2 screen[3];
    std::int64_t fixed[3][2];  // the same, rounded to 1/2^kSubpixelBits pixel
    float ndc_depth[3];        // z / w in [-1, 1]
    float inv_w[3];            // 1 / w, for perspective-correct weights
    Varyings varyings[3];
    float inv_area2;      // 1 / (twice the signed screen area)
    int source_triangle;  // index in the mesh
};

// Clips the triangle (clip-space positions) against the near plane z > -w, projects the pieces
// (at most two) onto a width x height screen and keeps the front-facing ones (counter-clockwise
// in normalised device coordinates), appending them to `out`.
void setup_triangle(const glm::vec4 clip[3], const Varyings varyings[3], int width, int height,
                    int source_triangle, std::vector<ScreenTriangle>& out);

}  // namespace parallax

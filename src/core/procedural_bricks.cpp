// "bricks": running-bond brickwork, 4 courses of 2 bricks per tile, every other course shifted
// by half a brick. Bricks are flat-topped (D near 1) with a rounded bevel down to recessed
// mortar joints (D about 0.2-0.3). All lengths below are in tile units (the tile is 1 x 1).
#include <algorithm>
#include <cmath>

#include "core/procedural_common.hpp"

namespace parallax::procedural {
namespace {

constexpr int kCourses = 4;
constexpr int kBricksPerCourse = 2;
constexpr float kCourseHeight = 1.0f / kCourses;
constexpr float kBrickLength = 1.0f / kBricksPerCourse;
constexpr float kMortarHalfWidth = 0.010f;  // joints are 0.02 wide: 10 px at 512
constexpr float kBevel = 0.018f;            // radius of the rounded brick edge
constexpr float kMortarLow = 0.20f;         // mortar D spans [kMortarLow, kMortarLow + 0.12]

// Distance from st to the border of its brick (inside the brick), with the corners rounded by
// the bevel radius so the bevel follows them; and the brick's identity within the tile.
struct BrickCoordinates {
    float edge_distance;
    int course;
    int brick;
};

BrickCoordinates brick_coordinates(glm::vec2 st) {
    const int course = std::min(int(st.y * kCourses), kCourses - 1);
    const float shift = course % 2 == 1 ? 0.5f : 0.0f;  // in bricks
    const float along = st.x * kBricksPerCourse + shift;
    const float fx = along - std::floor(along);
    const float fy = st.y * kCourses - float(course);
    const float dx = std::min(fx, 1.0f - fx) * kBrickLength;
    const float dy = std::min(fy, 1.0f - fy) * kCourseHeight;
    const float corner = kMortarHalfWidth + kBevel;
    const float ex = corner - dx;
    const float ey = corner - dy;
    const float edge =
        ex > 0.0f && ey > 0.0f ? corner - std::sqrt(ex * ex + ey * ey) : std::min(dx, dy);
    return {edge, course, wrap_index(int(std::floor(along)), kBricksPerCourse)};
}

glm::vec4 brick_texel(glm::vec2 st) {
    const BrickCoordinates b = brick_coordinates(st);
    // Worn, slightly irregular outlines: the edge distance wobbles by up to +-0.004.
    const float edge = b.edge_distance + (tile_fbm(st, 24, 3, 101) - 0.5f) * 0.008f;
    const float mortar_height = kMortarLow + 0.12f * tile_fbm(st, 48, 3, 202);
    if (edge < kMortarHalfWidth) {
        static const glm::vec3 kMortar = srgb(0.74f, 0.72f, 0.68f);
        return glm::vec4(kMortar * (0.85f + 0.3f * tile_fbm(st, 64, 3, 303)), mortar_height);
    }

    // Quarter-circle bevel: vertical where the brick leaves the mortar, flat on top.
    const float h = std::min((edge - kMortarHalfWidth) / kBevel, 1.0f);
    const float profile = std::sqrt(h * (2.0f - h));
    const float variation = random01(b.course, b.brick, 404);
    const float top = 1.0f - 0.03f * variation - 0.05f * tile_fbm(st, 16, 4, 505);
    const float height = mortar_height + (top - mortar_height) * profile;

    static const glm::vec3 kPalette[4] = {srgb(0.62f, 0.27f, 0.19f), srgb(0.55f, 0.22f, 0.16f),
                                          srgb(0.70f, 0.37f, 0.24f), srgb(0.50f, 0.26f, 0.20f)};
    const glm::vec3 base = kPalette[int(random01(b.course, b.brick, 606) * 4.0f)];
    const float brightness = 0.85f + 0.25f * random01(b.course, b.brick, 707);
    const float mottle = 0.8f + 0.4f * tile_fbm(st, 32, 4, 808);
    const glm::vec3 colour = base * brightness * mottle * (0.75f + 0.25f * profile);
    return glm::vec4(colour, height);
}

}  // namespace

ImageF generate_bricks(int size) {
    return render_tile(size, brick_texel);
}

}  // namespace parallax::procedural

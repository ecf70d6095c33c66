// A tiling that differs per axis (core/uv_tiling.hpp): the terms the renderers derive from the
// uv transform, and the shared code's map between the tangent frame and uv space, checked
// against the plane's world geometry worked out here (docs/conventions.md, "Tiling").
#include "core/uv_tiling.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/shared_code.hpp"

namespace parallax {
namespace {

glm::mat3 tiling(float u, float v) {
    glm::mat3 m(1.0f);
    m[0][0] = u;
    m[1][1] = v;
    return m;
}

TEST(UvTiling, TermsOfEqualAndOfDifferentAxes) {
    const UvTilingTerms same = uv_tiling_terms(tiling(3.0f, 3.0f));
    EXPECT_FLOAT_EQ(same.mean, 3.0f);
    // Exactly (1, 1): the shared code then leaves every direction as it is.
    EXPECT_EQ(same.aspect, glm::vec2(1.0f));
    EXPECT_FLOAT_EQ(same.shape_scale.x, 1.0f / 3.0f);
    EXPECT_FLOAT_EQ(same.shape_scale.z, 1.0f / 3.0f);

    const UvTilingTerms t = uv_tiling_terms(tiling(1.0f, 2.0f));
    EXPECT_FLOAT_EQ(t.mean, std::sqrt(2.0f));
    // A u unit spans 1 world unit, a v unit 1/2: over their geometric mean 1/sqrt(2).
    EXPECT_FLOAT_EQ(t.aspect.x, std::sqrt(2.0f));
    EXPECT_FLOAT_EQ(t.aspect.y, 1.0f / std::sqrt(2.0f));
    EXPECT_FLOAT_EQ(t.shape_scale.x, 2.0f / std::sqrt(2.0f));
    EXPECT_FLOAT_EQ(t.shape_scale.y, 1.0f / std::sqrt(2.0f));
    EXPECT_FLOAT_EQ(t.shape_scale.z, 0.5f / std::sqrt(2.0f));
}

// The plane (uv_scale 1: u = x + 1) tiled U x V: a u' unit is 1/U world, a v' unit 1/V, and the
// shell is depth_scale * s deep, s = 1 / sqrt(U V) (the geometric mean). A ray entering along
// tangent-frame direction d reaches the shell's bottom after a world offset d.xy * depth / -d.z,
// i.e. (U, V) times that in uv'. The technique's full_depth_offset of the uv-space view must be
// that offset: 1e-5 uv is float rounding of the two computations.
TEST(UvTiling, UvSpaceViewReachesTheWorldOffset) {
    const float depth_scale = 0.1f;
    for (const glm::vec2& repeat : {glm::vec2(1.0f, 2.0f), glm::vec2(4.0f, 0.5f)}) {
        const UvTilingTerms t = uv_tiling_terms(tiling(repeat.x, repeat.y));
        const float s = 1.0f / t.mean;
        for (const glm::vec3& to_eye : {glm::vec3(0.3f, 0.5f, 0.8f), glm::vec3(-0.9f, 0.2f, 0.1f),
                                        glm::vec3(0.0f, -0.99f, 0.05f)}) {
            const glm::vec3 view = glm::normalize(to_eye);
            const glm::vec3 uv_view = shader::uv_space_direction(view, t.aspect);
            const glm::vec2 technique = -glm::vec2(uv_view) / uv_view.z * depth_scale;
            const glm::vec2 world = -glm::vec2(view) * (depth_scale * s / view.z);
            const glm::vec2 expected = world * repeat;
            EXPECT_NEAR(technique.x, expected.x, 1e-5f * (1.0f + std::fabs(expected.x)));
            EXPECT_NEAR(technique.y, expected.y, 1e-5f * (1.0f + std::fabs(expected.y)));
        }
    }
}

// The ramp D = g . uv' on that plane is a world plane spanned by d/du' = (1/U, 0, g.x depth_scale
// s) and d/dv' = (0, 1/V, g.y depth_scale s) in the tangent frame; its normal is their cross
// product. Shading's normal (the height field's, mapped out of uv space) must be it: 1e-6 is
// float rounding of unit vectors.
TEST(UvTiling, ShadingNormalIsTheWorldNormal) {
    const float depth_scale = 0.2f;
    for (const glm::vec2& repeat : {glm::vec2(1.0f, 2.0f), glm::vec2(3.0f, 0.25f)}) {
        const UvTilingTerms t = uv_tiling_terms(tiling(repeat.x, repeat.y));
        const float s = 1.0f / t.mean;
        for (const glm::vec2& g : {glm::vec2(1.0f, 0.0f), glm::vec2(-2.0f, 3.0f)}) {
            const glm::vec3 du(1.0f / repeat.x, 0.0f, g.x * depth_scale * s);
            const glm::vec3 dv(0.0f, 1.0f / repeat.y, g.y * depth_scale * s);
            const glm::vec3 expected = glm::normalize(glm::cross(du, dv));
            const glm::vec3 n =
                shader::true_normal(shader::height_field_normal(g, depth_scale), t.aspect);
            for (int i = 0; i < 3; ++i) {
                EXPECT_NEAR(n[i], expected[i], 1e-6f) << i;
            }
        }
    }
}

}  // namespace
}  // namespace parallax

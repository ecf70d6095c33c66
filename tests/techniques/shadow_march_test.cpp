// The search techniques' shadow test (shaders/common/light_march.glsl, height_march_in_shadow)
// against closed forms: a flat field never shadows itself, a light below the tangent plane always
// shadows, a floor point in front of a full-height wall is shadowed exactly when the light ray
// reaches the wall before the top of the shell; and no input makes it read more than n - 1
// heights.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/shared_code.hpp"
#include "core/texture.hpp"

namespace parallax::shader {
namespace {

constexpr int kSize = 128;
constexpr double kPi = 3.14159265358979323846;

template <class F>
Texture2D field(F height) {
    ImageF image(kSize, kSize, 4, 0.5f);
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            image.at(x, kSize - 1 - y, 3) = height(x, y);
        }
    }
    return make_texture(image, Wrap::repeat);
}

vec3 light_from(double elevation_deg, double azimuth_deg) {
    const double e = elevation_deg * kPi / 180, a = azimuth_deg * kPi / 180;
    return vec3(float(std::cos(e) * std::cos(a)), float(std::cos(e) * std::sin(a)),
                float(std::sin(e)));
}

TechniqueParams params(float depth, int layers) {
    TechniqueParams p{};
    p.depth_scale = depth;
    p.min_layers = layers;
    p.max_layers = layers;
    return p;
}

bool in_shadow(const Texture2D& t, vec2 uv, float height, vec3 light, const TechniqueParams& p,
               int* fetches = nullptr) {
    TraceResult hit;
    hit.uv = uv;
    hit.height = height;
    hit.fetches = 0;
    hit.hit = true;
    int f = 0;
    const bool shadowed = height_march_in_shadow(sampler2D{&t}, BakedData{}, hit, light, p, f);
    if (fetches != nullptr) {
        *fetches = f;
    }
    return shadowed;
}

TEST(ShadowMarch, FlatFieldsAreLitAndLightsBelowTheHorizonShadow) {
    for (float c : {0.0f, 0.4f, 1.0f}) {
        const Texture2D flat = field([&](int, int) { return c; });
        for (double e : {90.0, 45.0, 10.0, 2.0}) {
            for (double a : {0.0, 100.0, 250.0}) {
                EXPECT_FALSE(
                    in_shadow(flat, vec2(0.3f, 0.6f), c, light_from(e, a), params(0.05f, 32)))
                    << c << " " << e;
            }
        }
        EXPECT_TRUE(in_shadow(flat, vec2(0.3f, 0.6f), c, vec3(1, 0, 0), params(0.05f, 32)));
        EXPECT_TRUE(
            in_shadow(flat, vec2(0.3f, 0.6f), c, light_from(-20.0, 0.0), params(0.05f, 32)));
    }
}

// A wall of full height over texels x in [64, 80) on a floor at 0: the bilinear field rises from
// 0 at x = 63 to 1 at x = 64 (texel centres), so it is above a height-0.5 ray from x = 63.5.
// A floor point at texel x0 < 63 with the light along +x at elevation e: the light ray gains
// height tan(e) / s per uv, so it meets the wall's slope at height about (63.5 - x0) / kSize *
// tan(e) / s, and is shadowed when that is below 1 - (its position on the slope), i.e. when the
// horizontal distance to the wall's foot, (63 - x0) / kSize, is below s / tan(e) (then the ray is
// still under the wall's top when it reaches the wall). Cases within 2 texels of that boundary
// are skipped (the slope and the layers blur it), every other case must match.
TEST(ShadowMarch, AWallShadowsTheFloorUpToItsShadowLength) {
    const Texture2D wall = field([](int x, int) { return x >= 64 && x < 80 ? 1.0f : 0.0f; });
    const float s = 0.05f;
    int checked = 0, shadowed_cases = 0;
    for (double e : {10.0, 20.0, 35.0, 60.0}) {
        const double reach = s / std::tan(e * kPi / 180) * kSize;  // texels of shadow
        for (int x0 = 0; x0 < 63; ++x0) {
            const double distance = 63.0 - x0;
            if (std::abs(distance - reach) < 2.0) {
                continue;
            }
            const vec2 uv((float(x0) + 0.5f) / kSize, 0.5f);
            const bool expected = distance < reach;
            EXPECT_EQ(in_shadow(wall, uv, 0.0f, light_from(e, 0.0), params(s, 256)), expected)
                << "elevation " << e << " x0 " << x0 << " shadow length " << reach;
            ++checked;
            shadowed_cases += expected;
        }
        // The light behind the point (away from the wall): nothing blocks it.
        EXPECT_FALSE(
            in_shadow(wall, vec2(60.5f / kSize, 0.5f), 0.0f, light_from(e, 180.0), params(s, 256)));
    }
    EXPECT_GT(shadowed_cases, 20);
    EXPECT_GT(checked - shadowed_cases, 20);
}

// Grazing, edge-on and below-horizon lights, heights and parameters out of range: finite, and at
// most n - 1 height fetches (n the clamped layer count), MAX_LAYERS - 1 in all.
TEST(ShadowMarch, EveryInputIsBounded) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const Texture2D noise = field([&](int, int) { return unit(rng); });
    const float nan = std::numeric_limits<float>::quiet_NaN();
    int most = 0;
    for (float s : {0.0f, 1e-6f, 0.05f, 10.0f}) {
        for (int layers : {-3, 0, 1, 32, 256, 100000}) {
            for (float h : {-1.0f, 0.0f, 0.5f, 1.0f, 2.0f, nan}) {
                for (double e : {90.0, 30.0, 1.0, 0.01, 0.0, -10.0}) {
                    TechniqueParams p = params(s, layers);
                    p.height_lod = 0.0f;
                    int fetches = 0;
                    in_shadow(noise, vec2(0.4f, 0.7f), h, light_from(e, 33.0), p, &fetches);
                    const int lo = std::clamp(layers, 1, MAX_LAYERS);
                    EXPECT_LE(fetches, std::max(lo - 1, 0)) << s << " " << layers << " " << h;
                    most = std::max(most, fetches);
                }
            }
        }
    }
    // The bound is reached: a point on a flat floor under a light straight up marches every layer.
    const Texture2D floor = field([](int, int) { return 0.0f; });
    int fetches = 0;
    EXPECT_FALSE(
        in_shadow(floor, vec2(0.4f, 0.7f), 0.0f, vec3(0, 0, 1), params(0.05f, 100000), &fetches));
    most = std::max(most, fetches);
    EXPECT_EQ(most, MAX_LAYERS - 1);
}

}  // namespace
}  // namespace parallax::shader

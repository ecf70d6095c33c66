// The exact searches (maxmip, cone, relaxed-cone) in a shell curved with the base surface
// (shaders/common/curved_shell.glsl, docs/techniques/silhouettes.md), through shader::trace as the
// CPU renderer calls it, with their real pyramid and cone maps. In the curved shell the view ray's
// height at depth fraction t is H(t) = 1 - t + c t^2 (c = s (w^T II w) / 2, w = -v.xy / v.z); the
// claim is the flat shell's: the answer is the ray's first point on the level-0 bilinear field,
// now along the parabola, and a ray that comes out through the top without meeting it misses.
// support/converged_ray.hpp's converged search, bent by the same c, is what they are held to, on
// random fields, one-texel posts and grates' walls, convex, concave and saddle bases, views down
// to 2°.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "core/shared_code.hpp"
#include "core/texture.hpp"
#include "support/converged_ray.hpp"
#include "support/exact_search_data.hpp"
#include "support/height_fields.hpp"

namespace parallax::shader {
namespace {

using testing::bent_view;
using testing::dvec2;
using testing::dvec3;
using testing::field;
using testing::kGraze;
using testing::view_from_angles;

constexpr Technique kExact[] = {Technique::maxmip, Technique::cone, Technique::relaxed_cone};

// c of the shader's shell_bend, in double, for the bent view.
double bend_of(vec3 view, float depth, vec3 shape) {
    const dvec3 v = bent_view(view);
    const double wx = -v.x / v.z, wy = -v.y / v.z;
    return 0.5 * depth * (shape.x * wx * wx + 2.0 * shape.y * wx * wy + shape.z * wy * wy);
}

TechniqueParams params(float depth, vec3 shape) {
    TechniqueParams p{};
    p.depth_scale = depth;
    p.silhouettes = 1;
    p.shape_ts = shape;
    return p;
}

// Hits where the converged search hits, to 1e-4 texel along the ray; misses where it misses. A
// graze is the one difference allowed, as on the flat shell (converged_ray.hpp): a ray that
// passes a top closer than float rounding may touch it in one and pass in the other. Then, where
// the technique went on (or missed), the field may not rise above the ray by more than kGraze
// before its answer (or before the ray's end); where it stopped early, its point is on the field.
TEST(CurvedShellExact, HitsAndMissesEqualTheConvergedSearch) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int rays = 0, misses = 0, grazes = 0;
    for (const auto& [name, material] : testing::thin_and_random_fields()) {
        const testing::ExactSearchData data(material);
        const TextureLevel& level = material.levels[0];
        const dvec2 size(level.width, level.height);
        for (const float depth : {0.05f, 0.2f}) {
            for (const double elevation : {60.0, 30.0, 15.0, 5.0, 2.0}) {
                for (int i = 0; i < 60; ++i) {
                    const vec3 v = view_from_angles(elevation, 360.0 * unit(rng));
                    const vec2 uv(6.0f * unit(rng) - 3.0f, 6.0f * unit(rng) - 3.0f);
                    // Principal curvatures up to 4 per uv either way (a sphere of the default
                    // mesh has 1.05) in a random frame: convex, concave and saddle bases.
                    const float k1 = 8.0f * unit(rng) - 4.0f, k2 = 8.0f * unit(rng) - 4.0f;
                    const float a = 6.2831853f * unit(rng);
                    const float cs = std::cos(a), sn = std::sin(a);
                    const vec3 shape(k1 * cs * cs + k2 * sn * sn, (k1 - k2) * cs * sn,
                                     k1 * sn * sn + k2 * cs * cs);
                    const double bend = bend_of(v, depth, shape);
                    const double stay = testing::shell_length(bend);
                    const dvec3 b = bent_view(v);
                    const dvec2 dc = -dvec2(b.x, b.y) / b.z * double(depth) * size;
                    const auto gap = [&](double t) {  // ray height over the field at t
                        return 1.0 - t + bend * t * t -
                               field(level, dvec2(uv) * size - 0.5 + dc * t);
                    };
                    const double expected = testing::converged_shell_hit(level, uv, v, depth, bend);
                    misses += expected < 0.0;
                    for (const Technique t : kExact) {
                        const TraceResult r = shader::trace(t, sampler2D{&material}, uv, v,
                                                            params(depth, shape), data.baked);
                        const std::string where =
                            std::string(technique_info(t).name) + " " + name + " depth " +
                            std::to_string(depth) + " at " + std::to_string(elevation) + "° c " +
                            std::to_string(bend) + ": " +
                            (r.hit ? "t " + std::to_string(r.depth) : std::string("miss")) +
                            ", converged " + std::to_string(expected);
                        ++rays;
                        const double reached = r.hit ? double(r.depth) : stay;
                        const double target = expected < 0.0 ? stay : expected;
                        if (r.hit == (expected >= 0.0) &&
                            std::abs(reached - target) * glm::length(dc) <= 1e-4) {
                            continue;
                        }
                        ++grazes;
                        if (r.hit) {
                            EXPECT_LE(std::abs(gap(r.depth)), kGraze) << where;
                        }
                        for (int k = 0; reached > target && k <= 1000; ++k) {
                            EXPECT_GE(gap(target + (reached - target) * k / 1000.0), -kGraze)
                                << where << ": passed over the field";
                        }
                    }
                }
            }
        }
    }
    std::printf("%d rays, %d grazes; %d of %d converged rays miss\n", rays, grazes, misses,
                rays / 3);
    EXPECT_EQ(rays, 3 * 4 * 2 * 5 * 60);
    EXPECT_GT(misses, rays / 3 / 20) << "the bases must cut silhouettes";
    EXPECT_LE(grazes, rays / 500) << "grazes are float rounding: a handful at most";
}

}  // namespace
}  // namespace parallax::shader

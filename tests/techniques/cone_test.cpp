// `cone` and `relaxed-cone` (shaders/techniques/cone.glsl, relaxed_cone.glsl) with their real
// cone maps and pyramid, through parallax::shader::trace as the CPU renderer calls it: their hit
// equals the converged search of the bilinear field to 1e-4 texel on random fields, odd sizes,
// one-texel posts and walls, views down to 2° and unwrapped uvs (support/converged_ray.hpp, the
// check maxmip passes too); every input the robustness test gives the other techniques ends
// finite, on the ray, within the bound; cone agrees with maxmip and relaxed-cone with cone on the
// built-in materials; over open floor cone's cones skip cells; straight down both read one cone
// and one cell.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/procedural_common.hpp"
#include "core/shared_code.hpp"
#include "core/texture.hpp"
#include "support/converged_ray.hpp"
#include "support/exact_search_data.hpp"
#include "support/height_fields.hpp"

namespace parallax::shader {
namespace {

using testing::field;
using testing::height_texture;
using testing::view_from_angles;

// cone reads the cone map and, for the cells it tests, the max pyramid's level 0; relaxed-cone
// the relaxed cone map and the same pyramid.
using Cones = testing::ExactSearchData;

TechniqueParams params(float depth) {
    TechniqueParams p{};
    p.depth_scale = depth;
    return p;
}

// At most MAX_CONE_STEPS steps of one or two reads (a cone, then the cell's corners); relaxed-cone
// one halving more.
constexpr int kMostFetches = 2 * MAX_CONE_STEPS;
constexpr int kMostRelaxedFetches = 2 * MAX_CONE_STEPS + MAX_RELAXED_HALVINGS;

// Each step leaves its cell: the bound is met only where the ray crosses more than
// MAX_CONE_STEPS cells.
TEST(Cone, HitEqualsTheConvergedSearchOnRandomFieldsAndViews) {
    const int grazes = testing::expect_converged_hits(Technique::cone, kMostFetches,
                                                      [](const Texture2D& m) { return Cones(m); });
    EXPECT_LE(grazes, 7200 / 500) << "grazes are float rounding: a handful at most";
}

TEST(Cone, EveryInputEndsFiniteOnTheRayWithinTheBound) {
    testing::expect_finite_on_the_ray(Technique::cone, kMostFetches,
                                      [](const Texture2D& m) { return Cones(m); });
}

TEST(RelaxedCone, HitEqualsTheConvergedSearchOnRandomFieldsAndViews) {
    const int grazes = testing::expect_converged_hits(Technique::relaxed_cone, kMostRelaxedFetches,
                                                      [](const Texture2D& m) { return Cones(m); });
    EXPECT_LE(grazes, 7200 / 500) << "grazes are float rounding: a handful at most";
}

TEST(RelaxedCone, EveryInputEndsFiniteOnTheRayWithinTheBound) {
    testing::expect_finite_on_the_ray(Technique::relaxed_cone, kMostRelaxedFetches,
                                      [](const Texture2D& m) { return Cones(m); });
}

// The built-in materials, where both claim the exact hit: cone's equals maxmip's to 1e-3 texel
// (both round in float, along different paths), at a handful of fetches. The first ray is one
// whose jump landed, in float, on its own cell's face: it read that cell's cone until the bound
// and answered 5 texels early, before the landing point's cell was found by index.
TEST(Cone, AgreesWithMaxmipOnTheBuiltInMaterials) {
    const Texture2D bricks = make_texture(procedural::generate_bricks(512));
    const Cones bricks_cones(bricks);
    const vec2 uv(0.978174865f, 0.229439646f);
    const vec3 v(0.962827027f, -0.0773098767f, 0.258819044f);
    const TraceResult landed =
        trace(Technique::cone, sampler2D{&bricks}, uv, v, params(0.05f), bricks_cones.baked);
    const TraceResult exact =
        trace(Technique::maxmip, sampler2D{&bricks}, uv, v, params(0.05f), bricks_cones.baked);
    EXPECT_LT(length(landed.uv - exact.uv) * 512.0f, 1e-3f);
    EXPECT_LT(landed.fetches, 100);
    std::mt19937 rng(6);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (ImageF (*generate)(int) : {procedural::generate_grates, procedural::generate_bricks,
                                    procedural::generate_spikes, procedural::generate_cobbles}) {
        const Texture2D material = make_texture(generate(256));
        const Cones cones(material);
        for (double elevation : {30.0, 15.0, 5.0}) {
            for (int i = 0; i < 1000; ++i) {
                const vec2 at(unit(rng), unit(rng));
                const vec3 view = view_from_angles(elevation, 360.0 * unit(rng));
                const TraceResult a = trace(Technique::cone, sampler2D{&material}, at, view,
                                            params(0.05f), cones.baked);
                const TraceResult b = trace(Technique::maxmip, sampler2D{&material}, at, view,
                                            params(0.05f), cones.baked);
                ASSERT_LT(length(a.uv - b.uv) * 256.0f, 1e-3f) << elevation << "° ray " << i;
                ASSERT_LT(a.fetches, 200) << elevation << "° ray " << i;
            }
        }
    }
}

// The built-in materials, where both claim the exact hit: relaxed-cone's equals cone's to 1e-3
// texel (both round in float, along different paths); the mean reads of each are printed.
TEST(RelaxedCone, AgreesWithConeOnTheBuiltInMaterials) {
    std::mt19937 rng(6);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (ImageF (*generate)(int) : {procedural::generate_grates, procedural::generate_bricks,
                                    procedural::generate_spikes, procedural::generate_cobbles}) {
        const Texture2D material = make_texture(generate(256));
        const Cones cones(material);
        for (double elevation : {30.0, 15.0, 5.0}) {
            double relaxed_reads = 0.0;
            double cone_reads = 0.0;
            for (int i = 0; i < 1000; ++i) {
                const vec2 at(unit(rng), unit(rng));
                const vec3 view = view_from_angles(elevation, 360.0 * unit(rng));
                const TraceResult a = trace(Technique::relaxed_cone, sampler2D{&material}, at, view,
                                            params(0.05f), cones.baked);
                const TraceResult b = trace(Technique::cone, sampler2D{&material}, at, view,
                                            params(0.05f), cones.baked);
                ASSERT_LT(length(a.uv - b.uv) * 256.0f, 1e-3f) << elevation << "° ray " << i;
                ASSERT_LT(a.fetches, 200) << elevation << "° ray " << i;
                relaxed_reads += a.fetches;
                cone_reads += b.fetches;
            }
            std::printf("%.0f°: relaxed-cone %.2f reads, cone %.2f\n", elevation,
                        relaxed_reads / 1000, cone_reads / 1000);
        }
    }
}

// One post on a 64² floor at 0, seen from 30° at depth 0.2: a ray from the top runs 22 cells
// before it reaches the floor. Far from the post the cones are wide, so the trace reads fewer
// cells than it crosses: at most half as many reads, on average over the tile.
TEST(Cone, ConesSkipTheOpenFloor) {
    const Texture2D floor =
        height_texture(64, [](int x, int y) { return x == 40 && y == 40 ? 1.0f : 0.0f; });
    const Cones cones(floor);
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    double reads = 0.0;
    const int rays = 400;
    for (int i = 0; i < rays; ++i) {
        const TraceResult r =
            trace(Technique::cone, sampler2D{&floor}, vec2(unit(rng), unit(rng)),
                  view_from_angles(30.0, 360.0 * unit(rng)), params(0.2f), cones.baked);
        reads += r.fetches;
    }
    const double cells = 64 * 0.2 / std::tan(30.0 * testing::kPi / 180.0);
    std::printf("mean reads %.2f over a run of %.1f cells\n", reads / rays, cells);
    EXPECT_LT(reads / rays, cells / 2);
}

// Straight down the ray never leaves its cell: one read of the cone takes it to the cell's
// largest corner, one of the corners gives the exact height.
TEST(Cone, StraightDownReadsOneConeAndOneCell) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const Texture2D noise = height_texture(16, [&](int, int) { return unit(rng); });
    const Cones cones(noise);
    for (int i = 0; i < 100; ++i) {
        const vec2 uv(unit(rng), unit(rng));
        for (const Technique t : {Technique::cone, Technique::relaxed_cone}) {
            const TraceResult r =
                trace(t, sampler2D{&noise}, uv, vec3(0, 0, 1), params(0.1f), cones.baked);
            EXPECT_EQ(r.fetches, 2);
            EXPECT_NEAR(r.height, field(noise.levels[0], dvec2(uv) * 16.0 - 0.5), 1e-6);
        }
    }
}

}  // namespace
}  // namespace parallax::shader

// The distance bake (src/bake/distance_transform.hpp, distance_bake.hpp): the periodic
// Felzenszwalb-Huttenlocher transform equals brute force (exactly for integer samples), the
// volume equals a brute-force distance to the hull on random small fields, it wraps (a shifted
// material gives the shifted volume, bit for bit), quantization never rounds a distance up, and
// the bound the shaders take from it (distance_bound: trilinear sample minus the margin) never
// lets a step enter the bilinear solid, on random fields and on one-texel walls.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "bake/distance_bake.hpp"
#include "bake/distance_textures.hpp"
#include "bake/distance_transform.hpp"
#include "core/error.hpp"
#include "core/procedural_materials.hpp"
#include "core/shared_code.hpp"

namespace parallax {
namespace {

int wrapped_gap(int a, int b, int n) {
    const int d = std::abs(a - b) % n;
    return std::min(d, n - d);
}

// min over q and its copies of s^2 (p - q)^2 + f(q), term by term.
std::vector<double> brute_force_1d(const std::vector<double>& f, double s) {
    const int n = int(f.size());
    std::vector<double> out(f.size());
    for (int p = 0; p < n; ++p) {
        double best = INFINITY;
        for (int q = 0; q < n; ++q) {
            const double d = double(wrapped_gap(p, q, n));
            best = std::min(best, s * s * d * d + f[std::size_t(q)]);
        }
        out[std::size_t(p)] = best;
    }
    return out;
}

std::vector<double> brute_force_2d(const std::vector<double>& f, int w, int h, double sx,
                                   double sy) {
    std::vector<double> out(f.size());
    for (int py = 0; py < h; ++py) {
        for (int px = 0; px < w; ++px) {
            double best = INFINITY;
            for (int qy = 0; qy < h; ++qy) {
                for (int qx = 0; qx < w; ++qx) {
                    const double dx = sx * wrapped_gap(px, qx, w);
                    const double dy = sy * wrapped_gap(py, qy, h);
                    best = std::min(best, dx * dx + dy * dy + f[std::size_t(qy * w + qx)]);
                }
            }
            out[std::size_t(py * w + px)] = best;
        }
    }
    return out;
}

TEST(DistanceTransform, IntegerSamplesEqualBruteForceExactly) {
    // With integer samples and spacing 1 every term is an integer computed exactly, and the
    // envelope's boundaries are rationals too far from the samples for rounding to pick a wrong
    // parabola: the transform must equal brute force bit for bit. Sizes 1 to 23, odd and even,
    // values from 0 to far above n^2 (parabolas that never win).
    std::mt19937 rng(7);
    DistanceTransformScratch scratch;
    for (int n = 1; n <= 23; ++n) {
        for (int trial = 0; trial < 20; ++trial) {
            std::uniform_int_distribution<int> value(0, trial % 2 ? 4 : 4 * n * n);
            std::vector<double> f(static_cast<std::size_t>(n));
            for (double& x : f) {
                x = double(value(rng));
            }
            std::vector<double> out(f.size());
            periodic_distance_transform_1d(f, 1.0, out, scratch);
            EXPECT_EQ(out, brute_force_1d(f, 1.0)) << "n " << n << " trial " << trial;
        }
    }
    for (const auto& [w, h] : {std::pair{1, 1}, std::pair{7, 5}, std::pair{16, 9}}) {
        std::vector<double> f(std::size_t(w * h));
        std::uniform_int_distribution<int> value(0, 30);
        for (double& x : f) {
            x = double(value(rng));
        }
        std::vector<double> grid = f;
        periodic_distance_transform_2d(grid, w, h, 1.0, 1.0, scratch);
        EXPECT_EQ(grid, brute_force_2d(f, w, h, 1.0, 1.0)) << w << " x " << h;
    }
}

TEST(DistanceTransform, RealSamplesAndAnisotropicSpacingMatchBruteForce) {
    // Real samples: the same terms, but a boundary may fall within rounding of a sample, where
    // the envelope may read a neighbour whose term is larger by a few ulps: 1e-12 relative.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> value(0.0, 1.0);
    DistanceTransformScratch scratch;
    const int w = 13, h = 8;
    for (int trial = 0; trial < 10; ++trial) {
        std::vector<double> f(std::size_t(w * h));
        for (double& x : f) {
            x = value(rng) * value(rng) * 0.01;
        }
        std::vector<double> grid = f;
        const double sx = 1.0 / w, sy = 0.37 / h;
        periodic_distance_transform_2d(grid, w, h, sx, sy, scratch);
        const std::vector<double> expected = brute_force_2d(f, w, h, sx, sy);
        for (std::size_t i = 0; i < f.size(); ++i) {
            EXPECT_NEAR(grid[i], expected[i], 1e-12 * std::max(expected[i], 1e-300)) << i;
        }
    }
}

Texture2D random_material(int w, int h, unsigned seed, bool walls = false) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    ImageF image(w, h, 4);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            image.at(x, y, 0) = image.at(x, y, 1) = image.at(x, y, 2) = 0.5f;
            // walls: mostly flat floor with sparse one-texel posts at full height. Else noise
            // over the lower half, squared so that low texels dominate: the hull (the 3 x 3
            // maximum) of uniform noise over [0, 1] fills nearly the whole shell.
            const float r = unit(rng);
            image.at(x, y, 3) = walls ? (r < 0.08f ? 1.0f : 0.1f * unit(rng)) : 0.5f * r * r;
        }
    }
    return make_texture(image);
}

TEST(DistanceBake, VolumeEqualsBruteForceDistanceToTheHull) {
    const Texture2D material = random_material(12, 10, 3);
    const float depth = 0.3f;
    DistanceBakeOptions options;
    options.slices = 5;
    const DistanceVolumeFloat v = bake_distance_volume_float(material, depth, options);
    ASSERT_EQ(v.distance.size(), std::size_t(12 * 10 * 5));
    const std::vector<float> hull = hull_heights(material.levels[0]);
    // The hull height is the 3 x 3 maximum, wrapped.
    const auto height = [&](int x, int y) {
        return material.levels[0].texels[std::size_t(((y + 10) % 10) * 12 + (x + 12) % 12)].a;
    };
    for (int y = 0; y < 10; ++y) {
        for (int x = 0; x < 12; ++x) {
            float m = 0.0f;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    m = std::max(m, height(x + dx, y + dy));
                }
            }
            EXPECT_EQ(hull[std::size_t(y * 12 + x)], m);
        }
    }
    // Brute force in double, then the bake's float rounding of the square root: 1e-6 relative.
    for (int k = 0; k < 5; ++k) {
        const double z = double(k) / 4.0;
        for (int y = 0; y < 10; ++y) {
            for (int x = 0; x < 12; ++x) {
                double best = INFINITY;
                for (int qy = 0; qy < 10; ++qy) {
                    for (int qx = 0; qx < 12; ++qx) {
                        const double dx = wrapped_gap(x, qx, 12) / 12.0;
                        const double dy = wrapped_gap(y, qy, 10) / 10.0;
                        const double dz =
                            std::max(0.0, z - double(hull[std::size_t(qy * 12 + qx)])) * depth;
                        best = std::min(best, dx * dx + dy * dy + dz * dz);
                    }
                }
                const float got = v.distance[std::size_t((k * 10 + y) * 12 + x)];
                EXPECT_NEAR(got, std::sqrt(best), 1e-6 * std::sqrt(best) + 1e-12)
                    << x << "," << y << "," << k;
            }
        }
    }
}

TEST(DistanceBake, WrapsAcrossTheEdges) {
    // A material shifted cyclically by (5, 3) texels gives the volume shifted the same way, bit
    // for bit: the transform has no edges. A clamped transform would differ at every voxel
    // whose nearest feature lies across an edge.
    const int w = 16, h = 12;
    const Texture2D a = random_material(w, h, 5, /*walls=*/true);
    ImageF shifted_image(w, h, 4);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const glm::vec4 t = a.levels[0].texels[std::size_t(y * w + x)];
            // ImageF row 0 is the top of the picture, texture row 0 the bottom.
            const int sx = (x + 5) % w, sy = h - 1 - (y + 3) % h;
            for (int c = 0; c < 4; ++c) {
                shifted_image.at(sx, sy, c) = t[c];
            }
        }
    }
    const Texture2D b = make_texture(shifted_image);
    DistanceBakeOptions options;
    options.slices = 6;
    const DistanceVolumeFloat va = bake_distance_volume_float(a, 0.2f, options);
    const DistanceVolumeFloat vb = bake_distance_volume_float(b, 0.2f, options);
    int differing = 0;
    for (int k = 0; k < 6; ++k) {
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                differing += va.distance[std::size_t((k * h + y) * w + x)] !=
                             vb.distance[std::size_t((k * h + (y + 3) % h) * w + (x + 5) % w)];
            }
        }
    }
    EXPECT_EQ(differing, 0);
    // A single post at texel (0, 0) of a flat floor: at the far corner texel (w-1, h-1) the
    // nearest hull column is one texel away across both edges (the hull widens the post to the
    // 3 x 3 around it, so its copy at (-1, -1) is at distance 0 there).
    ImageF post(w, h, 4);
    for (float& s : post.samples) {
        s = 0.0f;
    }
    post.at(0, h - 1, 3) = 1.0f;
    const DistanceVolumeFloat vp = bake_distance_volume_float(make_texture(post), 0.2f, options);
    const float top_corner = vp.distance[std::size_t(((6 - 1) * h + (h - 1)) * w + (w - 1))];
    EXPECT_EQ(top_corner, 0.0f);
    const float two_away = vp.distance[std::size_t(((6 - 1) * h + (h - 1)) * w + (w - 2))];
    EXPECT_FLOAT_EQ(two_away, 1.0f / float(w));
}

TEST(DistanceBake, QuantizationRoundsDown) {
    const Texture2D material = random_material(20, 20, 9);
    DistanceBakeOptions options;
    options.slices = 9;
    const DistanceVolumeFloat v = bake_distance_volume_float(material, 0.1f, options);
    const DistanceVolume q = quantize_distance_volume(v);
    ASSERT_EQ(q.codes.size(), v.distance.size());
    const float max = *std::max_element(v.distance.begin(), v.distance.end());
    EXPECT_EQ(q.max_distance, max);
    int at_max = 0;
    for (std::size_t i = 0; i < q.codes.size(); ++i) {
        const float decoded = float(q.codes[i]) / 255.0f * q.max_distance;
        EXPECT_LE(decoded, v.distance[i]) << i;
        // Never more than one step (plus float rounding) below.
        EXPECT_GT(decoded, v.distance[i] - q.max_distance / 255.0f * 1.0001f) << i;
        at_max += q.codes[i] == 255;
    }
    EXPECT_GT(at_max, 0);
}

TEST(DistanceBake, RefusesBadOptions) {
    const Texture2D material = random_material(4, 4, 1);
    DistanceBakeOptions options;
    for (int slices : {1, 0, -3, 257}) {
        options.slices = slices;
        EXPECT_THROW(bake_distance_volume_float(material, 0.05f, options), Error) << slices;
    }
    options.slices = 4;
    EXPECT_THROW(bake_distance_volume_float(material, -0.1f, options), Error);
    EXPECT_THROW(bake_distance_volume_float(material, NAN, options), Error);
    EXPECT_NO_THROW(bake_distance_volume_float(material, 0.0f, options));
    // One voxel over kMaxDistanceVoxels (2^28 = 1024 x 1024 x 256): refused before any work.
    options.slices = 256;
    EXPECT_THROW(bake_distance_volume_float(make_texture(ImageF(1025, 1024, 4)), 0.05f, options),
                 Error);
}

// The bilinear height at uv, level 0, as the techniques' fetches read it.
float bilinear_height(const Texture2D& material, glm::vec2 uv) {
    return shader::textureLod(shader::sampler2D{&material}, uv, 0.0f).a;
}

// Points above the surface, steps of the bound in random directions (grazing ones included):
// no point of any step, sampled at 1/256 of its length, may lie in the solid. This is what
// keeps sphere-trace from stepping over a one-texel wall.
// `baked_depth`: the depth the volume was baked for, when not the shell's (distance_bound scales
// the bound by min(1, depth / baked_depth)).
void expect_steps_stay_outside(const Texture2D& material, float depth, int slices, const char* what,
                               float baked_depth = 0.0f) {
    DistanceBakeOptions options;
    options.slices = slices;
    const DistanceTextures volume = make_distance_textures(
        bake_distance_volume(material, baked_depth > 0.0f ? baked_depth : depth, options), 0);
    shader::BakedData baked{};
    volume.attach(baked);
    std::mt19937 rng(21);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int steps = 0, long_steps = 0, entered = 0;
    const float texel = 1.0f / float(material.levels[0].width);
    for (int trial = 0; trial < 20000; ++trial) {
        const glm::vec2 uv(unit(rng), unit(rng));
        const float h = bilinear_height(material, uv);
        if (h >= 1.0f) {
            continue;
        }
        const float z = h + (1.0f - h) * unit(rng);
        int fetches = 0;
        const float bound = shader::distance_bound(baked.distance, uv, z, depth, fetches);
        if (!(bound > 0.0f)) {
            continue;
        }
        // Direction in the metric space (uv, height * depth): downward half of the sphere, with
        // many nearly horizontal (grazing) ones.
        const float elevation = -1.5707963f * unit(rng) * unit(rng) * unit(rng);
        const float azimuth = 6.2831853f * unit(rng);
        const glm::vec3 d(std::cos(elevation) * std::cos(azimuth),
                          std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
        ++steps;
        long_steps += bound > texel;
        for (int i = 1; i <= 256; ++i) {
            const glm::vec3 p = glm::vec3(uv, z * depth) + d * (bound * float(i) / 256.0f);
            const float zp = p.z / depth;
            if (zp < bilinear_height(material, glm::vec2(p))) {
                ++entered;
                break;
            }
        }
    }
    std::printf("%s: %d steps, %d longer than a texel, %d entered the solid\n", what, steps,
                long_steps, entered);
    EXPECT_EQ(entered, 0) << what;
    // The test is not empty: a quarter of the points get a step, many of more than a texel.
    EXPECT_GT(steps, 5000) << what;
    EXPECT_GT(long_steps, 400) << what;
}

TEST(DistanceBound, StepsNeverEnterTheSolidOnRandomFields) {
    // Shells 5 to 10 texels deep, so that most points are far enough from the surface to get a
    // step at all (the margin is about 0.7 texel).
    expect_steps_stay_outside(random_material(32, 32, 13), 0.3f, 16, "random 32², depth 0.3");
    expect_steps_stay_outside(random_material(24, 40, 17), 0.2f, 8, "random 24x40, depth 0.2");
}

TEST(DistanceBound, StepsNeverEnterTheSolidOnOneTexelWalls) {
    expect_steps_stay_outside(random_material(32, 32, 19, /*walls=*/true), 0.3f, 32,
                              "sparse one-texel posts");
    const Material grates = builtin_material("grates", 64);
    expect_steps_stay_outside(make_texture(grates.rgba), 0.2f, 16, "grates 64²");
}

TEST(DistanceBound, StepsNeverEnterTheSolidAtOtherDepths) {
    // A volume baked for depth 0.2 on a shell twice as deep: the bound holds as it is (stretching
    // the height axis lengthens every segment); one baked for 0.4 on a shell of 0.3: scaled by
    // 3/4.
    const Texture2D posts = random_material(32, 32, 23, /*walls=*/true);
    expect_steps_stay_outside(posts, 0.4f, 16, "posts, baked at 0.2, shell 0.4", 0.2f);
    expect_steps_stay_outside(posts, 0.3f, 16, "posts, baked at 0.4, shell 0.3", 0.4f);
}

}  // namespace
}  // namespace parallax

// The VDM compressor (src/bake/vdm_compress.hpp) on synthetic tables, whose exact answers are
// known: exactly low-rank tables come back within the quantizer's bound, error does not grow with
// rank, the randomized SVD is near the optimal truncation, the no-hit fill follows its rule, the
// max-polar map keeps the silhouette decisions, and measure_compression reports closed forms.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>
#include <Eigen/Dense>

#include "bake/vdm_compress.hpp"
#include "bake/vdm_compress_fill.hpp"
#include "bake/vdm_compress_svd.hpp"
#include "core/error.hpp"

namespace parallax {
namespace {

constexpr float kHalfPi = 1.57079633f;

// 16² texels, 8 polar x 8 azimuths x 4 curvatures = 256 columns: big enough for rank 32, small
// enough that a compression takes milliseconds.
VdmLayout small_layout() {
    VdmLayout layout;
    layout.size = 16;
    layout.polar_count = 8;
    layout.azimuth_count = 8;
    layout.curvature_count = 4;
    return layout;
}

// A table of the small layout with t = depth(texel, x, y, column), x and y the texel's position
// in [0, 1), and θ_max = π/2 everywhere (every ray hits).
VdmRawTable table_of(const std::function<float(int, float, float, int)>& depth) {
    VdmRawTable table;
    table.layout = small_layout();
    const VdmLayout& l = table.layout;
    table.depth_fraction.resize(std::size_t(l.texel_count()) * l.column_count());
    table.max_polar.assign(std::size_t(l.texel_count()) * l.silhouette_column_count(), kHalfPi);
    for (int texel = 0; texel < l.texel_count(); ++texel) {
        const float x = float(texel % l.size) / float(l.size);
        const float y = float(texel / l.size) / float(l.size);
        for (int column = 0; column < l.column_count(); ++column) {
            table.depth_fraction[std::size_t(texel) * l.column_count() + column] =
                depth(texel, x, y, column);
        }
    }
    return table;
}

// t = 0.5 + the first `terms` of four smooth separable terms (texel pattern x column pattern):
// exactly rank terms + 1, t in [0.1, 0.9].
VdmRawTable low_rank_table(int terms) {
    return table_of([terms](int, float x, float y, int column) {
        const float c = float(column) / float(small_layout().column_count());
        const float pattern[4] = {0.15f * std::sin(6.2831853f * x) * std::cos(3.0f * c),
                                  0.1f * std::cos(6.2831853f * y) * std::sin(9.0f * c),
                                  0.08f * (x - 0.5f) * std::cos(17.0f * c),
                                  0.06f * (x * y - 0.25f) * std::sin(29.0f * c + 1.0f)};
        float t = 0.5f;
        for (int r = 0; r < terms; ++r) {
            t += pattern[r];
        }
        return t;
    });
}

// The largest |t' - t| over the table the quantizer allows, per sample, from the decoded
// factors: float16 rounds each factor value to within a relative 2^-11, so a product w e moves by
// at most |w' e'| (2 2^-11 + 2^-22) (+ 1.001 for the gap between decoded and true magnitudes);
// unorm8 to within half a step h = scale / 510 of its component, so by |δw||e'| + |w'||δe| +
// |δw||δe|. On top, 1e-5 for the float arithmetic of the SVD itself (t is O(1)).
float quantization_bound(const VdmCompressed& c, int texel, int column) {
    float bound = 1e-5f;
    for (int r = 0; r < c.rank; ++r) {
        const float w = std::abs(c.weights[std::size_t(texel) * c.rank + r]);
        const float e = std::abs(c.functions[std::size_t(r) * c.layout.column_count() + column]);
        if (c.quantization == VdmQuantization::float16) {
            bound += 1.001f * w * e * (2.0f * 0x1.0p-11f + 0x1.0p-22f);
        } else {
            const float hw = c.weight_coding.scale[std::size_t(r)] / 510.0f;
            const float he = c.function_coding.scale[std::size_t(r)] / 510.0f;
            bound += hw * e + w * he + hw * he;
        }
    }
    return bound;
}

double max_abs_error(const VdmRawTable& table, const VdmCompressed& c) {
    double worst = 0.0;
    for (int texel = 0; texel < table.layout.texel_count(); ++texel) {
        for (int column = 0; column < table.layout.column_count(); ++column) {
            worst = std::max(
                worst, double(std::abs(c.depth_fraction(texel, column) - table.at(texel, column))));
        }
    }
    return worst;
}

class ExactlyLowRank : public ::testing::TestWithParam<std::tuple<int, VdmQuantization>> {};

TEST_P(ExactlyLowRank, IsReproducedWithinTheQuantizationBound) {
    const auto [rank, quantization] = GetParam();
    const VdmRawTable table = low_rank_table(3);  // rank 4
    const VdmCompressed c = compress_vdm(table, {rank, 4, quantization});
    ASSERT_EQ(c.rank, rank);
    ASSERT_EQ(c.weights.size(), std::size_t(table.layout.texel_count()) * rank);
    ASSERT_EQ(c.functions.size(), std::size_t(rank) * table.layout.column_count());
    int outside = 0;
    for (int texel = 0; texel < table.layout.texel_count(); ++texel) {
        for (int column = 0; column < table.layout.column_count(); ++column) {
            const float error = std::abs(c.depth_fraction(texel, column) - table.at(texel, column));
            outside += error > quantization_bound(c, texel, column);
        }
    }
    EXPECT_EQ(outside, 0);
    // The bounds in numbers, t being O(1): float16 keeps t to about 1e-3 (sum of |w e| ~ 1 times
    // 2^-10; measured 4.2e-4), unorm8 to a few 1e-3 (four components' half steps of ~1/500 of
    // their range; measured 1.6e-3).
    const double worst = max_abs_error(table, c);
    EXPECT_LT(worst, quantization == VdmQuantization::float16 ? 1e-3 : 4e-3);
    // The max-polar map is constant (rank 1): every ray still hits.
    EXPECT_EQ(measure_compression(table, c).silhouette_mismatch, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Ranks, ExactlyLowRank,
                         ::testing::Combine(::testing::Values(4, 8, 16),
                                            ::testing::Values(VdmQuantization::float16,
                                                              VdmQuantization::unorm8)));

// A table with a slowly decaying spectrum plus noise, so every rank leaves something out.
VdmRawTable random_ish_table() {
    VdmRawTable table = low_rank_table(4);
    const VdmLayout& l = table.layout;
    const Eigen::MatrixXf noise = vdm_svd::gaussian_matrix(l.texel_count(), l.column_count(), 7);
    const Eigen::MatrixXf u = vdm_svd::gaussian_matrix(l.texel_count(), 64, 8);
    const Eigen::MatrixXf v = vdm_svd::gaussian_matrix(64, l.column_count(), 9);
    for (int texel = 0; texel < l.texel_count(); ++texel) {
        for (int column = 0; column < l.column_count(); ++column) {
            float extra = 0.002f * noise(texel, column);
            for (int r = 0; r < 64; ++r) {
                extra += 0.02f * std::pow(0.9f, float(r)) * u(texel, r) * v(r, column);
            }
            table.depth_fraction[std::size_t(texel) * l.column_count() + column] += extra;
        }
    }
    return table;
}

TEST(VdmCompress, ErrorDoesNotGrowWithRank) {
    const VdmRawTable table = random_ish_table();
    double previous = 1e30;
    for (int rank : {4, 8, 16, 32, 64}) {
        const VdmCompressionError e = measure_compression(table, compress_vdm(table, {rank, 4}));
        SCOPED_TRACE("rank " + std::to_string(rank));
        // The SVD minimises the squared error, not the mean absolute one reported here, so allow
        // 1 % of slack; measured, each doubling of the rank cuts the mean by 30-77 %.
        EXPECT_LE(e.mean_uv_texels, previous * 1.01);
        EXPECT_LE(e.p95_uv_texels, e.max_uv_texels);
        previous = e.mean_uv_texels;
    }
}

TEST(VdmCompress, RandomizedSvdIsNearTheOptimalTruncation) {
    const VdmRawTable table = random_ish_table();
    const vdm_svd::RowMatrixXf a = vdm_fill_no_hits(table);
    const Eigen::BDCSVD<Eigen::MatrixXd> exact(a.cast<double>());
    const Eigen::VectorXd sigma = exact.singularValues();
    for (int rank : {8, 32}) {
        const vdm_svd::TruncatedSvd svd = vdm_svd::randomized_svd(a, rank);
        const double error =
            (a.cast<double>() - (svd.weights * svd.functions).cast<double>()).norm();
        // Eckart-Young: the best rank-k error is the norm of the singular values beyond k.
        const double optimal = sigma.tail(sigma.size() - rank).norm();
        SCOPED_TRACE("rank " + std::to_string(rank));
        // Halko et al. (Theorem 10.6 with q = 2 power iterations, 10 oversamples) bound the
        // expected excess by a small multiple of the tail on spectra this slow (σ decays by 0.9
        // per component); measured: 2e-5 of the optimum, singular values to 6e-5.
        EXPECT_LT(error, 1.001 * optimal);
        for (int r = 0; r < rank; ++r) {
            EXPECT_NEAR(svd.singular_values(r), sigma(r), 1e-3 * sigma(r));
        }
    }
}

TEST(VdmCompress, UvWeightingMinimisesTheWeightedSquaredError) {
    // uv_weighted factorizes A diag(w), w = tan θ_k (θ = 0: half of tan θ_1), so its truncation
    // is the best one for sum (w Δt)², which the plain SVD is not.
    const VdmRawTable table = random_ish_table();
    const VdmLayout& l = table.layout;
    const auto weighted_error = [&](const VdmCompressed& c) {
        double sum = 0.0;
        for (int texel = 0; texel < l.texel_count(); ++texel) {
            for (int column = 0; column < l.column_count(); ++column) {
                const int k = column % l.polar_count;
                const double w =
                    k == 0 ? 0.5 * std::tan(l.polar_angle(1)) : std::tan(l.polar_angle(k));
                const double d = c.depth_fraction(texel, column) - table.at(texel, column);
                sum += w * w * d * d;
            }
        }
        return sum;
    };
    for (int rank : {8, 32}) {
        const double plain = weighted_error(compress_vdm(table, {rank, 4}));
        const double weighted = weighted_error(compress_vdm(table, {rank, 4, {}, true}));
        SCOPED_TRACE("rank " + std::to_string(rank));
        // Measured: the weighted one is 18 % (rank 8) and 49 % (rank 32) lower on this table.
        EXPECT_LT(weighted, 0.95 * plain);
    }
}

TEST(VdmCompress, FillContinuesTheLastHitInTheta) {
    VdmRawTable table;
    table.layout = small_layout();
    const VdmLayout& l = table.layout;
    table.depth_fraction.assign(std::size_t(l.texel_count()) * l.column_count(), 0.25f);
    table.max_polar.assign(std::size_t(l.texel_count()) * l.silhouette_column_count(), kHalfPi);
    const float m = kVdmNoHit;
    struct Case {
        int texel, azimuth, curvature;
        std::vector<float> in, out;
    };
    const std::vector<Case> cases = {
        // Misses after the last hit take its t; a hit after a miss restarts the continuation.
        {3,
         2,
         1,
         {0.3f, 0.4f, m, m, 0.6f, m, m, m},
         {0.3f, 0.4f, 0.4f, 0.4f, 0.6f, 0.6f, 0.6f, 0.6f}},
        // θ_1 already misses: the θ = 0 value.
        {17, 7, 3, {0.7f, m, m, m, m, m, m, m}, {0.7f, 0.7f, 0.7f, 0.7f, 0.7f, 0.7f, 0.7f, 0.7f}},
        // Even θ = 0 misses: the first hit's t before it.
        {255,
         0,
         0,
         {m, m, 0.5f, 0.2f, m, m, m, m},
         {0.5f, 0.5f, 0.5f, 0.2f, 0.2f, 0.2f, 0.2f, 0.2f}},
        // Nothing hits: 0, the top surface.
        {100, 4, 2, {m, m, m, m, m, m, m, m}, {0, 0, 0, 0, 0, 0, 0, 0}},
    };
    for (const Case& c : cases) {
        for (int k = 0; k < l.polar_count; ++k) {
            table.depth_fraction[std::size_t(c.texel) * l.column_count() +
                                 l.column(k, c.azimuth, c.curvature)] = c.in[std::size_t(k)];
        }
    }
    const vdm_svd::RowMatrixXf filled = vdm_fill_no_hits(table);
    for (const Case& c : cases) {
        for (int k = 0; k < l.polar_count; ++k) {
            EXPECT_EQ(filled(c.texel, l.column(k, c.azimuth, c.curvature)), c.out[std::size_t(k)])
                << "texel " << c.texel << " k " << k;
        }
    }
    // Everything else is untouched, and the neighbouring runs of the filled ones too.
    EXPECT_EQ(filled(3, l.column(0, 1, 1)), 0.25f);
    EXPECT_EQ(filled(3, l.column(7, 3, 1)), 0.25f);
    EXPECT_EQ(filled(4, l.column(3, 2, 1)), 0.25f);
}

// A silhouette on the convex curvatures: texels in the left half see the surface up to between
// θ_3 and θ_4, the right half up to between θ_5 and θ_6; flat and concave columns hit everywhere.
// The map is rank 2 (π/2 minus a texel pattern times a column pattern), t beyond θ_max is -1.
VdmRawTable silhouette_table() {
    VdmRawTable table = low_rank_table(2);
    const VdmLayout& l = table.layout;
    const float mid34 = 0.5f * (l.polar_angle(3) + l.polar_angle(4));
    const float mid56 = 0.5f * (l.polar_angle(5) + l.polar_angle(6));
    for (int texel = 0; texel < l.texel_count(); ++texel) {
        const float theta_max = texel % l.size < l.size / 2 ? mid34 : mid56;
        for (int i = 0; i < l.curvature_count; ++i) {
            if (l.curvature(i) <= 0.0f) {
                continue;
            }
            for (int j = 0; j < l.azimuth_count; ++j) {
                table.max_polar[std::size_t(texel) * l.silhouette_column_count() +
                                l.silhouette_column(j, i)] = theta_max;
                for (int k = 0; k < l.polar_count; ++k) {
                    if (l.polar_angle(k) > theta_max) {
                        table.depth_fraction[std::size_t(texel) * l.column_count() +
                                             l.column(k, j, i)] = kVdmNoHit;
                    }
                }
            }
        }
    }
    return table;
}

// An exactly rank-3 table that changes steeply along θ (t = 0.5 + 0.4 x (θ_k / θ_max - 0.5) +
// 0.1 cos(2π y) sin(φ_j)), with the polar runs of one texel in five missing from the polar sample
// `from`, `from` + 1 or `from` + 2 on: a silhouette-like pattern, where the constant continuation
// is far from the trend and, stopping at three places, adds three components to the matrix.
VdmRawTable table_with_misses(int from) {
    const VdmLayout l = small_layout();
    return table_of([from, l](int texel, float x, float y, int column) {
        const int k = column % l.polar_count;  // column(k, j, i) has k innermost
        const int j = (column / l.polar_count) % l.azimuth_count;
        if (texel % 5 == 0 && k >= from + (texel / 5) % 3) {
            return kVdmNoHit;
        }
        return 0.5f + 0.4f * x * (float(k) / float(l.polar_count - 1) - 0.5f) +
               0.1f * std::cos(6.2831853f * y) * std::sin(l.azimuth(j));
    });
}

// The mean |t' - t| over the hits.
double mean_hit_error(const VdmRawTable& table, const VdmCompressed& c) {
    double sum = 0.0;
    int hits = 0;
    for (int texel = 0; texel < table.layout.texel_count(); ++texel) {
        for (int column = 0; column < table.layout.column_count(); ++column) {
            const float t =
                table.depth_fraction[std::size_t(texel) * table.layout.column_count() + column];
            if (t != kVdmNoHit) {
                sum += std::abs(c.depth_fraction(texel, column) - t);
                ++hits;
            }
        }
    }
    return sum / hits;
}

TEST(VdmCompress, RefitsCompleteALowRankTableWithMisses) {
    // The hits are exactly rank 3, but with the constant-continuation fill the matrix is not:
    // rank 4 misses the hits by the fill's cost. Refits set the free entries to the
    // factorization's values, which converges towards the low-rank completion (a fifth of the
    // texels miss in 2 to 4 of 8 polar samples).
    const VdmRawTable table = table_with_misses(4);
    const VdmCompressOptions plain{4, 4, VdmQuantization::float16};
    VdmCompressOptions refitted = plain;
    refitted.refit_passes = 16;
    const double before = mean_hit_error(table, compress_vdm(table, plain));
    const double after = mean_hit_error(table, compress_vdm(table, refitted));
    // Measured: 7.2e-4 before, 1.9e-4 after 16 passes (1.25e-4 after 32: EM converges linearly,
    // slowly where whole runs of a texel are missing; float16 alone leaves 1.2e-4).
    EXPECT_GT(before, 5e-4);
    EXPECT_LT(after, before / 3.0);
}

TEST(VdmCompress, RefitsDoNotRaiseTheErrorOnTheHits) {
    // A table no rank reproduces, with misses: each refit is an EM step, which in exact arithmetic
    // does not raise the squared error on the hits; the mean absolute error, reported here,
    // follows it within 1 % (measured over 0, 1, 2 and 4 passes: rank 4 0.03267 to 0.03255,
    // rank 16 0.01105 to 0.00994).
    const VdmRawTable base = random_ish_table();
    VdmRawTable table = table_with_misses(5);
    for (std::size_t i = 0; i < table.depth_fraction.size(); ++i) {
        if (table.depth_fraction[i] != kVdmNoHit) {
            table.depth_fraction[i] = base.depth_fraction[i];
        }
    }
    for (int rank : {4, 16}) {
        double previous = 1e30;
        for (int passes : {0, 1, 2, 4}) {
            VdmCompressOptions options{rank, 4, VdmQuantization::float16};
            options.refit_passes = passes;
            const double e = mean_hit_error(table, compress_vdm(table, options));
            SCOPED_TRACE("rank " + std::to_string(rank) + ", " + std::to_string(passes) +
                         " passes");
            EXPECT_LE(e, previous * 1.01);
            previous = e;
        }
    }
}

TEST(VdmCompress, MaxPolarMapKeepsTheSilhouette) {
    const VdmRawTable table = silhouette_table();
    for (VdmQuantization q : {VdmQuantization::float16, VdmQuantization::unorm8}) {
        const VdmCompressed c = compress_vdm(table, {32, 4, q});
        // θ_max sits half a polar step (5.7°) from every sample; float16 keeps it to 1e-3 rad,
        // unorm8 to (π/2) / 255 per factor: no decision can flip.
        const VdmCompressionError e = measure_compression(table, c);
        EXPECT_EQ(e.silhouette_mismatch, 0.0);
        // Where it hits the table is the smooth rank-3 one; the fill's constant runs beyond the
        // two silhouettes add at most 2 x 6 components, so rank 32 holds t to quantization.
        // Measured: 0.0017 (float16) and 0.0057 (unorm8) texel at most.
        EXPECT_LT(e.max_uv_texels, q == VdmQuantization::float16 ? 0.005 : 0.015);
    }
    // A map that forgets the silhouette (π/2 everywhere) must be charged exactly one mismatch per
    // -1 entry of the raw table.
    VdmRawTable shifted = table;
    for (float& theta : shifted.max_polar) {
        theta = kHalfPi;
    }
    const VdmCompressed c = compress_vdm(shifted, {8, 4});
    std::int64_t misses = 0;
    for (float t : table.depth_fraction) {
        misses += t == kVdmNoHit;
    }
    ASSERT_GT(misses, 0);
    EXPECT_DOUBLE_EQ(measure_compression(table, c).silhouette_mismatch,
                     double(misses) / double(table.depth_fraction.size()));
}

TEST(VdmCompress, MeasureReportsTheClosedForm) {
    // A hand-made compressed table that is t + 0.01 everywhere: the uv error at polar sample k is
    // 0.01 s tan θ_k size, so the mean is 0.01 s size times the mean of tan θ_k over k.
    VdmRawTable table = low_rank_table(1);
    const VdmLayout& l = table.layout;
    VdmCompressed c;
    c.layout = l;
    c.rank = 4;
    c.silhouette_rank = 4;
    c.weights.assign(std::size_t(l.texel_count()) * 4, 0.0f);
    c.functions.assign(std::size_t(4) * l.column_count(), 0.0f);
    c.silhouette_weights.assign(std::size_t(l.texel_count()) * 4, 0.0f);
    c.silhouette_functions.assign(std::size_t(4) * l.silhouette_column_count(), 0.0f);
    for (float& t : table.depth_fraction) {
        t = 0.5f;
    }
    for (int texel = 0; texel < l.texel_count(); ++texel) {
        c.weights[std::size_t(texel) * 4] = 1.0f;
        c.silhouette_weights[std::size_t(texel) * 4] = 1.0f;
    }
    for (int column = 0; column < l.column_count(); ++column) {
        c.functions[std::size_t(column)] = 0.51f;
    }
    // θ_max' = θ_3 + 0.01 everywhere: samples k >= 4 are now misses, the raw table hits there.
    for (int column = 0; column < l.silhouette_column_count(); ++column) {
        c.silhouette_functions[std::size_t(column)] = l.polar_angle(3) + 0.01f;
    }
    double mean_tan = 0.0;
    double max_tan = 0.0;
    for (int k = 0; k < l.polar_count; ++k) {
        mean_tan += std::tan(double(l.polar_angle(k))) / l.polar_count;
        max_tan = std::max(max_tan, std::tan(double(l.polar_angle(k))));
    }
    const double texels_per_t = double(l.depth_scale) * l.size;
    const VdmCompressionError e = measure_compression(table, c);
    // 0.51f - 0.5f is 0.01 to float rounding (1e-8): relative 1e-5 is plenty.
    EXPECT_NEAR(e.mean_uv_texels, 0.01 * texels_per_t * mean_tan, 1e-5 * e.mean_uv_texels);
    EXPECT_NEAR(e.max_uv_texels, 0.01 * texels_per_t * max_tan, 1e-5 * e.max_uv_texels);
    // The largest error is that of polar sample 7, an eighth of the samples, which covers the
    // 95th percentile: p95 is the max, to the histogram's 2^-10.
    EXPECT_NEAR(e.p95_uv_texels, 0.01 * texels_per_t * max_tan, 2e-3 * e.p95_uv_texels);
    EXPECT_DOUBLE_EQ(e.silhouette_mismatch, 4.0 / 8.0);
    // θ_max is π/2 in the raw table: the map is off by π/2 - θ_3 - 0.01 rad everywhere.
    EXPECT_NEAR(e.mean_max_polar_degrees,
                (kHalfPi - l.polar_angle(3) - 0.01f) * 180.0 / 3.14159265358979, 1e-4);
    EXPECT_EQ(e.stored_bytes, c.stored_bytes());
    EXPECT_EQ(c.stored_bytes(),
              2 * std::int64_t(c.weights.size() + c.functions.size() + c.silhouette_weights.size() +
                               c.silhouette_functions.size()));
}

TEST(VdmCompress, IsDeterministic) {
    const VdmRawTable table = random_ish_table();
    const VdmCompressed a = compress_vdm(table, {16, 4, VdmQuantization::unorm8});
    const VdmCompressed b = compress_vdm(table, {16, 4, VdmQuantization::unorm8});
    EXPECT_EQ(a.weights, b.weights);
    EXPECT_EQ(a.functions, b.functions);
    EXPECT_EQ(a.silhouette_weights, b.silhouette_weights);
    EXPECT_EQ(a.function_coding.scale, b.function_coding.scale);
}

// The products' reduction over row blocks (256 texels each) must not depend on how threads
// share the blocks: 64² texels are 16 blocks, compressed on one thread and on all of them (and
// twice on all). Bit-equal, no tolerance: a bake's bytes are its cache file's and its golden
// image's, so run-to-run rounding would be a different table.
TEST(VdmCompress, IsDeterministicAcrossThreadCounts) {
    VdmRawTable table;
    table.layout = small_layout();
    table.layout.size = 64;
    const VdmLayout& l = table.layout;
    const Eigen::MatrixXf noise = vdm_svd::gaussian_matrix(l.texel_count(), l.column_count(), 11);
    table.depth_fraction.resize(std::size_t(noise.size()));
    for (int texel = 0; texel < l.texel_count(); ++texel) {
        for (int column = 0; column < l.column_count(); ++column) {
            table.depth_fraction[std::size_t(texel) * l.column_count() + column] =
                std::clamp(0.5f + 0.1f * noise(texel, column), 0.05f, 0.95f);
        }
    }
    table.max_polar.assign(std::size_t(l.texel_count()) * l.silhouette_column_count(), kHalfPi);
    const auto compress_on = [&](int threads) {
        VdmCompressed c;
        tbb::task_arena(threads).execute([&] { c = compress_vdm(table, {16, 4}); });
        return c;
    };
    const VdmCompressed one = compress_on(1);
    for (int run = 0; run < 2; ++run) {
        const VdmCompressed all = compress_on(tbb::this_task_arena::max_concurrency());
        EXPECT_EQ(all.weights, one.weights);
        EXPECT_EQ(all.functions, one.functions);
        EXPECT_EQ(all.silhouette_weights, one.silhouette_weights);
        EXPECT_EQ(all.silhouette_functions, one.silhouette_functions);
        EXPECT_EQ(all.weight_coding.scale, one.weight_coding.scale);
        EXPECT_EQ(all.function_coding.scale, one.function_coding.scale);
    }
}

void expect_error(const VdmRawTable& table, VdmCompressOptions options, const std::string& part) {
    try {
        compress_vdm(table, options);
        ADD_FAILURE() << "no error for " << part;
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find(part), std::string::npos) << error.what();
    }
}

TEST(VdmCompress, RejectsBadRanksNamingTheFlag) {
    const VdmRawTable table = low_rank_table(4);
    expect_error(table, {6, 4}, "--rank must be a positive multiple of 4");
    expect_error(table, {0, 4}, "--rank must be a positive multiple of 4");
    expect_error(table, {260, 4}, "--rank 260 exceeds");  // 256 columns
    expect_error(table, {8, 2}, "--silhouette-rank must be a positive multiple of 4");
    expect_error(table, {8, 36}, "--silhouette-rank 36 exceeds");  // 32 silhouette columns
    VdmCompressOptions refits{8, 4};
    refits.refit_passes = -1;
    expect_error(table, refits, "--refit-passes must be in [0, 32], got -1");
    refits.refit_passes = 33;
    expect_error(table, refits, "--refit-passes must be in [0, 32], got 33");
    VdmRawTable short_table = table;
    short_table.max_polar.pop_back();
    expect_error(short_table, {8, 4}, "its layout");
}

}  // namespace
}  // namespace parallax

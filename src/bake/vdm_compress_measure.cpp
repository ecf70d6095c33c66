#include "bake/vdm_compress_measure.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <Eigen/Dense>

#include "bake/vdm_compress_svd.hpp"
#include "core/error.hpp"

namespace parallax {
namespace {

// A float's bits shifted right by this keep sign, exponent and 10 mantissa bits: positive
// floats map monotonically onto 2^18 bins, each 2^-10 wide relative to its value.
constexpr int kDroppedBits = 13;
constexpr std::size_t kBins = std::size_t(1) << (31 - kDroppedBits);
constexpr int kTexelBlock = 64;

struct Accumulator {
    double error_sum = 0.0;
    double error_max = 0.0;
    std::int64_t hits = 0;
    std::int64_t mismatches = 0;
    double max_polar_error_sum = 0.0;  // radians
    std::vector<std::int64_t> histogram = std::vector<std::int64_t>(kBins, 0);
};

double percentile(const std::vector<std::int64_t>& histogram, std::int64_t count, double p) {
    if (count == 0) {
        return 0.0;
    }
    const auto rank = std::int64_t(std::ceil(p * double(count)));
    std::int64_t seen = 0;
    for (std::size_t bin = 0; bin < histogram.size(); ++bin) {
        seen += histogram[bin];
        if (seen >= rank) {
            return double(std::bit_cast<float>(std::uint32_t((bin + 1) << kDroppedBits)));
        }
    }
    return std::numeric_limits<double>::infinity();
}

}  // namespace

VdmCompressionError measure_reconstruction(const VdmRawTable& table,
                                           const VdmBlockReconstruction& depth_fraction,
                                           const VdmBlockReconstruction& max_polar,
                                           std::int64_t stored_bytes) {
    const VdmLayout& layout = table.layout;
    const int columns = layout.column_count();
    const int silhouette_columns = layout.silhouette_column_count();
    // uv texels per unit of t at each polar sample: s tan θ_k size (vdm_table.hpp).
    std::vector<double> texels_per_t(std::size_t(layout.polar_count));
    for (int k = 0; k < layout.polar_count; ++k) {
        texels_per_t[std::size_t(k)] =
            double(layout.depth_scale) * std::tan(double(layout.polar_angle(k))) * layout.size;
    }

    tbb::combinable<Accumulator> partial;
    const int blocks = (layout.texel_count() + kTexelBlock - 1) / kTexelBlock;
    tbb::parallel_for(tbb::blocked_range<int>(0, blocks), [&](const tbb::blocked_range<int>& r) {
        Accumulator& acc = partial.local();
        std::vector<float> t(std::size_t(kTexelBlock) * columns);
        std::vector<float> theta(std::size_t(kTexelBlock) * silhouette_columns);
        for (int block = r.begin(); block < r.end(); ++block) {
            const int first = block * kTexelBlock;
            const int count = std::min(kTexelBlock, layout.texel_count() - first);
            depth_fraction(first, count, t.data());
            max_polar(first, count, theta.data());
            for (int i = 0; i < count; ++i) {
                const float* raw = &table.depth_fraction[std::size_t(first + i) * columns];
                for (int c = 0; c < silhouette_columns; ++c) {
                    const float theta_max = theta[std::size_t(i) * silhouette_columns + c];
                    acc.max_polar_error_sum +=
                        std::abs(double(theta_max) -
                                 table.max_polar[std::size_t(first + i) * silhouette_columns + c]);
                    for (int k = 0; k < layout.polar_count; ++k) {
                        const int column = c * layout.polar_count + k;
                        const bool raw_hit = raw[column] != kVdmNoHit;
                        const bool hit = layout.polar_angle(k) <= theta_max;
                        acc.mismatches += raw_hit != hit;
                        if (!raw_hit) {
                            continue;
                        }
                        const double error =
                            std::abs(double(t[std::size_t(i) * columns + column]) - raw[column]) *
                            texels_per_t[std::size_t(k)];
                        acc.error_sum += error;
                        acc.error_max = std::max(acc.error_max, error);
                        ++acc.hits;
                        ++acc.histogram[std::bit_cast<std::uint32_t>(float(error)) >> kDroppedBits];
                    }
                }
            }
        }
    });

    Accumulator total;
    partial.combine_each([&](const Accumulator& a) {
        total.error_sum += a.error_sum;
        total.error_max = std::max(total.error_max, a.error_max);
        total.hits += a.hits;
        total.mismatches += a.mismatches;
        total.max_polar_error_sum += a.max_polar_error_sum;
        for (std::size_t bin = 0; bin < kBins; ++bin) {
            total.histogram[bin] += a.histogram[bin];
        }
    });
    VdmCompressionError result;
    result.mean_uv_texels = total.hits > 0 ? total.error_sum / double(total.hits) : 0.0;
    result.p95_uv_texels = percentile(total.histogram, total.hits, 0.95);
    result.max_uv_texels = total.error_max;
    result.silhouette_mismatch =
        double(total.mismatches) / (double(layout.texel_count()) * double(columns));
    result.mean_max_polar_degrees = total.max_polar_error_sum /
                                    (double(layout.texel_count()) * double(silhouette_columns)) *
                                    (180.0 / 3.14159265358979);
    result.stored_bytes = stored_bytes;
    return result;
}

VdmBlockReconstruction factor_product(const std::vector<float>& weights,
                                      const std::vector<float>& functions, int rank, int columns) {
    return [&weights, &functions, rank, columns](int first, int count, float* values) {
        using Rows = Eigen::Map<const vdm_svd::RowMatrixXf>;
        const Rows w(weights.data() + std::size_t(first) * std::size_t(rank), count, rank);
        const Rows e(functions.data(), rank, columns);
        Eigen::Map<vdm_svd::RowMatrixXf>(values, count, columns).noalias() = w * e;
    };
}

VdmCompressionError measure_compression(const VdmRawTable& table, const VdmCompressed& compressed) {
    const VdmLayout& a = table.layout;
    const VdmLayout& b = compressed.layout;
    if (a.size != b.size || a.polar_count != b.polar_count || a.azimuth_count != b.azimuth_count ||
        a.curvature_count != b.curvature_count || a.max_polar != b.max_polar ||
        table.depth_fraction.size() != std::size_t(a.texel_count()) * a.column_count()) {
        throw Error(
            "measure_compression: the compressed VDM table's layout is not the raw "
            "table's");
    }
    return measure_reconstruction(
        table,
        factor_product(compressed.weights, compressed.functions, compressed.rank, b.column_count()),
        factor_product(compressed.silhouette_weights, compressed.silhouette_functions,
                       compressed.silhouette_rank, b.silhouette_column_count()),
        compressed.stored_bytes());
}

}  // namespace parallax

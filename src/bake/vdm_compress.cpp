#include "bake/vdm_compress.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "bake/vdm_compress_fill.hpp"
#include "bake/vdm_compress_quantize.hpp"
#include "bake/vdm_compress_svd.hpp"
#include "core/error.hpp"

namespace parallax {
namespace {

// Fixed seeds: the same table and options give the same factors, hence the same file bytes.
constexpr std::uint64_t kDepthSeed = 0x5644'4d5f'6465'7074ull;       // "VDM_dept"
constexpr std::uint64_t kSilhouetteSeed = 0x5644'4d5f'7369'6c68ull;  // "VDM_silh"

void check_rank(int rank, int rows, int cols, const char* flag, const char* what) {
    if (rank <= 0 || rank % 4 != 0) {
        throw Error(std::string(flag) + " must be a positive multiple of 4 (one RGBA layer per 4 " +
                    "components), got " + std::to_string(rank));
    }
    if (rank > std::min(rows, cols)) {
        throw Error(std::string(flag) + " " + std::to_string(rank) + " exceeds the " + what +
                    " matrix (" + std::to_string(rows) + " x " + std::to_string(cols) +
                    "): at most " + std::to_string(std::min(rows, cols)));
    }
}

void check_table(const VdmRawTable& table) {
    const VdmLayout& layout = table.layout;
    const auto texels = std::size_t(layout.texel_count());
    if (table.depth_fraction.size() != texels * std::size_t(layout.column_count()) ||
        table.max_polar.size() != texels * std::size_t(layout.silhouette_column_count())) {
        throw Error("VDM table has " + std::to_string(table.depth_fraction.size()) + " depth and " +
                    std::to_string(table.max_polar.size()) + " max-polar samples; its layout (" +
                    std::to_string(layout.size) + "² texels, " +
                    std::to_string(layout.column_count()) + " columns) needs " +
                    std::to_string(texels * std::size_t(layout.column_count())) + " and " +
                    std::to_string(texels * std::size_t(layout.silhouette_column_count())));
    }
}

// The SVD's factors, balanced so that each component's weights and function have the same
// largest magnitude (W diag(d), diag(1/d) E leaves the product unchanged). float16 then keeps
// both far from its subnormal range (the functions' entries are ~1/sqrt(columns), the weights'
// ~σ/sqrt(texels)); unorm8's per-component scale makes it indifferent to d.
//
// Components whose singular value is below kNoiseFloor of the largest are float rounding of a
// table of lower rank than asked for (float keeps 6e-8 relative): they are stored as zeros, which
// also keeps the balance below from dividing by a vanishing weight.
void store_factors(const vdm_svd::TruncatedSvd& svd, std::vector<float>& weights,
                   std::vector<float>& functions) {
    constexpr double kNoiseFloor = 1e-6;
    Eigen::MatrixXf w = svd.weights;
    Eigen::MatrixXf e = svd.functions;
    const double largest = svd.singular_values.size() > 0 ? svd.singular_values(0) : 0.0;
    for (Eigen::Index r = 0; r < w.cols(); ++r) {
        const double w_max = w.col(r).cwiseAbs().maxCoeff();
        const double e_max = e.row(r).cwiseAbs().maxCoeff();
        if (!(svd.singular_values(r) > kNoiseFloor * largest) || w_max == 0.0 || e_max == 0.0) {
            w.col(r).setZero();
            e.row(r).setZero();
            continue;
        }
        const double d = std::sqrt(e_max / w_max);
        w.col(r) *= float(d);
        e.row(r) /= float(d);
    }
    weights.resize(std::size_t(w.size()));
    Eigen::Map<vdm_svd::RowMatrixXf>(weights.data(), w.rows(), w.cols()) = w;
    functions.resize(std::size_t(e.size()));
    Eigen::Map<vdm_svd::RowMatrixXf>(functions.data(), e.rows(), e.cols()) = e;
}

// VdmCompressOptions::uv_weighted's column weights, tan θ_k (the common factor s size changes
// nothing). θ = 0 has no uv error of its own, but the renderer interpolates from it towards θ_1,
// where the error grows to tan θ_1 per unit of t: half of that is its weight.
Eigen::RowVectorXf uv_weights(const VdmLayout& layout) {
    Eigen::RowVectorXf w = Eigen::RowVectorXf::Ones(layout.column_count());
    if (layout.polar_count < 2) {
        return w;  // one polar sample: nothing to weigh against
    }
    for (int column = 0; column < layout.column_count(); ++column) {
        const int k = column % layout.polar_count;  // column(k, j, i) has k innermost
        const int k_used = k == 0 ? 1 : k;
        w(column) = std::tan(layout.polar_angle(k_used)) * (k == 0 ? 0.5f : 1.0f);
    }
    return w;
}

}  // namespace

float VdmCompressed::depth_fraction(int texel, int column) const {
    const std::size_t columns = std::size_t(layout.column_count());
    float sum = 0.0f;
    for (int r = 0; r < rank; ++r) {
        sum += weights[std::size_t(texel) * std::size_t(rank) + std::size_t(r)] *
               functions[std::size_t(r) * columns + std::size_t(column)];
    }
    return sum;
}

float VdmCompressed::max_polar(int texel, int silhouette_column) const {
    const std::size_t columns = std::size_t(layout.silhouette_column_count());
    float sum = 0.0f;
    for (int r = 0; r < silhouette_rank; ++r) {
        sum +=
            silhouette_weights[std::size_t(texel) * std::size_t(silhouette_rank) + std::size_t(r)] *
            silhouette_functions[std::size_t(r) * columns + std::size_t(silhouette_column)];
    }
    return sum;
}

std::int64_t VdmCompressed::stored_bytes() const {
    const std::size_t values =
        weights.size() + functions.size() + silhouette_weights.size() + silhouette_functions.size();
    return std::int64_t(values) * vdm_quantize::bytes_per_value(quantization);
}

VdmCompressed compress_vdm(const VdmRawTable& table, const VdmCompressOptions& options) {
    const VdmLayout& layout = table.layout;
    check_table(table);
    check_rank(options.rank, layout.texel_count(), layout.column_count(), "--rank", "depth");
    check_rank(options.silhouette_rank, layout.texel_count(), layout.silhouette_column_count(),
               "--silhouette-rank", "max-polar");
    if (options.refit_passes < 0 || options.refit_passes > kMaxVdmRefitPasses) {
        throw Error("--refit-passes must be in [0, " + std::to_string(kMaxVdmRefitPasses) +
                    "], got " + std::to_string(options.refit_passes));
    }

    VdmCompressed result;
    result.layout = layout;
    result.rank = options.rank;
    result.silhouette_rank = options.silhouette_rank;
    result.quantization = options.quantization;

    // The filled table is read block by block (vdm_filled_rows), never stored whole.
    const Eigen::RowVectorXf w = options.uv_weighted ? uv_weights(layout) : Eigen::RowVectorXf();
    const Eigen::RowVectorXf* column_weights = options.uv_weighted ? &w : nullptr;
    const auto factorize = [&](const VdmFreeEntries* free) {
        vdm_svd::TruncatedSvd svd = vdm_svd::randomized_svd(
            vdm_filled_rows(table, column_weights, free), options.rank, {.seed = kDepthSeed});
        if (column_weights != nullptr) {
            svd.functions.array().rowwise() /= w.array();
        }
        return svd;
    };
    vdm_svd::TruncatedSvd svd = factorize(nullptr);
    if (options.refit_passes > 0) {
        VdmFreeEntries free = vdm_free_entries(table);
        for (int pass = 0; pass < options.refit_passes; ++pass) {
            vdm_refit_free_entries(free, svd.weights, svd.functions);
            svd = factorize(&free);
        }
    }
    store_factors(svd, result.weights, result.functions);
    const Eigen::Map<const vdm_svd::RowMatrixXf> max_polar(
        table.max_polar.data(), layout.texel_count(), layout.silhouette_column_count());
    store_factors(
        vdm_svd::randomized_svd(max_polar, options.silhouette_rank, {.seed = kSilhouetteSeed}),
        result.silhouette_weights, result.silhouette_functions);

    const VdmQuantization q = options.quantization;
    result.weight_coding = vdm_quantize::quantize(result.weights, result.rank, false, q);
    result.function_coding = vdm_quantize::quantize(result.functions, result.rank, true, q);
    result.silhouette_weight_coding =
        vdm_quantize::quantize(result.silhouette_weights, result.silhouette_rank, false, q);
    result.silhouette_function_coding =
        vdm_quantize::quantize(result.silhouette_functions, result.silhouette_rank, true, q);
    return result;
}

}  // namespace parallax

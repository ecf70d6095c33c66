#include "bake/vdm_compress_svd.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

namespace parallax::vdm_svd {
namespace {

// Rows per task of the products: one efficient GEMM each, a 4 MB buffer at 4096 columns when
// the rows are computed (small enough to stay in cache while the GEMM reads it), and 64 tasks at
// the default 16384 rows for the two cores to share.
constexpr Eigen::Index kRowBlock = 256;

using Buffers = tbb::enumerable_thread_specific<std::vector<float>>;

// A X (m x l), row blocks in parallel.
Eigen::MatrixXf times(const RowBlocks& a, const Eigen::MatrixXf& x, Buffers& buffers) {
    Eigen::MatrixXf y(a.rows, x.cols());
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, a.rows, kRowBlock),
                      [&](const tbb::blocked_range<Eigen::Index>& rows) {
                          const Eigen::Index count = rows.end() - rows.begin();
                          y.middleRows(rows.begin(), count).noalias() =
                              a.block(rows.begin(), count, buffers.local()) * x;
                      });
    return y;
}

// Aᵀ X (n x l) as the sum over row blocks of A_bᵀ X_b. Deterministic reduction: the blocks are
// split and their sums joined in the same tree whatever the thread count and scheduling, so a
// bake's bytes (and its cache file) do not change run to run; per-thread accumulators summed the
// blocks in whichever order the threads took them, which moved the factors by float rounding
// (and, once quantized, a code by a step) at 1024 texels and more.
Eigen::MatrixXf transpose_times(const RowBlocks& a, const Eigen::MatrixXf& x, Buffers& buffers) {
    return tbb::parallel_deterministic_reduce(
        tbb::blocked_range<Eigen::Index>(0, a.rows, kRowBlock),
        Eigen::MatrixXf::Zero(a.cols, x.cols()).eval(),
        [&](const tbb::blocked_range<Eigen::Index>& rows, Eigen::MatrixXf sum) {
            const Eigen::Index count = rows.end() - rows.begin();
            sum.noalias() += a.block(rows.begin(), count, buffers.local()).transpose() *
                             x.middleRows(rows.begin(), count);
            return sum;
        },
        [](Eigen::MatrixXf left, const Eigen::MatrixXf& right) {
            left += right;
            return left;
        });
}

// An orthonormal basis of the columns of y (thin Q of its Householder QR). Re-orthonormalizing
// after every product keeps the power iterations from collapsing onto the top singular vector
// in float arithmetic (Halko et al. §4.5).
Eigen::MatrixXf orthonormal_basis(const Eigen::MatrixXf& y) {
    const Eigen::HouseholderQR<Eigen::MatrixXf> qr(y);
    return qr.householderQ() * Eigen::MatrixXf::Identity(y.rows(), y.cols());
}

std::uint64_t splitmix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

}  // namespace

Eigen::MatrixXf gaussian_matrix(int rows, int cols, std::uint64_t seed) {
    Eigen::MatrixXf g(rows, cols);
    std::uint64_t state = seed;
    // (0, 1]: 53 random bits, offset by one ulp so log() never sees 0.
    const auto uniform = [&] { return (double(splitmix64(state) >> 11) + 1.0) * 0x1.0p-53; };
    for (Eigen::Index i = 0; i < g.size(); i += 2) {
        const double radius = std::sqrt(-2.0 * std::log(uniform()));
        const double angle = 6.283185307179586 * uniform();
        g.data()[i] = float(radius * std::cos(angle));
        if (i + 1 < g.size()) {
            g.data()[i + 1] = float(radius * std::sin(angle));
        }
    }
    return g;
}

RowBlocks rows_of(const Eigen::Ref<const RowMatrixXf>& a) {
    // A Ref to a row-major matrix has contiguous rows, but may have an outer stride: copy those.
    const float* data = a.data();
    const Eigen::Index stride = a.outerStride();
    const Eigen::Index cols = a.cols();
    return {
        a.rows(), cols,
        [data, stride, cols](Eigen::Index first, Eigen::Index count, std::vector<float>& buffer) {
            if (stride == cols) {
                return RowBlock(data + first * cols, count, cols);
            }
            buffer.resize(std::size_t(count * cols));
            for (Eigen::Index i = 0; i < count; ++i) {
                std::copy_n(data + (first + i) * stride, cols, buffer.data() + i * cols);
            }
            return RowBlock(buffer.data(), count, cols);
        }};
}

TruncatedSvd randomized_svd(const Eigen::Ref<const RowMatrixXf>& a, int rank,
                            const RandomizedSvdOptions& options) {
    return randomized_svd(rows_of(a), rank, options);
}

TruncatedSvd randomized_svd(const RowBlocks& a, int rank, const RandomizedSvdOptions& options) {
    const Eigen::Index m = a.rows;
    const Eigen::Index n = a.cols;
    Buffers buffers;
    const int l = int(std::min<Eigen::Index>({m, n, Eigen::Index(rank + options.oversampling)}));

    // Range finder with power iterations: Q spans (A Aᵀ)^q A Ω.
    Eigen::MatrixXf q =
        orthonormal_basis(times(a, gaussian_matrix(int(n), l, options.seed), buffers));
    for (int iteration = 0; iteration < options.power_iterations; ++iteration) {
        q = orthonormal_basis(times(a, orthonormal_basis(transpose_times(a, q, buffers)), buffers));
    }

    // B = Qᵀ A is l x n; its SVD (in double: cheap at this size, and it keeps the small singular
    // values of a nearly low-rank table accurate) gives A ~ (Q Ũ) Σ Vᵀ.
    const Eigen::MatrixXd bt = transpose_times(a, q, buffers).cast<double>();  // Bᵀ, n x l
    const Eigen::BDCSVD<Eigen::MatrixXd> svd(bt, Eigen::ComputeThinU | Eigen::ComputeThinV);
    // Bᵀ = U' Σ V'ᵀ, so B = V' Σ U'ᵀ: Ũ = V', V = U'.
    const Eigen::MatrixXd u_small = svd.matrixV().leftCols(rank);
    const Eigen::VectorXd sigma = svd.singularValues().head(rank);

    TruncatedSvd result;
    result.singular_values = sigma;
    result.weights = q * (u_small * sigma.asDiagonal()).cast<float>();
    result.functions = svd.matrixU().leftCols(rank).transpose().cast<float>();
    return result;
}

}  // namespace parallax::vdm_svd

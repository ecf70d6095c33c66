// Truncated SVD of a large dense matrix by the randomized range finder of Halko, Martinsson &
// Tropp 2011 ("Finding structure with randomness", algorithms 4.4 and 5.1): a Gaussian test
// matrix with oversampling, q power iterations re-orthonormalized by Householder QR after every
// product, then the exact SVD of the small projected matrix. Internal to the VDM compressor
// (vdm_compress.cpp) and its evaluation schemes (vdm_compress_clustered.cpp).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Dense>

namespace parallax::vdm_svd {

using RowMatrixXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowBlock = Eigen::Map<const RowMatrixXf>;

// A matrix read in blocks of rows: `block(first, count, buffer)` returns rows [first, first +
// count), either as a view of memory that holds them or written into `buffer` (resized by the
// callee) and viewed there. The SVD only ever reads the matrix through this, so a matrix derived
// from another (the VDM table with its no-hit entries filled) need not be stored: at the default
// table that saves 268 MB and, on this machine, 0.8 s of first-touch page faults.
struct RowBlocks {
    Eigen::Index rows = 0;
    Eigen::Index cols = 0;
    std::function<RowBlock(Eigen::Index first, Eigen::Index count, std::vector<float>& buffer)>
        block;
};

// An in-memory matrix as RowBlocks (views, no copies); `a` must outlive the result.
RowBlocks rows_of(const Eigen::Ref<const RowMatrixXf>& a);

struct TruncatedSvd {
    Eigen::MatrixXf weights;    // m x rank: U_k Σ_k
    Eigen::MatrixXf functions;  // rank x n: V_kᵀ (orthonormal rows)
    Eigen::VectorXd singular_values;
};

struct RandomizedSvdOptions {
    int oversampling = 10;     // extra test vectors beyond the rank (Halko et al. §4.2: 5-10)
    int power_iterations = 2;  // q: the error factor decays like (σ_{k+1}/σ_j)^(2q+1)
    std::uint64_t seed = 0x9e3779b97f4a7c15ull;  // the same seed gives the same factors
};

// A ~ weights * functions with rank <= min(m, n). The 2q + 2 passes over A, the dominant cost,
// run over row blocks on every core (TBB); everything else is single-threaded, O((m + n) l²)
// with l = rank + oversampling.
TruncatedSvd randomized_svd(const RowBlocks& a, int rank, const RandomizedSvdOptions& options = {});
TruncatedSvd randomized_svd(const Eigen::Ref<const RowMatrixXf>& a, int rank,
                            const RandomizedSvdOptions& options = {});

// Deterministic standard normal samples (Box-Muller over a splitmix64 stream), the same on every
// platform (std::normal_distribution is not).
Eigen::MatrixXf gaussian_matrix(int rows, int cols, std::uint64_t seed);

}  // namespace parallax::vdm_svd

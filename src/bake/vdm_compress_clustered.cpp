#include "bake/vdm_compress_clustered.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "bake/vdm_compress_fill.hpp"
#include "bake/vdm_compress_measure.hpp"
#include "bake/vdm_compress_quantize.hpp"
#include "bake/vdm_compress_svd.hpp"
#include "core/error.hpp"

namespace parallax {
namespace {

using vdm_svd::RowMatrixXf;

// Deterministic uniform [0, 1) (splitmix64), for k-means++ seeding.
class Random {
  public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    double uniform() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    }

  private:
    std::uint64_t state_;
};

// Lloyd's k-means on the rows of `features` with k-means++ seeding (Arthur & Vassilvitskii
// 2007); an emptied cluster is re-seeded with the row farthest from its centre.
std::vector<int> kmeans(const Eigen::MatrixXf& features, int clusters, int iterations) {
    const Eigen::Index m = features.rows();
    Random random(0x6b6d65616e73ull);
    Eigen::MatrixXf centres(clusters, features.cols());
    Eigen::VectorXf nearest = Eigen::VectorXf::Constant(m, std::numeric_limits<float>::max());
    Eigen::Index pick = Eigen::Index(random.uniform() * double(m));
    for (int k = 0; k < clusters; ++k) {
        centres.row(k) = features.row(pick);
        nearest = nearest.cwiseMin((features.rowwise() - centres.row(k)).rowwise().squaredNorm());
        // The next centre with probability proportional to the squared distance to the nearest.
        const double target = random.uniform() * double(nearest.sum());
        double sum = 0.0;
        pick = m - 1;
        for (Eigen::Index i = 0; i < m; ++i) {
            sum += nearest(i);
            if (sum > target) {
                pick = i;
                break;
            }
        }
    }
    std::vector<int> label(std::size_t(m), -1);
    for (int iteration = 0; iteration < iterations; ++iteration) {
        bool changed = false;
        Eigen::VectorXf distance(m);
        for (Eigen::Index i = 0; i < m; ++i) {
            Eigen::Index best = 0;
            distance(i) =
                (centres.rowwise() - features.row(i)).rowwise().squaredNorm().minCoeff(&best);
            changed |= label[std::size_t(i)] != int(best);
            label[std::size_t(i)] = int(best);
        }
        if (!changed) {
            break;
        }
        Eigen::MatrixXf sums = Eigen::MatrixXf::Zero(clusters, features.cols());
        std::vector<int> counts(std::size_t(clusters), 0);
        for (Eigen::Index i = 0; i < m; ++i) {
            sums.row(label[std::size_t(i)]) += features.row(i);
            ++counts[std::size_t(label[std::size_t(i)])];
        }
        for (int k = 0; k < clusters; ++k) {
            if (counts[std::size_t(k)] > 0) {
                centres.row(k) = sums.row(k) / float(counts[std::size_t(k)]);
            } else {
                Eigen::Index farthest = 0;
                distance.maxCoeff(&farthest);
                centres.row(k) = features.row(farthest);
                distance(farthest) = 0.0f;
            }
        }
    }
    return label;
}

// One cluster's model, its factors balanced and quantized as compress_vdm does the global ones.
struct ClusterModel {
    std::vector<int> texels;
    std::vector<float> mean;       // columns
    std::vector<float> weights;    // [i * rank + r], i indexing `texels`
    std::vector<float> functions;  // [r * columns + column]
};

void fit_cluster(const RowMatrixXf& table, ClusterModel& model, int rank, VdmQuantization q) {
    const auto m = Eigen::Index(model.texels.size());
    const Eigen::Index n = table.cols();
    RowMatrixXf rows(m, n);
    for (Eigen::Index i = 0; i < m; ++i) {
        rows.row(i) = table.row(model.texels[std::size_t(i)]);
    }
    const Eigen::RowVectorXf mean = rows.colwise().mean();
    rows.rowwise() -= mean;
    Eigen::MatrixXf w = Eigen::MatrixXf::Zero(m, rank);
    Eigen::MatrixXf e = Eigen::MatrixXf::Zero(rank, n);
    const int fitted = int(std::min<Eigen::Index>({Eigen::Index(rank), m, n}));
    if (fitted > 0) {
        const vdm_svd::TruncatedSvd svd = vdm_svd::randomized_svd(rows, fitted);
        const double largest = svd.singular_values(0);
        for (int r = 0; r < fitted; ++r) {
            const double w_max = svd.weights.col(r).cwiseAbs().maxCoeff();
            const double e_max = svd.functions.row(r).cwiseAbs().maxCoeff();
            if (svd.singular_values(r) > 1e-6 * largest && w_max > 0.0 && e_max > 0.0) {
                const auto d = float(std::sqrt(e_max / w_max));
                w.col(r) = svd.weights.col(r) * d;
                e.row(r) = svd.functions.row(r) / d;
            }
        }
    }
    model.mean.assign(mean.data(), mean.data() + n);
    model.weights.resize(std::size_t(m * rank));
    Eigen::Map<RowMatrixXf>(model.weights.data(), m, rank) = w;
    model.functions.resize(std::size_t(rank * n));
    Eigen::Map<RowMatrixXf>(model.functions.data(), rank, n) = e;
    vdm_quantize::quantize(model.mean, 1, true, q);
    vdm_quantize::quantize(model.weights, rank, false, q);
    vdm_quantize::quantize(model.functions, rank, true, q);
}

}  // namespace

VdmCompressionError measure_clustered_pca(const VdmRawTable& table,
                                          const VdmClusteredOptions& options,
                                          const VdmCompressed& silhouette) {
    const VdmLayout& layout = table.layout;
    if (options.clusters < 1 || options.clusters > 256 || options.rank < 1 ||
        options.rank > layout.column_count()) {
        throw Error(
            "clustered PCA: clusters must be in [1, 256] (one byte of id per texel) and "
            "the rank in [1, columns], got " +
            std::to_string(options.clusters) + " and " + std::to_string(options.rank));
    }
    const RowMatrixXf filled = vdm_fill_no_hits(table);
    const int feature_rank =
        std::min({options.feature_rank, layout.texel_count(), layout.column_count()});
    const std::vector<int> label = kmeans(vdm_svd::randomized_svd(filled, feature_rank).weights,
                                          options.clusters, options.kmeans_iterations);

    std::vector<ClusterModel> models(std::size_t(options.clusters));
    std::vector<int> slot(label.size());  // a texel's row in its cluster's weights
    for (std::size_t texel = 0; texel < label.size(); ++texel) {
        ClusterModel& model = models[std::size_t(label[texel])];
        slot[texel] = int(model.texels.size());
        model.texels.push_back(int(texel));
    }
    for (ClusterModel& model : models) {
        fit_cluster(filled, model, options.rank, options.quantization);
    }

    const int rank = options.rank;
    const int columns = layout.column_count();
    const VdmBlockReconstruction depth = [&](int first, int count, float* values) {
        for (int i = 0; i < count; ++i) {
            const int texel = first + i;
            const ClusterModel& model = models[std::size_t(label[std::size_t(texel)])];
            const Eigen::Map<const Eigen::RowVectorXf> w(
                model.weights.data() + std::size_t(slot[std::size_t(texel)]) * rank, rank);
            const Eigen::Map<const RowMatrixXf> e(model.functions.data(), rank, columns);
            const Eigen::Map<const Eigen::RowVectorXf> mean(model.mean.data(), columns);
            Eigen::Map<Eigen::RowVectorXf>(values + std::size_t(i) * columns, columns).noalias() =
                mean + w * e;
        }
    };
    const std::int64_t bpv = vdm_quantize::bytes_per_value(options.quantization);
    const std::int64_t silhouette_bytes = std::int64_t(silhouette.silhouette_weights.size() +
                                                       silhouette.silhouette_functions.size()) *
                                          vdm_quantize::bytes_per_value(silhouette.quantization);
    const std::int64_t bytes = (std::int64_t(layout.texel_count()) * rank +
                                std::int64_t(options.clusters) * (rank + 1) * columns) *
                                   bpv +
                               layout.texel_count() + silhouette_bytes;
    return measure_reconstruction(
        table, depth,
        factor_product(silhouette.silhouette_weights, silhouette.silhouette_functions,
                       silhouette.silhouette_rank, layout.silhouette_column_count()),
        bytes);
}

}  // namespace parallax

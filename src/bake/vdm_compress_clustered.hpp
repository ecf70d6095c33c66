// An evaluation-only alternative to the global SVD of vdm_compress.hpp, for the size/error table
// of docs/techniques/vdm_compression.md: clustered PCA (a mixture of local linear models, as
// Wang & Dana 2005 used for their view-dependent textures, with PCA in place of NMF). Texels are
// grouped by k-means on their rows, and each cluster gets its own mean and PCA basis:
//     t(texel, column) ~ mean_k(column) + sum_r W_r(texel) E_{k,r}(column),  k = cluster(texel).
// Each texel then spends its `rank` weights on a basis fitted to texels like it. The renderer
// does not read this form (it would need the cluster id per texel and, at cluster boundaries,
// four evaluations instead of one bilinear one); the sweep measures what it would buy.
#pragma once

#include "bake/vdm_compress.hpp"

namespace parallax {

struct VdmClusteredOptions {
    int clusters = 16;
    int rank = 16;  // components per cluster
    VdmQuantization quantization = VdmQuantization::float16;
    int kmeans_iterations = 20;
    // k-means runs on the texels' coordinates in the table's top singular vectors (the rows'
    // projection), which keeps it cheap and changes distances by the discarded tail only.
    int feature_rank = 32;
};

// Compresses the table's t by clustered PCA and measures it as measure_compression does. The
// hit / no-hit decision is the given SVD table's (its max-polar factors are counted in the
// bytes), so only t differs between the schemes. Bytes: weights (texels x rank), per cluster the
// mean and the basis ((rank + 1) x columns), one byte of cluster id per texel, and the SVD's
// max-polar factors.
VdmCompressionError measure_clustered_pca(const VdmRawTable& table,
                                          const VdmClusteredOptions& options,
                                          const VdmCompressed& silhouette);

}  // namespace parallax

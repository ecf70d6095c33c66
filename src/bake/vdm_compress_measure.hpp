// measure_compression (vdm_compress.hpp) for any reconstruction of the table, so the SVD form and
// the evaluation-only schemes (vdm_compress_clustered.hpp) are measured by the same code.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "bake/vdm_compress.hpp"

namespace parallax {

// Writes the reconstructed values of texels [first, first + count) row by row (count x columns,
// columns = column_count for t, silhouette_column_count for θ_max).
using VdmBlockReconstruction = std::function<void(int first, int count, float* values)>;

// The reconstruction W E of factors stored as VdmCompressed stores them (weights [texel * rank +
// r], functions [r * columns + column]); the vectors must outlive the result.
VdmBlockReconstruction factor_product(const std::vector<float>& weights,
                                      const std::vector<float>& functions, int rank, int columns);

// p95 comes from a histogram whose bins are the floats' top 10 mantissa bits: it is exact to a
// relative 2^-10 (0.1 %), and reported as its bin's upper edge.
VdmCompressionError measure_reconstruction(const VdmRawTable& table,
                                           const VdmBlockReconstruction& depth_fraction,
                                           const VdmBlockReconstruction& max_polar,
                                           std::int64_t stored_bytes);

}  // namespace parallax

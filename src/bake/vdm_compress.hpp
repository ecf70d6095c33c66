// Compression of the VDM table (Wang et al. 2003, section 4.1; docs/techniques/vdm.md): the table
// as a texel_count x column_count matrix A (rows: texels; columns: view direction x curvature)
// is factorized by a truncated SVD, A ~ W E, W the per-texel weight maps and E the
// "eigen-functions" of direction and curvature, and the renderer evaluates
// t = sum_r W_r(u, v) E_r(θ, φ, c) with bilinear W and trilinear E (which is the tensor-product
// interpolation of the truncated table). kVdmNoHit entries are first filled with the last hitting
// polar sample's t (constant continuation in θ, so the matrix stays smooth); whether a ray hits
// is decided by the maximal view polar angle map, factorized the same way.
#pragma once

#include <cstdint>
#include <vector>

#include "bake/vdm_table.hpp"

namespace parallax {

// How the factors are stored (in the file and on the GPU). float16: IEEE half per value.
// unorm8: 8 bits per value with a scale and offset per component (per r), so twice the rank
// fits the same bytes.
enum class VdmQuantization { float16, unorm8 };

// Each refit is one more factorization; the gain per pass has flattened well before this
// (docs/techniques/vdm_compression.md).
constexpr int kMaxVdmRefitPasses = 32;

struct VdmCompressOptions {
    int rank = 32;            // components of t; a multiple of 4 (one RGBA layer per 4)
    int silhouette_rank = 8;  // components of the max-polar map; a multiple of 4
    // unorm8: half float16's bytes for 1-2 % more uv error (docs/techniques/vdm_compression.md).
    VdmQuantization quantization = VdmQuantization::unorm8;
    // Factorize A diag(w) instead of A, w the uv texels per unit of t at each column's polar
    // angle (s tan θ_k size, θ = 0 taking half of θ_1's), then divide w out of E: the truncation
    // then minimises the squared uv error that measure_compression reports, instead of the error
    // in t, which counts steep views (little uv error per unit of t) as much as grazing ones.
    bool uv_weighted = false;
    // Refits of the no-hit entries (vdm_refit_free_entries): after the first factorization each
    // pass sets them to its values and factorizes again, so the components go to the hits instead
    // of the fill. Each pass costs one more factorization.
    int refit_passes = 0;
};

// unorm8 only: a factor's value is offset[r] + scale[r] * code / 255 (the GL unorm8 decode, then
// one multiply-add per component r); empty for float16, whose values are the IEEE halves.
struct VdmFactorCoding {
    std::vector<float> scale;
    std::vector<float> offset;
};

struct VdmCompressed {
    VdmLayout layout;
    int rank = 0;
    int silhouette_rank = 0;
    VdmQuantization quantization = VdmQuantization::float16;
    // The factors as the renderer uses them: quantized and decoded back to float, so the CPU
    // and the GPU read the same numbers the file stores.
    std::vector<float> weights;               // [texel * rank + r]
    std::vector<float> functions;             // [r * column_count + column]
    std::vector<float> silhouette_weights;    // [texel * silhouette_rank + r], radians
    std::vector<float> silhouette_functions;  // [r * silhouette_column_count + column]
    // How each factor is quantized (unorm8; empty for float16). The file stores these and the
    // codes; every value above is exactly the decode of its code.
    VdmFactorCoding weight_coding, function_coding;
    VdmFactorCoding silhouette_weight_coding, silhouette_function_coding;

    // t and θ_max at a table sample, from the factors.
    float depth_fraction(int texel, int column) const;
    float max_polar(int texel, int silhouette_column) const;
    // Bytes of the factors in the file (header and scales not counted).
    std::int64_t stored_bytes() const;
};

// Throws parallax::Error naming --rank / --silhouette-rank when a rank is not a positive
// multiple of 4 or exceeds the matrix.
VdmCompressed compress_vdm(const VdmRawTable& table, const VdmCompressOptions& options);

// The compressed table against the raw one, over every texel and column.
struct VdmCompressionError {
    // |t' - t| * s * tan(θ) * size: the uv error of the hit in table texels, over the samples
    // where the raw table hits (θ = 0 counts, with error 0 by construction of the offset).
    double mean_uv_texels = 0.0;
    double p95_uv_texels = 0.0;
    double max_uv_texels = 0.0;
    // Samples whose hit / no-hit decision (θ_k <= θ_max) differs from the raw table's, as a
    // fraction of all samples.
    double silhouette_mismatch = 0.0;
    // Mean |θ_max' - θ_max| over every (texel, φ, c), in degrees: how far the compressed map moves
    // the silhouette in view angle. The mismatch above counts only samples whose θ_k falls in
    // between, so it depends on how many θ_max lie near a polar sample; this does not.
    double mean_max_polar_degrees = 0.0;
    std::int64_t stored_bytes = 0;
};
VdmCompressionError measure_compression(const VdmRawTable& table, const VdmCompressed& compressed);

}  // namespace parallax

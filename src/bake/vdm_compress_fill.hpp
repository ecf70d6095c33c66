// The VDM table as the matrix the SVD factorizes (vdm_compress.hpp): kVdmNoHit entries filled.
#pragma once

#include <cstdint>
#include <vector>

#include "bake/vdm_compress_svd.hpp"
#include "bake/vdm_table.hpp"

namespace parallax {

// texel_count x column_count, row = texel. Every kVdmNoHit entry of a (texel, φ, c) polar run
// takes the t of the last polar sample before it that hits (constant continuation in θ); entries
// before the first hit (θ = 0 should always hit, but a table need not promise it) take the first
// hit's t, and a run with no hit at all takes 0 (the top surface).
//
// Why fill at all, and why so: the renderer never uses the value of a no-hit sample (the max-polar
// map decides hit / no hit, and a miss discards the pixel), so the entry is free, and the only
// thing that matters is what it costs the factorization. Left at -1 it would be a jump of about
// 1 + t between neighbouring texels and angles wherever the silhouette runs, and a truncated SVD
// spends its components on such jumps and rings around them everywhere else. The constant
// continuation is the smoothest choice that needs no neighbour search: along θ it is flat, and
// between the last hit and θ_max the renderer interpolates towards the same value, so the fill
// also gives the renderer the right t up to the silhouette.
vdm_svd::RowMatrixXf vdm_fill_no_hits(const VdmRawTable& table);

// Rows [first, first + count) of the same, written to `out` (count x column_count).
void vdm_fill_no_hits(const VdmRawTable& table, int first, int count, float* out);

// The no-hit entries as values of their own, for a fill better than the constant continuation:
// row by row, each row's in column order, each starting at the constant continuation.
struct VdmFreeEntries {
    std::vector<std::int64_t> row_start;  // texel_count + 1: row r's entries are [start, next)
    std::vector<int> column;              // each entry's column
    std::vector<float> value;             // its fill
};
VdmFreeEntries vdm_free_entries(const VdmRawTable& table);

// One refit of the free entries (VdmCompressOptions::refit_passes): each moves to the value of
// the factorization weights * functions (texel_count x rank, rank x column_count) at its place,
// and past it by the over-relaxation below. At a step of 1 this is the EM step of low-rank
// approximation with missing entries (Srebro & Jaakkola 2003, "Weighted low-rank
// approximations", section 3): the refilled matrix costs this factorization nothing at its free
// entries, so the best one of the same rank for it fits the hits no worse (in squared error, for
// an exact SVD). The values are not clamped to t's range [0, 1]: measured, a clamp slows the
// descent (spikes, rank 184, 8 EM passes: 0.287 texel against 0.274), and the renderer reads a
// free entry only between a last hit and θ_max, towards which it interpolates.
void vdm_refit_free_entries(VdmFreeEntries& entries, const Eigen::MatrixXf& weights,
                            const Eigen::MatrixXf& functions);

// The step of a refit as a multiple of the EM step: EM converges linearly, each free entry's
// remaining distance shrinking by a factor λ in [0, 1) per pass (λ near 1 where the hits say
// little about it); a step ω maps that factor to |1 - ω (1 - λ)|, which stays below 1 for ω in
// (0, 2) and is smallest for slowly converging λ near ω = 2. Measured (spikes, rank 128, 8
// passes): ω = 1 0.3263 texel, ω = 1.8 0.3149, ω = 2 0.3135 (the last in float, outside this
// code); 1.8 keeps a margin from the edge at 2.
constexpr float kVdmRefitOverRelaxation = 1.8f;

// The filled table as the SVD reads it, computed block by block and never stored whole; the
// no-hit entries take free->value when given, and each column is multiplied by
// column_weights when given (column_count entries). All must outlive the result.
vdm_svd::RowBlocks vdm_filled_rows(const VdmRawTable& table,
                                   const Eigen::RowVectorXf* column_weights = nullptr,
                                   const VdmFreeEntries* free = nullptr);

}  // namespace parallax

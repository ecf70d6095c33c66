// The data kind `horizon`: per texel centre, the elevation of the bilinear height field's horizon
// in K azimuths (Max 1988; Sloan & Cohen 2000), which the shadow method `horizon` reads with any
// technique (shaders/data/horizon_map.glsl gives the definition and the stored form,
// docs/techniques/horizon.md the measurements).
//
// Exact for the bilinear field: along an azimuth from texel centre p the ray crosses cells, and in
// each the field is a quadratic h(t) = c0 + c1 t + c2 t² in the distance t, so the slope
// (h(t) - h(p)) / t peaks at a segment's end or where its derivative vanishes,
// t* = sqrt((c0 - h(p)) / c2) (set d/dt (h(t) - h(p)) / t = 0): three candidates per cell, no
// sampling step to miss a one-texel wall. A cell whose largest corner cannot raise the slope found
// so far is passed over, and the walk ends where even the field's highest texel could not (or one
// tile away). Tiling; depth-independent (the slope is in heights per uv unit).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/texture.hpp"

namespace parallax {

struct HorizonMap {
    int width = 0;     // the material's level-0 texels per row
    int height = 0;    // its rows
    int azimuths = 0;  // K, a multiple of 4 in [4, MAX_HORIZON_AZIMUTHS]
    // [(y * width + x) * azimuths + k]: round(255 a_k), a_k the stored elevation of azimuth k
    // (horizon_map.glsl): atan(HORIZON_REFERENCE_DEPTH s_k) / (π / 2).
    std::vector<std::uint8_t> codes;
};

struct HorizonBakeOptions {
    // Sloan & Cohen had 8 (two RGBA layers); 16 (four) halve the mismatch of 8 on the spiked
    // and grated planes (docs/techniques/horizon.md has the table), at the same two fetches.
    int azimuths = 16;
};

// The most texels per side the bake takes (the sampler's texture limit on common GPUs).
inline constexpr int kHorizonMapSide = 16384;

// Throws parallax::Error naming `flag` unless `azimuths` is a multiple of 4 in
// [4, MAX_HORIZON_AZIMUTHS].
void check_horizon_azimuths(int azimuths, const char* flag);

// The material's level-0 heights (alpha), row-major, W x H: the field the horizon is taken over.
struct HeightField {
    int width = 0;
    int height = 0;
    std::vector<float> heights;
    float highest = 0.0f;  // the largest of them: no slope beyond it is reachable

    float at(int x, int y) const;  // wrapping (the field tiles)
};
HeightField level0_heights(const Texture2D& material);

// The horizon slope s (heights per uv unit, >= 0) from texel centre (x, y) along the azimuth
// (cos phi, sin phi) in uv, over distances t in (0, 1] uv.
double horizon_slope(const HeightField& field, int x, int y, double phi);

// The stored form of a slope: round(255 atan(HORIZON_REFERENCE_DEPTH s) / (π / 2)).
std::uint8_t horizon_code(double slope);

// The map of the material's level-0 heights; `progress` (may be empty) gets the fraction done.
// Throws parallax::Error for a side above kHorizonMapSide or an azimuth count out of range.
HorizonMap bake_horizon_map(const Texture2D& material, int azimuths,
                            const std::function<void(double)>& progress = {});

}  // namespace parallax

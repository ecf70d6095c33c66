// The data kind `horizon` (src/core/data_kinds.cpp): a horizon map, the elevation of the height
// field's horizon seen from each texel centre in K azimuths (Max 1988, "Horizon mapping: shadows
// for bump-mapped surfaces"; Sloan & Cohen 2000, "Interactive Horizon Mapping", whose 8 azimuths
// in two RGBA textures with linear interpolation between neighbours this follows). src/bake/
// horizon_map.hpp bakes it; common/horizon_shadow.glsl reads it; docs/techniques/horizon.md
// gives the layout, the guarantees and the measurements.
//
// Azimuth φ_k = 2π k / K, counter-clockwise from +u in uv (tangent space's x, y). From texel
// centre p with height h(p), the horizon's slope along φ_k is
//     s_k = max over t in (0, 1] of (h(p + t (cos φ_k, sin φ_k)) - h(p)) / t
// (heights per uv unit, the bilinear field, tiling, t in uv units: up to one tile away), at least
// 0: the tangent plane itself. At depth scale d its elevation is atan(d s_k). Stored, independent
// of the depth, as the elevation at the reference depth, a fraction of a right angle:
//     a_k = atan(HORIZON_REFERENCE_DEPTH s_k) / (π / 2),  rounded to a multiple of 1 / 255 (8 bits),
// and read back at depth d as atan(tan(a_k π / 2) d / HORIZON_REFERENCE_DEPTH).
const float HORIZON_REFERENCE_DEPTH = 0.05f;  // uv units: the default depth scale
// K is a multiple of 4 in [4, MAX_HORIZON_AZIMUTHS] (4 per layer of the array texture).
const int MAX_HORIZON_AZIMUTHS = 32;

struct HorizonMapParams {
    int azimuths;  // K
};

// One array texture of K / 4 layers at the material's size, linear within a layer and repeating
// (the field tiles): layer j holds a_{4j}, a_{4j+1}, a_{4j+2}, a_{4j+3} in r, g, b, a.
struct HorizonMap {
    sampler2DArray angles;
    HorizonMapParams params;
};

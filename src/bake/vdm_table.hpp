// The view-dependent displacement table of Wang et al. 2003 (docs/techniques/vdm.md): for every
// texel (u, v) of the material, view direction (θ, φ) in the texel's tangent frame and curvature
// c of the base surface along the view's azimuth, where the view ray meets the detailed surface.
// This header owns the table's axes; the baker (vdm_bake.hpp) fills a raw table, the compressor
// (vdm_compress.hpp) factorizes it, and the renderer reads the compressed form.
//
// What is stored, in this project's conventions (docs/conventions.md): the ray enters the shell
// at the texel centre uv on the top surface, going along -v (v = the unit vector towards the
// eye). t is the fraction of the full depth offset at which it meets the surface:
//     uv_hit = uv + t * full_depth_offset(v, s) = uv - t * s * tan(θ) * (cos φ, sin φ)
// (shaders/common/view.glsl), s the shell depth in uv units. On a flat base t is the hit's depth
// below the top in units of s, 1 - D(uv_hit), in [0, 1]; on a bent base it is still defined by
// the uv equation, so the renderer's uv is exact for every curvature. The paper's d (distance
// along the ray from the top to the hit) is t * s / cos θ on a flat base. Storing t instead of d
// keeps the value bounded and smooth in θ where d grows as 1 / cos θ, so interpolating between
// polar samples (and holding the last one beyond max_polar) works up to grazing angles.
// t = kVdmNoHit marks a ray that leaves the shell without meeting the surface (convex bases at
// grazing angles): those pixels lie outside the silhouette.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace parallax {

inline constexpr float kVdmNoHit = -1.0f;

// The table's sampling; the bake's flags, the file's header and the shader's VdmParams.
struct VdmLayout {
    int size = 128;                // texels per side; ray origins at texel centres (x + 0.5) / size
    int polar_count = 8;           // θ_k = k / (polar_count - 1) * max_polar, k = 0 .. count - 1
    int azimuth_count = 32;        // φ_j = j * 2π / azimuth_count (periodic)
    int curvature_count = 16;      // even; c_i = (i - (count/2 - 1)) / (count/2) * max_curvature
    float max_polar = 1.3962634f;  // 80°, radians; views beyond it reuse the last polar sample
    float max_curvature = 4.0f;    // 1/uv units: covers every built-in mesh (docs/meshes.md)
    float depth_scale = 0.05f;     // the shell depth s (uv units) the table was baked for

    int texel_count() const { return size * size; }
    // One column per direction and curvature: the table is a texel_count x column_count matrix.
    int column_count() const { return polar_count * azimuth_count * curvature_count; }
    int column(int polar, int azimuth, int curvature) const {
        return (curvature * azimuth_count + azimuth) * polar_count + polar;
    }
    // The max-polar-angle map has one column per azimuth and curvature.
    int silhouette_column_count() const { return azimuth_count * curvature_count; }
    int silhouette_column(int azimuth, int curvature) const {
        return curvature * azimuth_count + azimuth;
    }

    float polar_angle(int k) const { return float(k) / float(polar_count - 1) * max_polar; }
    float azimuth(int j) const { return float(j) * 6.28318531f / float(azimuth_count); }
    // Curvature samples: zero is sample count/2 - 1, the most concave -(count/2 - 1)/(count/2)
    // of max_curvature, the most convex exactly max_curvature. Convex is positive (a sphere of
    // radius r has c = +1/r), in 1/uv units: the world curvature times the mesh's uv_scale.
    float curvature(int i) const {
        const int half = curvature_count / 2;
        return float(i - (half - 1)) / float(half) * max_curvature;
    }
};

// The raw table as the bake produces it, before compression.
struct VdmRawTable {
    VdmLayout layout;
    // t at [texel * column_count + column]; texel = y * size + x, row y = 0 at v in [0, 1/size)
    // (GL's first row, as Texture2D's); column = layout.column(k, j, i). kVdmNoHit: no hit.
    std::vector<float> depth_fraction;
    // θ_max(u, v, φ, c) of the paper's maximal view polar angle map: rays steeper than it meet
    // the surface, rays beyond it leave the shell (radians, in [0, π/2]; π/2 where every ray
    // hits, as on flat and concave bases). At [texel * silhouette_column_count + column].
    std::vector<float> max_polar;

    float at(int texel, int column) const {
        return depth_fraction[std::size_t(texel) * layout.column_count() + column];
    }
};

}  // namespace parallax

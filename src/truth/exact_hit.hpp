// The exact hit on the displaced surface near a micro-mesh hit (docs/truth.md, "Exact hits").
//
// The surface truth stands for is S(w) = P(w) - n(w) (1 - D(uv(w))) depth_scale uv_scale(w)
// over each base triangle's barycentrics w, with P, uv, uv_scale and the normal N interpolated
// linearly (n = N / |N|, as the rasterizer normalises it) and D the bilinear level-0 height
// the techniques sample. The micro-mesh is a chord of S through points on the texel centres:
// within a texel cell it misses S by the bilinear twist and, on a curved base, by the sag of
// the normals. Newton's method on S(w) = origin + t direction, started at the micro-mesh hit,
// removes both: the hit is then exact up to float rounding, whatever the density.
#pragma once

#include <optional>

#include "core/texture.hpp"
#include "cpu/screen_triangle.hpp"

namespace parallax {

struct SurfacePoint {
    glm::dvec3 weights;  // on the base triangle's corners
    double t;            // distance along the ray
};

// Refines a hit of the ray (origin, unit direction) at `start` on the base triangle with
// corners a, b, c. Nothing when Newton's method does not converge within a few steps to a
// point within half a texel of the start and inside the triangle (a micro-hit on a chord the
// surface does not reach, at a kink of the bilinear field): the caller keeps the micro-hit, or
// passes over it where it lies above the surface (shell_fraction_above_surface).
std::optional<SurfacePoint> exact_surface_hit(const Varyings& a, const Varyings& b,
                                              const Varyings& c, const Texture2D& texture,
                                              double depth_scale, glm::dvec3 origin,
                                              glm::dvec3 direction, const SurfacePoint& start);

// How far `point` (world units) lies outside the surface along its normal at base weights `w`,
// as a fraction of the shell's depth there: (point - S(w)) . n(w) / (uv_scale depth_scale),
// positive on the eye's side of the displaced surface. For a micro-mesh hit at w it says
// whether the chord there runs above the surface (the ray has not reached it) or below (the ray
// passed through it before the chord). NaN where the shell has no depth (a sphere's pole: no
// displacement), 0 where the interpolated normal vanishes.
double shell_fraction_above_surface(const Varyings& a, const Varyings& b, const Varyings& c,
                                    const Texture2D& texture, double depth_scale, glm::dvec3 w,
                                    glm::dvec3 point);

}  // namespace parallax

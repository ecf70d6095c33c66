// The squared Euclidean distance transform of a sampled function, exact and in linear time:
// Felzenszwalb & Huttenlocher, "Distance Transforms of Sampled Functions", Theory of Computing 8
// (2012), section 2.1 (Algorithm 1, "DT(f)"). For samples f(q) on a grid of spacing s,
//   D(p) = min over q of  s^2 (p - q)^2 + f(q),
// the lower envelope of the parabolas rooted at (q, f(q)): one pass finds which parabola is
// lowest on which interval, a second reads them off. The 2D transform is separable (section 3):
// the 1D transform along every row, then along every column of the result. Here every axis is
// periodic (a tiling texture: q ranges over every copy of the grid), which the paper does not
// treat; the distance bake (distance_bake.hpp) runs one 2D transform per slice of its volume.
#pragma once

#include <span>
#include <vector>

namespace parallax {

// The lower envelope's working arrays, reused across rows (one per thread).
struct DistanceTransformScratch {
    std::vector<double> values;      // f over the row extended by half a period each side
    std::vector<int> roots;          // v: the envelope's parabolas, by root position
    std::vector<double> boundaries;  // z: where parabola k becomes the lowest
};

// One periodic row: out[p] = min over q in [0, n) and integers k of
// spacing^2 (p - q - k n)^2 + f[q], for p in [0, n), n = f.size() = out.size() >= 1. f must be
// finite. With integer f and spacing 1 the result is exact (the envelope's boundaries are
// rationals at least 1/(2n) from any sample they do not hit, so rounding picks no wrong
// parabola, and the value read off is an integer computed exactly).
void periodic_distance_transform_1d(std::span<const double> f, double spacing,
                                    std::span<double> out, DistanceTransformScratch& scratch);

// In place on a width x height grid, row-major (index y * width + x), periodic on both axes:
// grid[p] becomes min over q of sx^2 (px - qx)^2 + sy^2 (py - qy)^2 + grid[q], the nearest copy
// of q on each axis (sx, sy: the spacing along x and along y).
void periodic_distance_transform_2d(std::span<double> grid, int width, int height, double sx,
                                    double sy, DistanceTransformScratch& scratch);

}  // namespace parallax

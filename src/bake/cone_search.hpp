// The branch-and-bound that both cone bakes share (cone_map.cpp: cones the field never enters;
// relaxed_cone_map.cpp: cones no ray leaves the field in): per cell C, the max pyramid's nodes in
// the 3 x 3 tiles around C, depth first, children sorted by their bound, a node's bound its
// distance from C over its rise above C's largest corner (Valasek & Bán, "Quick Cone Map
// Generation on the GPU", Eurographics 2022, use a max-mip the same way), the rise read per
// quadrant from a pyramid of the heights that can limit that quadrant's cones. A node is
// searched while it can lower the ratio of some quadrant whose rays reach it; at one cell the
// kind's rule says what the patch allows. The ratios start at the cap (S - 1) / (top - m)
// (cone_map.hpp) and are rounded down to float, so rounding only narrows a cone.
#pragma once

#include <array>

#include "bake/cone_map.hpp"
#include "bake/max_pyramid.hpp"

namespace parallax {

// Lowers best[q], for each quadrant q in `quadrants` (bit q), to the least ratio that the patch
// with these corners allows a cone of apex `apex` whose cell lies `offset` whole cells from the
// patch's (the patch's first corner minus C's). best[q] holds the quadrant's best so far: only a
// lower ratio matters.
using ConePatchRule = void (*)(glm::vec4 corners, glm::ivec2 offset, int quadrants, double apex,
                               std::array<double, 4>& best);

// Per quadrant, a pyramid over the same cells whose node maxima bound the heights that can lower
// that quadrant's ratios (the field's own pyramid for cones the field never enters; for relaxed
// cones, only the cells the quadrant's rays can come out of).
using ConeBounds = std::array<const MaxPyramid*, 4>;

ConeMap search_cone_map(const MaxPyramid& pyramid, const ConeBounds& bounds, ConePatchRule rule,
                        const ConeBakeOptions& options);

}  // namespace parallax

// The CPU rasterizer: screen triangles binned into square tiles; per tile, a visibility buffer
// (the nearest front-facing triangle at each pixel centre, depth-tested). The renderer then
// shades each covered pixel exactly once, so a technique runs once per pixel, as on a GPU
// with early depth testing.
#pragma once

#include <vector>

#include "cpu/screen_triangle.hpp"

namespace parallax {

constexpr int kTileSize = 32;  // pixels; 1280x720 gives 920 tiles, plenty to balance 2 cores

struct TileRect {
    int x0, y0, x1, y1;  // pixels [x0, x1) x [y0, y1)
};

// Triangles whose screen bounding box touches each tile, in mesh order (so ties in depth
// resolve the same way on every run).
struct TileBins {
    int tiles_x = 0;
    int tiles_y = 0;
    std::vector<std::vector<int>> triangles;  // tile index ty * tiles_x + tx -> triangle indices

    TileRect rect(int tile, int width, int height) const;
};

TileBins bin_triangles(const std::vector<ScreenTriangle>& triangles, int width, int height);

// Screen-space barycentric weights of point p (pixels) in t; all >= 0 inside the triangle.
glm::vec3 screen_weights(const ScreenTriangle& t, glm::vec2 p);
// Perspective-correct attribute weights from screen weights (weights_i / w_i, renormalised).
glm::vec3 perspective_weights(const ScreenTriangle& t, glm::vec3 screen);

// Whether t covers the centre of pixel (x, y): the edge functions of the snapped vertices,
// exact in integers, with the top-left rule for a centre exactly on an edge (on the edge's
// inside-positive orientation, an edge going up the screen, or a horizontal one going right,
// owns its points). Triangles sharing an edge see it with opposite orientations, so each pixel
// centre on it is covered by exactly one of them: no gaps and no double coverage (GL 4.5
// section 14.6.1).
bool covers(const ScreenTriangle& t, int x, int y);

// Nearest covering triangle per pixel of `rect`, row-major within the rect; -1 where none.
void rasterize_tile(const std::vector<ScreenTriangle>& triangles, const std::vector<int>& bin,
                    const TileRect& rect, std::vector<int>& visible);

// The nearest triangle of `bin` covering pixel (x, y) behind depth `front_depth` (NDC) of
// triangle `front` (ties in depth go to later triangles, in bin order, as rasterize_tile breaks
// them); -1 where there is none.
int covering_triangle_behind(const std::vector<ScreenTriangle>& triangles,
                             const std::vector<int>& bin, int x, int y, float front_depth,
                             int front);

}  // namespace parallax

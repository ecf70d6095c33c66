// The data kind `maxmip` (src/core/data_kinds.cpp): the max pyramid of the bilinear height field
// (src/bake/max_pyramid.hpp bakes it; shaders/techniques/maxmip.glsl reads it).
//
// Cell space: x = u W - 0.5, y = v H - 0.5, so the texel centres are the integer points and the
// bilinear cell (i, j) is the square [i, i + 1] x [j, j + 1], its corners the heights of texels
// (i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1), wrapping (the field tiles). A node (x, y) of
// level k covers the cells [x 2^k, min((x + 1) 2^k, W)) x [y 2^k, min((y + 1) 2^k, H)): a
// level's last node is cut at the tile's edge, so no node spans two tiles.
struct MaxPyramidParams {
    int width;      // W: the material's level-0 texels per row, and its cells per row
    int height;     // H: its rows
    int top_level;  // ceil(log2(max(W, H))): the level where one node covers every cell
};

// One 2D texture with top_level + 1 levels, read only by texelFetch at a node (x, y) of level k
// (its sizes are the next powers of two at or above W and H, halved per level; nodes beyond
// the cut are never read). Level 0 texel (i, j) holds cell (i, j)'s four corners (r, g, b, a) =
// (h(i, j), h(i + 1, j), h(i, j + 1), h(i + 1, j + 1)); level k >= 1 holds in red the largest
// corner of every cell the node covers. The bilinear patch never rises above its largest
// corner, so a ray above a node's red never meets the field over that node.
struct MaxPyramid {
    sampler2D pyramid;
    MaxPyramidParams params;
};

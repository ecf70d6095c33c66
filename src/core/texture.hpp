// A sampled texture as OpenGL sees one: a mip chain of RGBA float texels plus sampler state
// (wrap and filter). The GLSL functions in glsl_compat.hpp read it by GL's rules.
#pragma once

#include <vector>

#include "core/glm_config.hpp"
#include "core/image.hpp"

namespace parallax {

enum class Wrap { repeat, clamp_to_edge };
enum class Filter { nearest, linear };
// GL_*_MIPMAP_* minification: which levels a fetch reads. `none` reads level 0 only.
enum class MipFilter { none, nearest, linear };

struct TextureLevel {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> texels;  // row 0 is v in [0, 1/height): GL's first row, bottom of uv
};

struct Texture2D {
    std::vector<TextureLevel> levels;  // level 0 first, each half the size (floor), down to 1x1
    Wrap wrap = Wrap::repeat;
    Filter filter = Filter::linear;  // both magnification and minification within a level
    MipFilter mip_filter = MipFilter::linear;
};

// GL_TEXTURE_2D_ARRAY without mips: `layers` images of width x height, filtered within a layer
// only (a layer index is rounded, never blended), with a wrap mode per axis as GL's sampler has.
// The VDM table's factors live in these (docs/techniques/vdm.md).
struct Texture2DArray {
    int width = 0;
    int height = 0;
    int layers = 0;
    std::vector<glm::vec4> texels;  // [(layer * height + y) * width + x]
    Wrap wrap_s = Wrap::repeat;     // along x
    Wrap wrap_t = Wrap::repeat;     // along y
    Filter filter = Filter::linear;
};

// Builds the full mip chain of `image` (1 to 4 channels; missing channels read as GL does:
// G = B = 0, A = 1). Image row 0 is the top of the picture; it becomes the texture's last row, so
// uv (0,0) is the bottom-left of the picture as in OpenGL. Each level is the 2x2 box average of
// the one above (the odd last row/column of a non-power-of-two level is dropped, like
// glGenerateMipmap's common implementations).
Texture2D make_texture(const ImageF& image, Wrap wrap = Wrap::repeat,
                       Filter filter = Filter::linear, MipFilter mip_filter = MipFilter::linear);

}  // namespace parallax

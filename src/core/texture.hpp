// A sampled texture as OpenGL sees one: a mip chain of RGBA float texels plus sampler state
// (wrap and filter). The GLSL functions in glsl_compat.hpp read it by GL's rules.
#pragma once

#include <cstddef>
#include <vector>

#include "core/glm_config.hpp"
#include "core/image.hpp"

namespace parallax {

enum class Wrap { repeat, clamp_to_edge };
enum class Filter { nearest, linear };
// GL_*_MIPMAP_* minification: which levels a fetch reads. `none` reads level 0 only.
enum class MipFilter { none, nearest, linear };
// The GL internal format a texture is uploaded in. rgba32f keeps every float; r8_unorm keeps the
// red channel as GL_R8, for volumes whose baker wrote only values k / 255 (k an integer in
// [0, 255]) there, which GL_R8 holds exactly: a quarter of the bytes of R32F, a sixteenth of
// RGBA32F. The CPU's sampler reads the floats either way, so the baker must also set green and
// blue to 0 and alpha to 1, as GL reads them from GL_R8. rgba16f keeps four half floats, half the
// bytes of RGBA32F, for data whose baker rounded every value to a half float (core/half_float.hpp),
// which GL_RGBA16F then holds exactly.
enum class TexelStorage { rgba32f, r8_unorm, rgba16f };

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
    TexelStorage storage = TexelStorage::rgba32f;  // on the GPU (r8_unorm is for volumes only)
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
    TexelStorage storage = TexelStorage::rgba32f;  // on the GPU (rgba32f or rgba16f)
};

// GL_TEXTURE_3D with one level, no mips: a volume of width x height x depth texels, trilinear
// (or nearest) with a wrap mode per axis (s, t, r), as GL's sampler has. One level is enough for
// the volumes the techniques read (sphere tracing's distance volume, Donnelly 2005), which are
// sampled at a point, never minified over an area.
struct Texture3D {
    int width = 0;
    int height = 0;
    int depth = 0;
    std::vector<glm::vec4> texels;  // [(z * height + y) * width + x]; z = 0 is r in [0, 1/depth)
    Wrap wrap_s = Wrap::repeat;     // along x
    Wrap wrap_t = Wrap::repeat;     // along y
    Wrap wrap_r = Wrap::repeat;     // along z
    Filter filter = Filter::linear;
    TexelStorage storage = TexelStorage::rgba32f;  // on the GPU

    std::size_t index(int x, int y, int z) const {
        return (std::size_t(z) * std::size_t(height) + std::size_t(y)) * std::size_t(width) +
               std::size_t(x);
    }
};

// width x height texels x `layers` layers of zeros (RGBA 0) with the given wrap modes and
// linear filtering, for a baker to fill. Throws parallax::Error for a size below 1.
Texture2DArray make_texture_2d_array(int width, int height, int layers, Wrap wrap_s, Wrap wrap_t);

// A width x height x depth volume of zero texels (RGBA 0) with the given sampler state, for a
// baker to fill through index(). Throws parallax::Error for a size below 1 on any axis.
Texture3D make_texture_3d(int width, int height, int depth, Wrap wrap_s, Wrap wrap_t, Wrap wrap_r,
                          Filter filter = Filter::linear);

// Builds the full mip chain of `image` (1 to 4 channels; missing channels read as GL does:
// G = B = 0, A = 1). Image row 0 is the top of the picture; it becomes the texture's last row, so
// uv (0,0) is the bottom-left of the picture as in OpenGL. Each level is the 2x2 box average of
// the one above (the odd last row/column of a non-power-of-two level is dropped, like
// glGenerateMipmap's common implementations).
Texture2D make_texture(const ImageF& image, Wrap wrap = Wrap::repeat,
                       Filter filter = Filter::linear, MipFilter mip_filter = MipFilter::linear);

}  // namespace parallax

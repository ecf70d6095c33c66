// The CPU's textures (core/texture.hpp) as OpenGL texture objects: the same texels, level by
// level, and the same sampler state, so GL's filtering reads what glsl_compat.hpp's samplers read.
// The GPU renderer uploads the material and every baked slot through these; the GPU tests check
// the samplers' parity through them too.
#pragma once

#include "core/baked_textures.hpp"
#include "core/texture.hpp"

namespace parallax {

// A texture object: its GL name (the caller deletes it with glDeleteTextures) and the target it
// binds to (GL_TEXTURE_2D, GL_TEXTURE_2D_ARRAY or GL_TEXTURE_3D).
struct GlTexture {
    unsigned name = 0;
    unsigned target = 0;
};

// Each makes a new texture object, immutable storage in RGBA32F (a volume: its `storage`), and
// leaves it bound to its target on the active texture unit.
GlTexture upload_texture_2d(const Texture2D& t);
GlTexture upload_texture_2d_array(const Texture2DArray& a);
GlTexture upload_texture_3d(const Texture3D& v);

// The one of those for the slot's texture type.
GlTexture upload_slot_texture(const BakedSlot& slot);

}  // namespace parallax

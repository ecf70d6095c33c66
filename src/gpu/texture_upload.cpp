#include "gpu/texture_upload.hpp"

#include <variant>

#include <epoxy/gl.h>

namespace parallax {
namespace {

GLint gl_wrap(Wrap w) {
    return w == Wrap::repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
}

GLint gl_filter(Filter f) {
    return f == Filter::linear ? GL_LINEAR : GL_NEAREST;
}

GLenum gl_internal_format(TexelStorage s) {
    switch (s) {
        case TexelStorage::rgba32f:
            return GL_RGBA32F;
        case TexelStorage::r8_unorm:
            return GL_R8;
        case TexelStorage::rgba16f:
            return GL_RGBA16F;
    }
    return GL_RGBA32F;
}

GlTexture new_texture(GLenum target) {
    GlTexture t;
    t.target = target;
    glGenTextures(1, &t.name);
    glBindTexture(target, t.name);
    return t;
}

}  // namespace

// The CPU's own mip chain, level by level, so both sides sample identical texels.
GlTexture upload_texture_2d(const Texture2D& t) {
    const GlTexture g = new_texture(GL_TEXTURE_2D);
    const GLsizei levels = GLsizei(t.levels.size());
    glTexStorage2D(GL_TEXTURE_2D, levels, gl_internal_format(t.storage), t.levels[0].width,
                   t.levels[0].height);
    for (GLsizei i = 0; i < levels; ++i) {
        glTexSubImage2D(GL_TEXTURE_2D, i, 0, 0, t.levels[i].width, t.levels[i].height, GL_RGBA,
                        GL_FLOAT, t.levels[i].texels.data());
    }
    const bool linear = t.filter == Filter::linear;
    GLint min_filter = linear ? GL_LINEAR : GL_NEAREST;
    if (t.mip_filter == MipFilter::nearest) {
        min_filter = linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    } else if (t.mip_filter == MipFilter::linear) {
        min_filter = linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(t.wrap));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(t.wrap));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, gl_filter(t.filter));
    return g;
}

// One level: the layers are the third dimension of the storage.
GlTexture upload_texture_2d_array(const Texture2DArray& a) {
    const GlTexture g = new_texture(GL_TEXTURE_2D_ARRAY);
    glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, gl_internal_format(a.storage), a.width, a.height,
                   a.layers);
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, 0, a.width, a.height, a.layers, GL_RGBA, GL_FLOAT,
                    a.texels.data());
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, gl_wrap(a.wrap_s));
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, gl_wrap(a.wrap_t));
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, gl_filter(a.filter));
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, gl_filter(a.filter));
    return g;
}

// One level (Texture3D has no mips), so the minification filter has no mipmap part.
GlTexture upload_texture_3d(const Texture3D& v) {
    const GlTexture g = new_texture(GL_TEXTURE_3D);
    glTexStorage3D(GL_TEXTURE_3D, 1, gl_internal_format(v.storage), v.width, v.height, v.depth);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, v.width, v.height, v.depth, GL_RGBA, GL_FLOAT,
                    v.texels.data());
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, gl_wrap(v.wrap_s));
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, gl_wrap(v.wrap_t));
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, gl_wrap(v.wrap_r));
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, gl_filter(v.filter));
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, gl_filter(v.filter));
    return g;
}

GlTexture upload_slot_texture(const BakedSlot& slot) {
    struct Upload {
        GlTexture operator()(const Texture2D* t) const { return upload_texture_2d(*t); }
        GlTexture operator()(const Texture2DArray* a) const { return upload_texture_2d_array(*a); }
        GlTexture operator()(const Texture3D* v) const { return upload_texture_3d(*v); }
    };
    // A texture type added to BakedSlot without its upload here fails to compile.
    return std::visit(Upload{}, slot.texture);
}

}  // namespace parallax

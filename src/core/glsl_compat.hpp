// The C++ side of the shared GLSL/C++ subset (DESIGN.md, "One source of truth per technique").
// Shared files in shaders/ are included after this header, inside namespace parallax::shader.
// It supplies what glm lacks of GLSL: samplers and the texture functions, by GL 4.5's rules
// (section 8.14: texel centres at +0.5, wrap before filtering, lambda = log2(rho), trilinear
// blend between floor(lambda) and floor(lambda) + 1), and the INOUT/OUT parameter qualifiers.
//
// Deliberately missing: texture(sampler, uv) with implicit derivatives. Shared code must pass
// an explicit LOD or gradients (DESIGN.md), and leaving it out makes that a compile error here.
#pragma once

#include <cmath>

#include "core/glm_config.hpp"
#include "core/texture.hpp"

// GLSL `inout T x` / `out T x`; the GLSL prelude (shaders/glsl/prelude.glsl) defines the same.
#define INOUT(T) T&
#define OUT(T) T&

namespace parallax::shader {

using namespace glm;

// GLSL's sampler2D: a handle to a texture with its sampler state. Cheap to copy, as in GLSL.
struct sampler2D {
    const Texture2D* texture = nullptr;
};

// GLSL's sampler2DArray.
struct sampler2DArray {
    const Texture2DArray* texture = nullptr;
};

// GLSL's sampler3D.
struct sampler3D {
    const Texture3D* texture = nullptr;
};

namespace detail {

inline int wrap_coordinate(int i, int size, Wrap wrap) {
    if (wrap == Wrap::repeat) {
        const int r = i % size;
        return r < 0 ? r + size : r;
    }
    return i < 0 ? 0 : (i >= size ? size - 1 : i);
}

inline vec4 fetch(const TextureLevel& level, int x, int y, Wrap wrap) {
    x = wrap_coordinate(x, level.width, wrap);
    y = wrap_coordinate(y, level.height, wrap);
    return level.texels[std::size_t(y) * level.width + x];
}

// Brings a coordinate into a range where the texel index fits an int: repeat wraps whole
// periods off (the texture is periodic, so the sample is the same), clamp-to-edge reads the
// edge texel anywhere beyond [-1, 2].
inline float bounded_coordinate(float u, Wrap wrap) {
    if (wrap == Wrap::repeat) {
        return u - std::floor(u);
    }
    return std::fmin(std::fmax(u, -1.0f), 2.0f);
}

// GL 4.5 eq. 8.7-8.10: u' = u * width - 0.5; i0 = floor(u'), alpha = frac(u').
inline vec4 sample_level(const Texture2D& t, int level_index, vec2 uv, Filter filter) {
    const TextureLevel& level = t.levels[level_index];
    const float x = bounded_coordinate(uv.x, t.wrap) * float(level.width);
    const float y = bounded_coordinate(uv.y, t.wrap) * float(level.height);
    if (filter == Filter::nearest) {
        return fetch(level, int(std::floor(x)), int(std::floor(y)), t.wrap);
    }
    const float xs = x - 0.5f;
    const float ys = y - 0.5f;
    const float x0f = std::floor(xs);
    const float y0f = std::floor(ys);
    const float ax = xs - x0f;
    const float ay = ys - y0f;
    // The four texels' wrapped indices, each computed once (this is the renderer's inner loop).
    const int x0 = wrap_coordinate(int(x0f), level.width, t.wrap);
    const int x1 = wrap_coordinate(int(x0f) + 1, level.width, t.wrap);
    const vec4* row0 =
        &level.texels[std::size_t(wrap_coordinate(int(y0f), level.height, t.wrap)) * level.width];
    const vec4* row1 =
        &level.texels[std::size_t(wrap_coordinate(int(y0f) + 1, level.height, t.wrap)) *
                      level.width];
    const vec4 bottom = mix(row0[x0], row0[x1], ax);
    const vec4 top = mix(row1[x0], row1[x1], ax);
    return mix(bottom, top, ay);
}

// A non-finite coordinate is sampled as 0: GL leaves it undefined, and we must never let a
// NaN reach the integer conversion in sample_level.
inline vec2 finite_or_zero(vec2 uv) {
    return vec2(std::isfinite(uv.x) ? uv.x : 0.0f, std::isfinite(uv.y) ? uv.y : 0.0f);
}

// One layer of an array texture, filtered like sample_level but with a wrap mode per axis.
inline vec4 sample_layer(const Texture2DArray& t, int layer, vec2 uv) {
    const vec4* texels = &t.texels[std::size_t(layer) * t.width * t.height];
    const auto at = [&](int x, int y) {
        return texels[std::size_t(wrap_coordinate(y, t.height, t.wrap_t)) * t.width +
                      wrap_coordinate(x, t.width, t.wrap_s)];
    };
    const float x = bounded_coordinate(uv.x, t.wrap_s) * float(t.width);
    const float y = bounded_coordinate(uv.y, t.wrap_t) * float(t.height);
    if (t.filter == Filter::nearest) {
        return at(int(std::floor(x)), int(std::floor(y)));
    }
    const float x0 = std::floor(x - 0.5f);
    const float y0 = std::floor(y - 0.5f);
    const float ax = x - 0.5f - x0;
    const float ay = y - 0.5f - y0;
    const int i = int(x0);
    const int j = int(y0);
    return mix(mix(at(i, j), at(i + 1, j), ax), mix(at(i, j + 1), at(i + 1, j + 1), ax), ay);
}

// The same for a 3D texture coordinate.
inline vec3 finite_or_zero(vec3 p) {
    return vec3(finite_or_zero(vec2(p)), std::isfinite(p.z) ? p.z : 0.0f);
}

// The 3D case of GL 4.5 section 8.14.2: eqs. 8.7-8.10 on each axis (u' = u * size - 0.5,
// i0 = floor(u'), alpha = frac(u'), i1 = i0 + 1, each wrapped by its own axis' mode), and the
// eight texels weighted by products of (1 - alpha) or alpha per axis.
inline vec4 sample_volume(const Texture3D& t, vec3 p) {
    const float x = bounded_coordinate(p.x, t.wrap_s) * float(t.width);
    const float y = bounded_coordinate(p.y, t.wrap_t) * float(t.height);
    const float z = bounded_coordinate(p.z, t.wrap_r) * float(t.depth);
    if (t.filter == Filter::nearest) {
        return t.texels[t.index(wrap_coordinate(int(std::floor(x)), t.width, t.wrap_s),
                                wrap_coordinate(int(std::floor(y)), t.height, t.wrap_t),
                                wrap_coordinate(int(std::floor(z)), t.depth, t.wrap_r))];
    }
    const float x0f = std::floor(x - 0.5f);
    const float y0f = std::floor(y - 0.5f);
    const float z0f = std::floor(z - 0.5f);
    const float ax = x - 0.5f - x0f;
    const float ay = y - 0.5f - y0f;
    const float az = z - 0.5f - z0f;
    // The two wrapped indices per axis, each computed once (a sphere tracer's inner loop).
    const int x0 = wrap_coordinate(int(x0f), t.width, t.wrap_s);
    const int x1 = wrap_coordinate(int(x0f) + 1, t.width, t.wrap_s);
    const int y0 = wrap_coordinate(int(y0f), t.height, t.wrap_t);
    const int y1 = wrap_coordinate(int(y0f) + 1, t.height, t.wrap_t);
    const int z0 = wrap_coordinate(int(z0f), t.depth, t.wrap_r);
    const int z1 = wrap_coordinate(int(z0f) + 1, t.depth, t.wrap_r);
    const auto slice = [&](int zi) {
        const vec4* row0 = &t.texels[t.index(0, y0, zi)];
        const vec4* row1 = &t.texels[t.index(0, y1, zi)];
        return mix(mix(row0[x0], row0[x1], ax), mix(row1[x0], row1[x1], ax), ay);
    };
    return mix(slice(z0), slice(z1), az);
}

}  // namespace detail

// GL 4.5 section 8.14.2 for arrays: the layer is clamp(floor(layer + 0.5), 0, layers - 1), and
// the texture has no mips here, so the LOD selects nothing.
inline vec4 textureLod(sampler2DArray s, vec3 uv_layer, float /*lod*/) {
    const Texture2DArray& t = *s.texture;
    const float layer = std::isfinite(uv_layer.z) ? std::floor(uv_layer.z + 0.5f) : 0.0f;
    const int clamped = int(std::fmin(std::fmax(layer, 0.0f), float(t.layers - 1)));
    return detail::sample_layer(t, clamped, detail::finite_or_zero(vec2(uv_layer)));
}

// GL 4.5 section 8.14.1-8.14.3: lambda <= 0 magnifies from level 0; otherwise the mipmap
// filter picks or blends levels floor(lambda) and floor(lambda) + 1, clamped to the chain.
inline vec4 textureLod(sampler2D s, vec2 uv, float lod) {
    const Texture2D& t = *s.texture;
    uv = detail::finite_or_zero(uv);
    const int last = int(t.levels.size()) - 1;
    if (!(lod > 0.0f) || t.mip_filter == MipFilter::none || last == 0) {
        return detail::sample_level(t, 0, uv, t.filter);
    }
    lod = std::fmin(lod, float(last));
    if (t.mip_filter == MipFilter::nearest) {
        // GL eq. 8.12: nearest level is ceil(lambda + 0.5) - 1.
        const int level = int(std::ceil(lod + 0.5f)) - 1;
        return detail::sample_level(t, level < 0 ? 0 : level, uv, t.filter);
    }
    const int level0 = int(std::floor(lod));
    const int level1 = level0 < last ? level0 + 1 : last;
    const float blend = lod - float(level0);
    const vec4 a = detail::sample_level(t, level0, uv, t.filter);
    if (blend == 0.0f) {
        return a;
    }
    return mix(a, detail::sample_level(t, level1, uv, t.filter), blend);
}

// GL 4.5 eq. 8.3-8.6 (isotropic): rho = max(|d(uv*size)/dx|, |d(uv*size)/dy|), lambda = log2.
inline vec4 textureGrad(sampler2D s, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
    const TextureLevel& base = s.texture->levels[0];
    const vec2 size(float(base.width), float(base.height));
    const float rho = std::fmax(length(duv_dx * size), length(duv_dy * size));
    return textureLod(s, uv, rho > 0.0f && std::isfinite(rho) ? std::log2(rho) : 0.0f);
}

inline ivec2 textureSize(sampler2D s, int lod) {
    const TextureLevel& level = s.texture->levels[lod];
    return ivec2(level.width, level.height);
}

// Out-of-range texel or level reads as zero (GL robust-access behaviour).
inline vec4 texelFetch(sampler2D s, ivec2 texel, int lod) {
    const Texture2D& t = *s.texture;
    if (lod < 0 || lod >= int(t.levels.size())) {
        return vec4(0.0f);
    }
    const TextureLevel& level = t.levels[lod];
    if (texel.x < 0 || texel.y < 0 || texel.x >= level.width || texel.y >= level.height) {
        return vec4(0.0f);
    }
    return level.texels[std::size_t(texel.y) * level.width + texel.x];
}

// GL 4.5 section 8.14.2 for a 3D texture; it has one level here, so the LOD selects nothing.
inline vec4 textureLod(sampler3D s, vec3 p, float /*lod*/) {
    return detail::sample_volume(*s.texture, detail::finite_or_zero(p));
}

// Level 0's size, the only level (any other lod is undefined in GL).
inline ivec3 textureSize(sampler3D s, int /*lod*/) {
    return ivec3(s.texture->width, s.texture->height, s.texture->depth);
}

// Out-of-range texel or level reads as zero (GL robust-access behaviour), as for sampler2D.
inline vec4 texelFetch(sampler3D s, ivec3 texel, int lod) {
    const Texture3D& t = *s.texture;
    if (lod != 0 || texel.x < 0 || texel.y < 0 || texel.z < 0 || texel.x >= t.width ||
        texel.y >= t.height || texel.z >= t.depth) {
        return vec4(0.0f);
    }
    return t.texels[t.index(texel.x, texel.y, texel.z)];
}

}  // namespace parallax::shader

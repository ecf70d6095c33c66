// GLSL's sampler3D in src/core/glsl_compat.hpp against closed forms from GL 4.5's rules
// (section 8.14.2 on three axes): texel centres at +0.5, trilinear weights, a wrap mode per axis
// (s, t, r) applied before filtering, and coordinates of any size or NaN reading finite texels.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "core/glsl_compat.hpp"
#include "core/texture.hpp"

namespace parallax::shader {
namespace {

// Trilinear weights that are 0, 1/2 or 1 and values that are small integers are exact in float;
// elsewhere the three nested mixes of values below ~40 round by a few ulps of 40 (~4e-6).
constexpr float kExact = 1e-5f;

// 5 x 4 x 3 (a different size per axis, so a swapped axis shows), texel (x, y, z) = value(...)
// in every channel.
template <class F>
Texture3D volume(Wrap s, Wrap t, Wrap r, Filter filter, F value) {
    Texture3D v = make_texture_3d(5, 4, 3, s, t, r, filter);
    for (int z = 0; z < v.depth; ++z) {
        for (int y = 0; y < v.height; ++y) {
            for (int x = 0; x < v.width; ++x) {
                v.texels[v.index(x, y, z)] = vec4(value(x, y, z));
            }
        }
    }
    return v;
}

// Every texel distinct: x + 10 y + 100 z.
float digits(int x, int y, int z) {
    return float(x + 10 * y + 100 * z);
}

Texture3D grid(Wrap wrap, Filter filter = Filter::linear) {
    return volume(wrap, wrap, wrap, filter, digits);
}

vec3 centre(int x, int y, int z) {
    return vec3((float(x) + 0.5f) / 5.0f, (float(y) + 0.5f) / 4.0f, (float(z) + 0.5f) / 3.0f);
}

float sample(const Texture3D& v, vec3 p) {
    return textureLod(sampler3D{&v}, p, 0.0f).x;
}

TEST(Sampler3D, MakeTexture3DIsZeroWithItsSamplerState) {
    const Texture3D v =
        make_texture_3d(3, 2, 4, Wrap::repeat, Wrap::clamp_to_edge, Wrap::repeat, Filter::nearest);
    EXPECT_EQ(v.texels.size(), 3u * 2u * 4u);
    EXPECT_EQ(v.wrap_t, Wrap::clamp_to_edge);
    EXPECT_EQ(v.filter, Filter::nearest);
    for (const vec4& t : v.texels) {
        EXPECT_EQ(t, vec4(0.0f));
    }
    EXPECT_EQ(v.index(2, 1, 3), std::size_t((3 * 2 + 1) * 3 + 2));
    EXPECT_EQ(textureSize(sampler3D{&v}, 0), ivec3(3, 2, 4));
    EXPECT_THROW(make_texture_3d(3, 0, 4, Wrap::repeat, Wrap::repeat, Wrap::repeat), Error);
}

TEST(Sampler3D, TexelCentresReturnTheTexel) {
    for (Wrap wrap : {Wrap::repeat, Wrap::clamp_to_edge}) {
        for (Filter filter : {Filter::linear, Filter::nearest}) {
            const Texture3D v = grid(wrap, filter);
            for (int z = 0; z < 3; ++z) {
                for (int y = 0; y < 4; ++y) {
                    for (int x = 0; x < 5; ++x) {
                        // At a centre every weight is 0 or 1, so the texel comes back exactly.
                        EXPECT_EQ(sample(v, centre(x, y, z)), digits(x, y, z))
                            << x << "," << y << "," << z;
                    }
                }
            }
        }
    }
}

// Trilinear interpolation reproduces a field linear in each coordinate exactly between the first
// and last texel centres, wherever the weights fall; one field per channel, so a channel or an
// axis mixed up shows.
TEST(Sampler3D, TrilinearReproducesALinearField) {
    const vec4 a(1.0f, -2.0f, 0.5f, 3.0f), b(2.0f, 0.25f, -1.0f, 0.0f), c(-3.0f, 1.0f, 0.0f, 2.0f),
        d(0.5f, 4.0f, 2.0f, -1.5f);
    const auto field = [&](vec3 q) { return a + b * q.x + c * q.y + d * q.z; };
    Texture3D v = make_texture_3d(5, 4, 3, Wrap::repeat, Wrap::clamp_to_edge, Wrap::repeat);
    for (int z = 0; z < 3; ++z) {
        for (int y = 0; y < 4; ++y) {
            for (int x = 0; x < 5; ++x) {
                v.texels[v.index(x, y, z)] = field(vec3(x, y, z));
            }
        }
    }
    std::mt19937 random(3);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int i = 0; i < 1000; ++i) {
        // A point between the centres: texel coordinates q in [0, size - 1] on every axis.
        const vec3 q(4.0f * unit(random), 3.0f * unit(random), 2.0f * unit(random));
        const vec3 p = (q + 0.5f) / vec3(5.0f, 4.0f, 3.0f);
        const vec4 s = textureLod(sampler3D{&v}, p, 0.0f);
        const vec4 expected = field(q);
        for (int ch = 0; ch < 4; ++ch) {
            EXPECT_NEAR(s[ch], expected[ch], kExact) << q.x << "," << q.y << "," << q.z;
        }
    }
}

TEST(Sampler3D, HalfWayBetweenCentresAverages) {
    const Texture3D v = grid(Wrap::clamp_to_edge);
    // x = 2/5 is the face between columns 1 and 2 of row 1, slice 1.
    EXPECT_NEAR(sample(v, vec3(2.0f / 5, centre(0, 1, 1).y, centre(0, 1, 1).z)),
                0.5f * (digits(1, 1, 1) + digits(2, 1, 1)), kExact);
    // z = 1/3 lies between slices 0 and 1.
    EXPECT_NEAR(sample(v, vec3(centre(3, 2, 0).x, centre(3, 2, 0).y, 1.0f / 3)),
                0.5f * (digits(3, 2, 0) + digits(3, 2, 1)), kExact);
    // The corner shared by the eight texels (1..2, 1..2, 0..1): their average, 1.5 + 15 + 50.
    EXPECT_NEAR(sample(v, vec3(2.0f / 5, 2.0f / 4, 1.0f / 3)), 66.5f, kExact);
}

// Each axis by its own wrap mode: at p = 0 on an axis, half a texel before the first centre,
// repeat blends the first texel half and half with the last; clamp-to-edge reads the first.
TEST(Sampler3D, RepeatBlendsWithTheOppositeFaceAndClampReadsTheEdge) {
    const Texture3D v =
        volume(Wrap::repeat, Wrap::clamp_to_edge, Wrap::repeat, Filter::linear, digits);
    const vec3 c = centre(2, 1, 1);
    EXPECT_NEAR(sample(v, vec3(0.0f, c.y, c.z)), 0.5f * (digits(4, 1, 1) + digits(0, 1, 1)),
                kExact);
    EXPECT_NEAR(sample(v, vec3(1.0f, c.y, c.z)), 0.5f * (digits(4, 1, 1) + digits(0, 1, 1)),
                kExact);
    EXPECT_NEAR(sample(v, vec3(c.x, 0.0f, c.z)), digits(2, 0, 1), kExact);
    EXPECT_NEAR(sample(v, vec3(c.x, 1.0f, c.z)), digits(2, 3, 1), kExact);
    EXPECT_NEAR(sample(v, vec3(c.x, c.y, 0.0f)), 0.5f * (digits(2, 1, 2) + digits(2, 1, 0)),
                kExact);
    // Far outside: clamp-to-edge reads the edge texel, repeat the texel one period back.
    EXPECT_NEAR(sample(v, vec3(c.x, -3.7f, c.z)), digits(2, 0, 1), kExact);
    EXPECT_NEAR(sample(v, vec3(c.x, 5.2f, c.z)), digits(2, 3, 1), kExact);
    // Whole periods away on the repeat axes (-1.5 and 3.5 are exact in float): the same texel.
    EXPECT_NEAR(sample(v, vec3(c.x - 2.0f, c.y, c.z + 3.0f)), digits(2, 1, 1), kExact);
}

TEST(Sampler3D, NearestPicksTheTexelContainingThePoint) {
    const Texture3D v = grid(Wrap::repeat, Filter::nearest);
    // Anywhere inside texel (3, 2, 1): x in [0.6, 0.8), y in [0.5, 0.75), z in [1/3, 2/3).
    for (vec3 p : {vec3(0.6f, 0.5f, 0.34f), vec3(0.79f, 0.74f, 0.66f), vec3(0.7f, 0.6f, 0.5f)}) {
        EXPECT_EQ(sample(v, p), digits(3, 2, 1)) << p.x << "," << p.y << "," << p.z;
    }
    // Repeat wraps before picking: x = -0.1 is in column 4, z = 1.1 in slice 0.
    EXPECT_EQ(sample(v, vec3(-0.1f, 0.6f, 1.1f)), digits(4, 2, 0));
}

TEST(Sampler3D, HugeAndNonFiniteCoordinatesReadFiniteTexels) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const float huge = 3e38f;  // near FLT_MAX: times a size, it would overflow any int
    for (Wrap wrap : {Wrap::repeat, Wrap::clamp_to_edge}) {
        for (Filter filter : {Filter::linear, Filter::nearest}) {
            const Texture3D v = grid(wrap, filter);
            for (vec3 p : {vec3(huge, -huge, 0.3f), vec3(-1e9f, 2e9f, 1e20f), vec3(nan, 0.3f, 0.3f),
                           vec3(0.3f, 0.3f, nan), vec3(inf, -inf, nan), vec3(-huge)}) {
                const vec4 r = textureLod(sampler3D{&v}, p, 0.0f);
                for (int c = 0; c < 4; ++c) {
                    // Any filter result is a convex combination of texels, in [0, 234].
                    ASSERT_TRUE(std::isfinite(r[c])) << p.x << "," << p.y << "," << p.z;
                    EXPECT_GE(r[c], 0.0f);
                    EXPECT_LE(r[c], digits(4, 3, 2));
                }
            }
        }
    }
}

TEST(Sampler3D, TexelFetchReadsExactTexelsAndZeroOutOfRange) {
    const Texture3D v = grid(Wrap::repeat);
    const sampler3D s{&v};
    EXPECT_EQ(texelFetch(s, ivec3(4, 3, 2), 0), vec4(digits(4, 3, 2)));
    EXPECT_EQ(texelFetch(s, ivec3(1, 2, 0), 0), vec4(digits(1, 2, 0)));
    // Out of range on any axis, or a level other than the only one: zero, not wrapped.
    for (ivec3 t :
         {ivec3(5, 0, 0), ivec3(0, 4, 0), ivec3(0, 0, 3), ivec3(-1, 0, 0), ivec3(0, 0, -1)}) {
        EXPECT_EQ(texelFetch(s, t, 0), vec4(0.0f)) << t.x << "," << t.y << "," << t.z;
    }
    EXPECT_EQ(texelFetch(s, ivec3(1, 1, 1), 1), vec4(0.0f));
    EXPECT_EQ(texelFetch(s, ivec3(1, 1, 1), -1), vec4(0.0f));
}

}  // namespace
}  // namespace parallax::shader

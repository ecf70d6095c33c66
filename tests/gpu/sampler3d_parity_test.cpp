// CPU/GPU parity of sampler3D: a volume uploaded by gpu/texture_upload.hpp (the renderer's path
// for a baked 3D slot) and sampled by OpenGL (llvmpipe here, a real GPU elsewhere) agrees with
// glsl_compat.hpp's textureLod and texelFetch at the same points. Tolerances and why:
// - linear filtering: GL 4.5 section 8.14.2 leaves the precision of the weights alpha, beta,
//   gamma to the implementation, and GPUs' filtering units keep 8 fractional bits (NVIDIA's:
//   9-bit fixed point, CUDA guide, "Linear Filtering"), so each axis' weight may be off by 2^-8
//   and the sample by 2^-8 times the largest step between neighbouring texels along it; the
//   texels here are in [0, 1], so at most 3 * 2^-8 over the three axes. llvmpipe filters
//   RGBA32F with float weights: its worst error here is ~1.2e-7 (recorded as a property of
//   the test), and a wrap mode swapped on one axis is off by up to ~0.8;
// - nearest filtering and texelFetch: no weights, the same texel, so exact, except a point
//   within 1e-4 texel of a texel boundary, where the GPU's rounding of p * size may pick the
//   neighbour (the random points make that rare; those are skipped).
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "core/glsl_compat.hpp"
#include "core/shader_sources.hpp"
#include "core/texture.hpp"
#include "gpu/gl_context.hpp"
#include "gpu/gl_program.hpp"
#include "gpu/texture_upload.hpp"

namespace parallax {
namespace {

constexpr int kColumns = 64;  // points per row of the output (one per pixel)
constexpr int kRows = 16;
constexpr float kLinearTolerance = 3.0f / 256.0f;

HeadlessGlContext& context() {
    static HeadlessGlContext c;
    return c;
}

// A triangle covering the viewport; each pixel reads its point from u_points and writes the
// volume there: sampled (u_fetch = 0) or fetched at the point's integer texel (u_fetch = 1).
AssembledGlsl glsl(const std::string& name, const std::string& source) {
    AssembledGlsl g;
    g.source = source;
    g.files = {{1, name}};
    return g;
}

const char* kVertex = R"(#version 450 core
void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(corner * 2.0f - 1.0f, 0.0f, 1.0f);
}
)";

const char* kFragment = R"(#version 450 core
layout(binding = 0) uniform sampler3D u_volume;
layout(binding = 1) uniform sampler2D u_points;
uniform int u_fetch;
layout(location = 0) out vec4 o_value;
void main() {
    vec3 p = texelFetch(u_points, ivec2(gl_FragCoord.xy), 0).xyz;
    o_value = u_fetch == 1 ? texelFetch(u_volume, ivec3(p), 0) : textureLod(u_volume, p, 0.0f);
}
)";

// Random texels in [0, 1], a different value per channel. 5 x 4 x 3: a different size per
// axis, so a swapped axis shows.
Texture3D random_volume(Wrap s, Wrap t, Wrap r, Filter filter) {
    Texture3D v = make_texture_3d(5, 4, 3, s, t, r, filter);
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (glm::vec4& texel : v.texels) {
        texel = glm::vec4(unit(random), unit(random), unit(random), unit(random));
    }
    return v;
}

// kColumns x kRows points, rows from the bottom as GL reads them.
std::vector<glm::vec4> points(float low, float high) {
    std::mt19937 random(11);
    std::uniform_real_distribution<float> in(low, high);
    std::vector<glm::vec4> p(kColumns * kRows);
    for (glm::vec4& q : p) {
        q = glm::vec4(in(random), in(random), in(random), 0.0f);
    }
    return p;
}

// The GPU's value of the volume at each point (fetch: at its integer texel).
std::vector<glm::vec4> gpu_values(const Texture3D& v, const std::vector<glm::vec4>& at,
                                  bool fetch) {
    context();
    const GLuint program =
        compile_program(glsl("sampler3d.vert", kVertex), glsl("sampler3d.frag", kFragment));
    glActiveTexture(GL_TEXTURE0);
    const GlTexture volume = upload_texture_3d(v);
    Texture2D point_texture;
    point_texture.levels.push_back({kColumns, kRows, at});
    point_texture.wrap = Wrap::clamp_to_edge;
    point_texture.filter = Filter::nearest;
    point_texture.mip_filter = MipFilter::none;
    glActiveTexture(GL_TEXTURE1);
    const GlTexture point_names = upload_texture_2d(point_texture);
    glActiveTexture(GL_TEXTURE0);

    GLuint target = 0, framebuffer = 0, vao = 0;
    glGenTextures(1, &target);
    glBindTexture(GL_TEXTURE_2D, target);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, kColumns, kRows);
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target, 0);
    EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
    glViewport(0, 0, kColumns, kRows);
    glGenVertexArrays(1, &vao);  // the core profile draws only with a vertex array bound
    glBindVertexArray(vao);
    glBindTexture(GL_TEXTURE_3D, volume.name);
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "u_fetch"), fetch ? 1 : 0);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<glm::vec4> values(at.size());
    glReadPixels(0, 0, kColumns, kRows, GL_RGBA, GL_FLOAT, values.data());
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

    glDeleteVertexArrays(1, &vao);
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteTextures(1, &target);
    glDeleteTextures(1, &point_names.name);
    glDeleteTextures(1, &volume.name);
    glDeleteProgram(program);
    return values;
}

// Whether p lies within 1e-4 texel of a texel boundary on some axis.
bool near_a_boundary(const Texture3D& v, glm::vec3 p) {
    const glm::vec3 x = p * glm::vec3(float(v.width), float(v.height), float(v.depth));
    const glm::vec3 off = glm::abs(x - glm::round(x));
    return off.x < 1e-4f || off.y < 1e-4f || off.z < 1e-4f;
}

// The largest difference of any channel between the CPU's and the GPU's samples.
float worst_sample_error(const Texture3D& v, const std::vector<glm::vec4>& at) {
    const std::vector<glm::vec4> gpu = gpu_values(v, at, false);
    float worst = 0.0f;
    for (std::size_t i = 0; i < at.size(); ++i) {
        if (v.filter == Filter::nearest && near_a_boundary(v, glm::vec3(at[i]))) {
            continue;
        }
        const glm::vec4 cpu = shader::textureLod(shader::sampler3D{&v}, glm::vec3(at[i]), 0.0f);
        for (int c = 0; c < 4; ++c) {
            worst = std::fmax(worst, std::fabs(cpu[c] - gpu[i][c]));
        }
    }
    return worst;
}

TEST(GpuSampler3D, TrilinearMatchesTheCpuWithEachWrapModePerAxis) {
    // [-0.3, 1.3] on every axis: inside, across every face and beyond it, so both wrap modes
    // act on each axis in one of the two volumes.
    const std::vector<glm::vec4> at = points(-0.3f, 1.3f);
    for (const Texture3D& v :
         {random_volume(Wrap::repeat, Wrap::clamp_to_edge, Wrap::repeat, Filter::linear),
          random_volume(Wrap::clamp_to_edge, Wrap::repeat, Wrap::clamp_to_edge, Filter::linear)}) {
        const float worst = worst_sample_error(v, at);
        EXPECT_LE(worst, kLinearTolerance) << "wrap s " << int(v.wrap_s);
        RecordProperty("worst_linear_error_wrap_s_" + std::to_string(int(v.wrap_s)),
                       std::to_string(double(worst) * 1e9) + "e-9");
    }
}

TEST(GpuSampler3D, NearestMatchesTheCpuExactly) {
    const std::vector<glm::vec4> at = points(-0.3f, 1.3f);
    const Texture3D v =
        random_volume(Wrap::repeat, Wrap::clamp_to_edge, Wrap::repeat, Filter::nearest);
    EXPECT_EQ(worst_sample_error(v, at), 0.0f);
}

TEST(GpuSampler3D, TexelFetchMatchesTheCpuExactly) {
    // Integer texels in range only: out of range, GL leaves texelFetch undefined without a
    // robust context (GL 4.5 section 11.1.3.2), where the CPU reads zero.
    const Texture3D v = random_volume(Wrap::repeat, Wrap::repeat, Wrap::repeat, Filter::linear);
    std::vector<glm::vec4> at = points(0.0f, 1.0f);
    for (glm::vec4& p : at) {
        // min: a float uniform distribution may round up to its upper end.
        p = glm::min(glm::floor(p * glm::vec4(5.0f, 4.0f, 3.0f, 0.0f)), glm::vec4(4, 3, 2, 0));
    }
    const std::vector<glm::vec4> gpu = gpu_values(v, at, true);
    for (std::size_t i = 0; i < at.size(); ++i) {
        const glm::ivec3 t(at[i]);
        EXPECT_EQ(shader::texelFetch(shader::sampler3D{&v}, t, 0), gpu[i])
            << t.x << "," << t.y << "," << t.z;
    }
}

}  // namespace
}  // namespace parallax

#include "gpu/gpu_renderer.hpp"

#include <chrono>
#include <cmath>
#include <cstddef>

#include <epoxy/gl.h>

#include "core/error.hpp"
#include "core/shader_sources.hpp"
#include "cpu/cpu_renderer.hpp"
#include "gpu/gl_context.hpp"
#include "gpu/gl_program.hpp"

namespace parallax {
namespace {

constexpr int kTargets = 3;  // colour, aov0 (u, v, depth, mask), aov1 (fetches, shadow, ...)

// The GL objects of one frame; released when it goes out of scope.
struct FrameObjects {
    GLuint vao = 0, vertices = 0, indices = 0, texture = 0, framebuffer = 0, depth = 0, query = 0;
    GLuint targets[kTargets] = {};

    ~FrameObjects() {
        glDeleteQueries(1, &query);
        glDeleteRenderbuffers(1, &depth);
        glDeleteTextures(kTargets, targets);
        glDeleteFramebuffers(1, &framebuffer);
        glDeleteTextures(1, &texture);
        glDeleteBuffers(1, &indices);
        glDeleteBuffers(1, &vertices);
        glDeleteVertexArrays(1, &vao);
    }
};

void upload_mesh(const Mesh& mesh, FrameObjects& o) {
    glGenVertexArrays(1, &o.vao);
    glBindVertexArray(o.vao);
    glGenBuffers(1, &o.vertices);
    glBindBuffer(GL_ARRAY_BUFFER, o.vertices);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(Vertex)),
                 mesh.vertices.data(), GL_STATIC_DRAW);
    const auto attribute = [](GLuint index, GLint size, std::size_t offset) {
        glEnableVertexAttribArray(index);
        glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                              reinterpret_cast<const void*>(offset));
    };
    attribute(0, 3, offsetof(Vertex, position));
    attribute(1, 3, offsetof(Vertex, normal));
    attribute(2, 3, offsetof(Vertex, tangent));
    attribute(3, 1, offsetof(Vertex, bitangent_sign));
    attribute(4, 2, offsetof(Vertex, uv));
    attribute(5, 1, offsetof(Vertex, uv_scale));
    glGenBuffers(1, &o.indices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, o.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.triangles.size() * sizeof(glm::uvec3)),
                 mesh.triangles.data(), GL_STATIC_DRAW);
}

// The CPU's own mip chain, level by level, so both sides sample identical texels; sampler
// state as in Texture2D (repeat, trilinear).
void upload_texture(const Texture2D& t, FrameObjects& o) {
    glGenTextures(1, &o.texture);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, o.texture);
    const GLsizei levels = GLsizei(t.levels.size());
    glTexStorage2D(GL_TEXTURE_2D, levels, GL_RGBA32F, t.levels[0].width, t.levels[0].height);
    for (GLsizei i = 0; i < levels; ++i) {
        glTexSubImage2D(GL_TEXTURE_2D, i, 0, 0, t.levels[i].width, t.levels[i].height, GL_RGBA,
                        GL_FLOAT, t.levels[i].texels.data());
    }
    const GLint wrap = t.wrap == Wrap::repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    const bool linear = t.filter == Filter::linear;
    GLint min_filter = linear ? GL_LINEAR : GL_NEAREST;
    if (t.mip_filter == MipFilter::nearest) {
        min_filter = linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    } else if (t.mip_filter == MipFilter::linear) {
        min_filter = linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, linear ? GL_LINEAR : GL_NEAREST);
}

void make_framebuffer(int width, int height, FrameObjects& o) {
    glGenFramebuffers(1, &o.framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, o.framebuffer);
    glGenTextures(kTargets, o.targets);
    GLenum buffers[kTargets];
    for (int i = 0; i < kTargets; ++i) {
        glBindTexture(GL_TEXTURE_2D, o.targets[i]);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, width, height);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_TEXTURE_2D,
                               o.targets[i], 0);
        buffers[i] = GL_COLOR_ATTACHMENT0 + i;
    }
    glDrawBuffers(kTargets, buffers);
    glGenRenderbuffers(1, &o.depth);
    glBindRenderbuffer(GL_RENDERBUFFER, o.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, o.depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        throw Error("the GPU cannot render to three RGBA32F targets of " + std::to_string(width) +
                    "x" + std::to_string(height));
    }
}

void set_uniforms(GLuint program, const Scene& scene) {
    const SceneDescription& d = scene.description;
    const auto at = [&](const char* name) { return glGetUniformLocation(program, name); };
    const glm::mat4 view_projection =
        d.camera.projection(float(d.width) / float(d.height)) * d.camera.view();
    const glm::mat3 linear(scene.mesh.model);
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
    // As transform_mesh in src/cpu/coarse_surface.cpp.
    const float uv_factor = std::cbrt(std::fabs(glm::determinant(linear))) /
                            std::sqrt(std::fabs(glm::determinant(glm::mat2(scene.uv_transform))));
    glUniformMatrix4fv(at("u_model"), 1, GL_FALSE, &scene.mesh.model[0][0]);
    glUniformMatrix3fv(at("u_normal_matrix"), 1, GL_FALSE, &normal_matrix[0][0]);
    glUniformMatrix4fv(at("u_view_projection"), 1, GL_FALSE, &view_projection[0][0]);
    glUniformMatrix3fv(at("u_uv_transform"), 1, GL_FALSE, &scene.uv_transform[0][0]);
    glUniform1f(at("u_uv_factor"), uv_factor);
    const glm::vec3 eye = d.camera.eye();
    glUniform3fv(at("u_eye"), 1, &eye[0]);

    const shader::TechniqueParams p = technique_params(d);
    glUniform1f(at("u_params.depth_scale"), p.depth_scale);
    glUniform1f(at("u_params.lod"), 0.0f);
    glUniform1i(at("u_params.min_layers"), p.min_layers);
    glUniform1i(at("u_params.max_layers"), p.max_layers);
    glUniform1i(at("u_params.iterations"), p.iterations);

    const shader::ShadingInputs s = frame_shading_inputs(scene);
    glUniform3fv(at("u_shading.ambient"), 1, &s.ambient[0]);
    glUniform1f(at("u_shading.specular"), s.specular);
    glUniform1f(at("u_shading.shininess"), s.shininess);
    glUniform1f(at("u_shading.depth_scale"), s.depth_scale);
    glUniform1i(at("u_shading.bump"), s.bump ? 1 : 0);
    glUniform1f(at("u_shading.light_visibility"), s.light_visibility);

    const shader::LightParams light = light_params(d.light);
    glUniform1i(at("u_light.kind"), light.kind);
    glUniform3fv(at("u_light.vector"), 1, &light.vector[0]);
    glUniform3fv(at("u_light.radiance"), 1, &light.radiance[0]);
}

// GL's rows start at the bottom; the Frame's at the top.
std::vector<glm::vec4> read_target(int index, int width, int height) {
    std::vector<glm::vec4> pixels(std::size_t(width) * height);
    glReadBuffer(GL_COLOR_ATTACHMENT0 + index);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, pixels.data());
    std::vector<glm::vec4> top_down(pixels.size());
    for (int y = 0; y < height; ++y) {
        std::copy_n(&pixels[std::size_t(height - 1 - y) * width], width,
                    &top_down[std::size_t(y) * width]);
    }
    return top_down;
}

}  // namespace

GpuRenderer::GpuRenderer() : context_(std::make_unique<HeadlessGlContext>()) {}

GpuRenderer::~GpuRenderer() {
    for (const auto& [technique, program] : programs_) {
        glDeleteProgram(program);
    }
}

const std::string& GpuRenderer::renderer() const {
    return context_->renderer();
}

unsigned GpuRenderer::program_for(Technique technique) {
    const auto found = programs_.find(technique);
    if (found != programs_.end()) {
        return found->second;
    }
    const TechniqueInfo& info = technique_info(technique);
    if (!info.shared_shader) {
        throw Error(std::string("technique '") + info.name +
                    "' has no GPU shader (truth is ray traced on the CPU)");
    }
    const unsigned program = compile_program(
        assemble_glsl("", {"glsl/render.vert"}),
        assemble_glsl(std::string("#define TECHNIQUE_FUNCTION ") + info.glsl_function + "\n",
                      {"glsl/render.frag"}));
    programs_[technique] = program;
    return program;
}

void GpuRenderer::render(const Scene& scene, Frame& frame) {
    const auto start = std::chrono::steady_clock::now();
    const SceneDescription& d = scene.description;
    const GLuint program = program_for(d.technique);
    prepare_frame(frame, scene);

    FrameObjects o;
    upload_mesh(scene.mesh, o);
    upload_texture(scene.texture, o);
    make_framebuffer(d.width, d.height, o);
    glViewport(0, 0, d.width, d.height);
    const GLfloat background[4] = {kBackground[0], kBackground[1], kBackground[2], 0.0f};
    const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, background);
    glClearBufferfv(GL_COLOR, 1, zero);
    glClearBufferfv(GL_COLOR, 2, zero);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);

    glUseProgram(program);
    set_uniforms(program, scene);
    glBindVertexArray(o.vao);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, o.texture);
    glGenQueries(1, &o.query);
    glBeginQuery(GL_TIME_ELAPSED, o.query);
    glDrawElements(GL_TRIANGLES, GLsizei(scene.mesh.triangles.size() * 3), GL_UNSIGNED_INT,
                   nullptr);
    glEndQuery(GL_TIME_ELAPSED);
    GLuint64 nanoseconds = 0;
    glGetQueryObjectui64v(o.query, GL_QUERY_RESULT, &nanoseconds);

    const std::vector<glm::vec4> color = read_target(0, d.width, d.height);
    const std::vector<glm::vec4> aov0 = read_target(1, d.width, d.height);
    const std::vector<glm::vec4> aov1 = read_target(2, d.width, d.height);
    if (glGetError() != GL_NO_ERROR) {
        throw Error("OpenGL reported an error while rendering on " + renderer());
    }
    double shading_fetches = 0.0;
    for (std::size_t i = 0; i < color.size(); ++i) {
        frame.color.samples[i * 3 + 0] = color[i].r;
        frame.color.samples[i * 3 + 1] = color[i].g;
        frame.color.samples[i * 3 + 2] = color[i].b;
        frame.u[i] = aov0[i].x;
        frame.v[i] = aov0[i].y;
        frame.depth[i] = aov0[i].z;
        frame.mask[i] = aov0[i].w;
        frame.fetches[i] = aov1[i].x;
        frame.shadow[i] = aov1[i].y;
        shading_fetches += aov1[i].z;
    }
    finish_stats(frame, std::int64_t(shading_fetches));
    frame.stats.gpu_seconds = double(nanoseconds) * 1e-9;
    frame.stats.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Frame GpuRenderer::render(const Scene& scene) {
    Frame frame;
    render(scene, frame);
    return frame;
}

}  // namespace parallax

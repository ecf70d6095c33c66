#include "gpu/gpu_renderer.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <set>
#include <string_view>
#include <type_traits>
#include <variant>

#include <epoxy/gl.h>

#include "core/error.hpp"
#include "core/frame_shading.hpp"
#include "core/shader_sources.hpp"
#include "core/technique_parameters.hpp"
#include "core/uv_tiling.hpp"
#include "gpu/gl_context.hpp"
#include "gpu/gl_program.hpp"
#include "gpu/texture_upload.hpp"

namespace parallax {
namespace {

constexpr int kTargets = 3;  // colour, aov0 (u, v, depth, mask), aov1 (fetches, shadow, ...)
// u_normal_map's layout binding in shaders/glsl/render.frag: after the baked data's units
// (src/core/data_kinds.cpp), before the parking units.
constexpr int kNormalMapUnit = 9;

// The coarse mesh on the GPU, and what it was made from.
struct MeshObjects {
    GLuint vao = 0, vertices = 0, shapes = 0, indices = 0;
    GLsizei index_count = 0;
    std::string key;

    MeshObjects() = default;
    MeshObjects(const MeshObjects&) = delete;
    MeshObjects& operator=(const MeshObjects&) = delete;
    ~MeshObjects() {
        glDeleteBuffers(1, &indices);
        glDeleteBuffers(1, &shapes);
        glDeleteBuffers(1, &vertices);
        glDeleteVertexArrays(1, &vao);
    }
};

// The material texture on the GPU, and what it was made from.
struct TextureObject {
    GLuint texture = 0;
    std::string key;

    TextureObject() = default;
    TextureObject(const TextureObject&) = delete;
    TextureObject& operator=(const TextureObject&) = delete;
    ~TextureObject() { glDeleteTextures(1, &texture); }
};

// One kind of baked data on the GPU: its slots' textures (BakedTextures::slots), and which
// object they came from.
struct BakedObjects {
    std::vector<GLuint> textures;
    std::vector<GLenum> targets;  // GL_TEXTURE_2D, GL_TEXTURE_2D_ARRAY or GL_TEXTURE_3D, by slot
    // Held, so no other object can take its address while these are on the GPU.
    std::shared_ptr<const BakedTextures> data;

    BakedObjects() = default;
    BakedObjects(const BakedObjects&) = delete;
    BakedObjects& operator=(const BakedObjects&) = delete;
    ~BakedObjects() { glDeleteTextures(GLsizei(textures.size()), textures.data()); }
};

std::unique_ptr<BakedObjects> upload_baked(const std::shared_ptr<const BakedTextures>& data) {
    auto o = std::make_unique<BakedObjects>();
    o->data = data;
    for (const BakedSlot& slot : data->slots()) {
        const GlTexture t = upload_slot_texture(slot);
        o->textures.push_back(t.name);
        o->targets.push_back(t.target);
    }
    return o;
}

// The framebuffer with the three render targets and a depth buffer.
struct FramebufferObjects {
    GLuint framebuffer = 0, depth = 0;
    GLuint targets[kTargets] = {};
    int width = 0, height = 0;

    FramebufferObjects() = default;
    FramebufferObjects(const FramebufferObjects&) = delete;
    FramebufferObjects& operator=(const FramebufferObjects&) = delete;
    ~FramebufferObjects() {
        glDeleteRenderbuffers(1, &depth);
        glDeleteTextures(kTargets, targets);
        glDeleteFramebuffers(1, &framebuffer);
    }
};

// What build_scene makes the mesh from, and enough of its shape to notice a different mesh.
std::string mesh_key(const Scene& scene) {
    return scene.mesh.name + "|" + std::to_string(scene.description.mesh_segments) + "|" +
           std::to_string(scene.mesh.vertices.size()) + "|" +
           std::to_string(scene.mesh.triangles.size());
}

// The material's content and the sampler state and mip chain made from it.
std::string texture_key(const Scene& scene) {
    const Texture2D& t = scene.texture;
    return std::to_string(scene.material.hash) + "|" + std::to_string(t.levels.size()) + "|" +
           std::to_string(t.levels[0].width) + "x" + std::to_string(t.levels[0].height) + "|" +
           std::to_string(int(t.wrap)) + std::to_string(int(t.filter)) +
           std::to_string(int(t.mip_filter));
}

std::unique_ptr<MeshObjects> upload_mesh(const Mesh& mesh) {
    auto o = std::make_unique<MeshObjects>();
    glGenVertexArrays(1, &o->vao);
    glBindVertexArray(o->vao);
    glGenBuffers(1, &o->vertices);
    glBindBuffer(GL_ARRAY_BUFFER, o->vertices);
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
    glEnableVertexAttribArray(7);
    glVertexAttribIPointer(7, 1, GL_INT, sizeof(Vertex),
                           reinterpret_cast<const void*>(offsetof(Vertex, part)));
    // The shape operator (vdm's curvature) is derived per vertex here, as the CPU's vertex
    // stage derives it, into a buffer of its own.
    std::vector<glm::vec3> shapes(mesh.vertices.size());
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        shapes[i] = tangent_shape_operator(mesh.vertices[i]);
    }
    glGenBuffers(1, &o->shapes);
    glBindBuffer(GL_ARRAY_BUFFER, o->shapes);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(shapes.size() * sizeof(glm::vec3)), shapes.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(6);
    glVertexAttribPointer(6, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glGenBuffers(1, &o->indices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, o->indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.triangles.size() * sizeof(glm::uvec3)),
                 mesh.triangles.data(), GL_STATIC_DRAW);
    o->index_count = GLsizei(mesh.triangles.size() * 3);
    return o;
}

// The material, on texture unit 0.
std::unique_ptr<TextureObject> upload_texture(const Texture2D& t) {
    auto o = std::make_unique<TextureObject>();
    glActiveTexture(GL_TEXTURE0);
    o->texture = upload_texture_2d(t).name;
    return o;
}

std::unique_ptr<FramebufferObjects> make_framebuffer(int width, int height) {
    auto o = std::make_unique<FramebufferObjects>();
    o->width = width;
    o->height = height;
    glGenFramebuffers(1, &o->framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, o->framebuffer);
    glGenTextures(kTargets, o->targets);
    GLenum buffers[kTargets];
    for (int i = 0; i < kTargets; ++i) {
        glBindTexture(GL_TEXTURE_2D, o->targets[i]);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, width, height);
        // A viewer samples the targets texel for texel; no mip levels, so no mip filter.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_TEXTURE_2D,
                               o->targets[i], 0);
        buffers[i] = GL_COLOR_ATTACHMENT0 + i;
    }
    glDrawBuffers(kTargets, buffers);
    glGenRenderbuffers(1, &o->depth);
    glBindRenderbuffer(GL_RENDERBUFFER, o->depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, o->depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        throw Error("the GPU cannot render to three RGBA32F targets of " + std::to_string(width) +
                    "x" + std::to_string(height));
    }
    return o;
}
// Records every name it sets in `set`, for the test that no active uniform is left unset.
void set_uniforms(GLuint program, const Scene& scene, std::set<std::string>& set) {
    const SceneDescription& d = scene.description;
    const auto at = [&](const std::string& name) {
        set.insert(name);
        return glGetUniformLocation(program, name.c_str());
    };
    const glm::mat4 view_projection =
        d.camera.projection(float(d.width) / float(d.height)) * d.camera.view();
    const glm::mat3 linear(scene.mesh.model);
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
    // As transform_mesh in src/cpu/coarse_surface.cpp.
    const UvTilingTerms tiling = uv_tiling_terms(scene.uv_transform);
    const float uv_factor = std::cbrt(std::fabs(glm::determinant(linear))) / tiling.mean;
    glUniformMatrix4fv(at("u_model"), 1, GL_FALSE, &scene.mesh.model[0][0]);
    glUniformMatrix3fv(at("u_normal_matrix"), 1, GL_FALSE, &normal_matrix[0][0]);
    glUniformMatrix4fv(at("u_view_projection"), 1, GL_FALSE, &view_projection[0][0]);
    glUniformMatrix3fv(at("u_uv_transform"), 1, GL_FALSE, &scene.uv_transform[0][0]);
    glUniform1f(at("u_uv_factor"), uv_factor);
    glUniform3fv(at("u_shape_scale"), 1, &tiling.shape_scale[0]);
    const glm::vec3 eye = d.camera.eye();
    glUniform3fv(at("u_eye"), 1, &eye[0]);

    const shader::TechniqueParams p = technique_params(d);
    glUniform1f(at("u_params.lod"), 0.0f);
    glUniform1f(at("u_params.height_lod"), 0.0f);
    glUniform1i(at("u_params.height_lod_policy"), p.height_lod_policy);
    for (const TechniqueParameter& row : technique_parameters()) {
        const GLint location = at(std::string("u_params.") + row.field.glsl_name);
        std::visit(
            [&](auto member) {
                if constexpr (std::is_same_v<decltype(p.*member), const float&>) {
                    glUniform1f(location, p.*member);
                } else {
                    glUniform1i(location, p.*member);
                }
            },
            row.field.shader);
    }
    glUniform1i(at("u_params.technique"), p.technique);
    glUniform1i(at("u_params.layered"), p.layered ? 1 : 0);
    glUniform1i(at("u_params.soft_shadows"), p.soft_shadows ? 1 : 0);
    glUniform1i(at("u_params.horizon_shadows"), p.horizon_shadows ? 1 : 0);
    glUniform3fv(at("u_params.shape_ts"), 1, &p.shape_ts[0]);

    const shader::ShadingInputs s = frame_shading_inputs(scene);
    glUniform3fv(at("u_shading.ambient"), 1, &s.ambient[0]);
    glUniform1f(at("u_shading.specular"), s.specular);
    glUniform1f(at("u_shading.shininess"), s.shininess);
    glUniform1f(at("u_shading.depth_scale"), s.depth_scale);
    glUniform1i(at("u_shading.bump"), s.bump ? 1 : 0);
    glUniform1f(at("u_shading.light_visibility"), s.light_visibility);
    glUniform2fv(at("u_shading.uv_aspect"), 1, &s.uv_aspect[0]);
    glUniform1i(at("u_shading.normal_mapped"), s.normal_mapped ? 1 : 0);
    // render.frag replaces these per fragment, but copying the struct keeps them active: set,
    // as the CPU passes them (zero), so that every active uniform has a value from here.
    glUniform3fv(at("u_shading.view_ts"), 1, &s.view_ts[0]);
    glUniform3fv(at("u_shading.light_ts"), 1, &s.light_ts[0]);
    glUniform3fv(at("u_shading.light_radiance"), 1, &s.light_radiance[0]);

    glUniform1i(at("u_shadows"), runs_shared_shadows(scene) ? 1 : 0);
    // Every kind present: its slots on its texture units, then its other members.
    for (const std::shared_ptr<const BakedTextures>& data : scene.baked) {
        if (!data) {
            continue;
        }
        const DataKindInfo& kind = data_kind_info(data->kind());
        const std::string prefix = std::string("u_baked.") + kind.glsl_member + ".";
        int unit = kind.first_texture_unit;
        for (const BakedSlot& slot : data->slots()) {
            glUniform1i(at((prefix + slot.glsl_name).c_str()), unit++);
        }
        for (const BakedUniform& u : data->uniforms()) {
            const GLint location = at((prefix + u.glsl_name).c_str());
            if (const int* i = std::get_if<int>(&u.value)) {
                glUniform1i(location, *i);
            } else {
                glUniform1f(location, std::get<float>(u.value));
            }
        }
    }
    const shader::LightParams light = light_params(d.light);
    glUniform1i(at("u_light.kind"), light.kind);
    glUniform3fv(at("u_light.vector"), 1, &light.vector[0]);
    glUniform3fv(at("u_light.radiance"), 1, &light.radiance[0]);
    glUniform1f(at("u_light.angular_radius"), light.angular_radius);
}

// Every member of u_baked stays in the program (the fragment pipeline passes the whole struct),
// and GL refuses a draw where two active samplers of different types share a unit, even one no
// fragment reads. So after linking, every sampler of u_baked is parked on a unit of its own type
// (above the data kinds' units, which set_uniforms assigns to the kinds a scene has): an absent
// kind's sampler reads an empty unit and is never called.
void park_baked_samplers(GLuint program) {
    GLint count = 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
    glUseProgram(program);
    for (GLint i = 0; i < count; ++i) {
        char name[256];
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(program, GLuint(i), sizeof name, nullptr, &size, &type, name);
        if (std::string_view(name).rfind("u_baked.", 0) != 0) {
            continue;
        }
        // GL 4.5 guarantees 16 fragment texture units; the kinds use units 1 to 12.
        const GLint unit = type == GL_SAMPLER_2D         ? 13
                           : type == GL_SAMPLER_2D_ARRAY ? 14
                           : type == GL_SAMPLER_3D       ? 15
                                                         : -1;
        if (unit >= 0) {
            glUniform1i(glGetUniformLocation(program, name), unit);
        }
    }
    glUseProgram(0);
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

// What stays on the GPU between draws (GpuRenderer::draw says when each is replaced).
struct GpuRenderer::GlObjects {
    std::unique_ptr<MeshObjects> mesh;
    std::unique_ptr<TextureObject> texture;
    std::unique_ptr<TextureObject> normal_map;  // unit kNormalMapUnit
    std::unique_ptr<FramebufferObjects> framebuffer;
    std::array<std::unique_ptr<BakedObjects>, kDataKindCount> baked;  // by DataKind
    GLuint query = 0;
    Targets targets;

    GlObjects() { glGenQueries(1, &query); }
    ~GlObjects() { glDeleteQueries(1, &query); }
};

namespace {

// GL_RENDERER and GL_VERSION of the current context.
std::string renderer_string() {
    return std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ", " +
           reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

}  // namespace

GpuRenderer::GpuRenderer() : context_(std::make_unique<HeadlessGlContext>()) {
    renderer_ = context_->renderer();
    objects_ = std::make_unique<GlObjects>();
}

GpuRenderer::GpuRenderer(UseCurrentContext) {
    if (glGetString(GL_VERSION) == nullptr) {
        throw Error("the GPU renderer needs a current OpenGL context, and there is none");
    }
    renderer_ = renderer_string();
    if (!epoxy_is_desktop_gl() || epoxy_gl_version() < 45) {
        throw Error("the GPU renderer needs OpenGL 4.5, the current context is " + renderer_);
    }
    objects_ = std::make_unique<GlObjects>();
}

GpuRenderer::~GpuRenderer() {
    objects_.reset();
    for (const auto& [key, program] : programs_) {
        glDeleteProgram(program);
    }
}

void GpuRenderer::set_technique_source(const TechniqueSource& source) {
    source_ = source;
}

const std::string& GpuRenderer::renderer() const {
    return renderer_;
}

const GpuRenderer::Targets& GpuRenderer::targets() const {
    return objects_->targets;
}

const std::set<std::string>& GpuRenderer::uniforms_set() const {
    return uniforms_set_;
}

unsigned GpuRenderer::program_for(Technique technique, bool depth_offset) {
    const TechniqueInfo& info = technique_info(technique);
    if (!info.shared_shader) {
        throw Error(std::string("technique '") + info.name +
                    "' has no GPU shader (truth is ray traced on the CPU)");
    }
    const bool replaced = !source_.function.empty();
    const std::string defines =
        (replaced ? source_.defines + technique_defines(technique, source_.function)
                  : technique_defines(technique)) +
        (depth_offset ? kPixelDepthOffsetDefine : "");
    const std::string key = (replaced ? source_.file : "") + "\n" + defines;
    const auto found = programs_.find(key);
    if (found != programs_.end()) {
        return found->second;
    }
    std::vector<std::string> variants;
    if (replaced) {
        variants.push_back(source_.file);
    }
    // Both stages with the defines: Mesa resolves every call of a stage, the fragment
    // pipeline's too where the vertex stage never runs it.
    const unsigned program =
        compile_program(assemble_glsl(defines, {"glsl/render.vert"}, variants),
                        assemble_glsl(defines, {"glsl/render.frag"}, variants));
    park_baked_samplers(program);
    programs_[key] = program;
    return program;
}

double GpuRenderer::draw(const Scene& scene) {
    const SceneDescription& d = scene.description;
    const GLuint program = program_for(d.technique, d.pixel_depth_offset);
    GlObjects& o = *objects_;
    // Replace before upload, so the old and the new copy are never on the GPU together.
    if (const std::string key = mesh_key(scene); !o.mesh || o.mesh->key != key) {
        o.mesh.reset();
        o.mesh = upload_mesh(scene.mesh);
        o.mesh->key = key;
    }
    if (const std::string key = texture_key(scene); !o.texture || o.texture->key != key) {
        o.texture.reset();
        o.texture = upload_texture(scene.texture);
        o.texture->key = key;
    }
    if (const std::string key = std::to_string(scene.normal_map.hash);
        !o.normal_map || o.normal_map->key != key) {
        o.normal_map.reset();
        o.normal_map = upload_texture(scene.normal_map.texture);
        o.normal_map->key = key;
    }
    require_baked_data(scene);
    for (std::size_t k = 0; k < o.baked.size(); ++k) {
        // The object identifies its content: a scene shares one until it gets another.
        if (scene.baked[k] && (!o.baked[k] || o.baked[k]->data != scene.baked[k])) {
            o.baked[k].reset();
            o.baked[k] = upload_baked(scene.baked[k]);
        }
    }
    if (!o.framebuffer || o.framebuffer->width != d.width || o.framebuffer->height != d.height) {
        o.framebuffer.reset();
        o.framebuffer = make_framebuffer(d.width, d.height);
        o.targets = {o.framebuffer->targets[0], o.framebuffer->targets[1],
                     o.framebuffer->targets[2], d.width, d.height};
    }

    glBindFramebuffer(GL_FRAMEBUFFER, o.framebuffer->framebuffer);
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
    uniforms_set_.clear();
    set_uniforms(program, scene, uniforms_set_);
    glBindVertexArray(o.mesh->vao);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, o.texture->texture);
    glActiveTexture(GLenum(GL_TEXTURE0 + kNormalMapUnit));
    glBindTexture(GL_TEXTURE_2D, o.normal_map->texture);
    for (std::size_t k = 0; k < o.baked.size(); ++k) {
        if (!scene.baked[k]) {
            continue;
        }
        const BakedObjects& b = *o.baked[k];
        const int first = data_kind_info(DataKind(k)).first_texture_unit;
        for (std::size_t i = 0; i < b.textures.size(); ++i) {
            glActiveTexture(GLenum(GL_TEXTURE0 + first + int(i)));
            glBindTexture(b.targets[i], b.textures[i]);
        }
    }
    glActiveTexture(GL_TEXTURE0);
    glBeginQuery(GL_TIME_ELAPSED, o.query);
    glDrawElements(GL_TRIANGLES, o.mesh->index_count, GL_UNSIGNED_INT, nullptr);
    glEndQuery(GL_TIME_ELAPSED);
    GLuint64 nanoseconds = 0;
    glGetQueryObjectui64v(o.query, GL_QUERY_RESULT, &nanoseconds);
    if (glGetError() != GL_NO_ERROR) {
        throw Error("OpenGL reported an error while rendering on " + renderer());
    }
    return double(nanoseconds) * 1e-9;
}

void GpuRenderer::render(const Scene& scene, Frame& frame) {
    const auto start = std::chrono::steady_clock::now();
    const SceneDescription& d = scene.description;
    const double gpu_seconds = draw(scene);
    prepare_frame(frame, scene);

    const std::vector<glm::vec4> color = read_target(0, d.width, d.height);
    const std::vector<glm::vec4> aov0 = read_target(1, d.width, d.height);
    const std::vector<glm::vec4> aov1 = read_target(2, d.width, d.height);
    if (glGetError() != GL_NO_ERROR) {
        throw Error("OpenGL reported an error while reading back the frame on " + renderer());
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
        frame.part[i] = aov1[i].w;
        shading_fetches += aov1[i].z;
    }
    finish_stats(frame, std::int64_t(shading_fetches));
    frame.stats.gpu_seconds = gpu_seconds;
    frame.stats.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Frame GpuRenderer::render(const Scene& scene) {
    Frame frame;
    render(scene, frame);
    return frame;
}

}  // namespace parallax

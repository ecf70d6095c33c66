// Every active uniform of every technique's GPU program is set by the GPU renderer (issue 10,
// item 5). A uniform the renderer forgets reads 0 on the GPU only: the CPU renderer reads the
// scene directly and shows nothing wrong, and a parity test notices only where 0 changes the
// image. So the check is on the program itself: each active uniform that is not a sampler must
// be among the names the draw set (GpuRenderer::uniforms_set); a sampler is set by its layout
// binding, so after the draw its texture unit must hold a texture of the sampler's type.
#include <set>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "core/scene.hpp"
#include "core/technique_parameters.hpp"
#include "gpu/gpu_renderer.hpp"
#include "support/small_baked_data.hpp"

namespace parallax {
namespace {

struct ActiveUniform {
    std::string name;  // "u_params.min_layers": GL names struct members in full
    GLenum type;
};

std::vector<ActiveUniform> active_uniforms(GLuint program) {
    GLint count = 0, longest = 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
    glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
    std::vector<ActiveUniform> uniforms;
    std::string name(std::size_t(longest), '\0');
    for (GLint i = 0; i < count; ++i) {
        GLsizei length = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(program, GLuint(i), longest, &length, &size, &type, name.data());
        uniforms.push_back({name.substr(0, std::size_t(length)), type});
    }
    return uniforms;
}

// The texture binding a sampler type reads (0: not a sampler). The shaders' sampler types;
// one more needs its row here, or it is taken for a value uniform and reported unset.
GLenum binding_query(GLenum sampler_type) {
    switch (sampler_type) {
        case GL_SAMPLER_2D:
            return GL_TEXTURE_BINDING_2D;
        case GL_SAMPLER_2D_ARRAY:
            return GL_TEXTURE_BINDING_2D_ARRAY;
        case GL_SAMPLER_3D:
            return GL_TEXTURE_BINDING_3D;
        default:
            return 0;
    }
}

// The texture bound to the sampler's unit, for its type.
GLint texture_of_sampler(GLuint program, const ActiveUniform& sampler) {
    GLint unit = -1;
    glGetUniformiv(program, glGetUniformLocation(program, sampler.name.c_str()), &unit);
    GLint texture = 0;
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glGetIntegerv(binding_query(sampler.type), &texture);
    glActiveTexture(GL_TEXTURE0);
    return texture;
}

TEST(GpuUniforms, EveryActiveUniformOfEveryTechniqueIsSet) {
    GpuRenderer gpu;
    SceneDescription d;
    d.material.builtin_size = 32;
    d.width = 32;
    d.height = 18;
    Scene scene = build_scene(d);
    testing::attach_every_small_baked_data(scene);  // programs that read baked textures
    for (const TechniqueInfo& t : shader_techniques()) {
        scene.description.technique = t.id;
        gpu.draw(scene);
        GLint program = 0;
        glGetIntegerv(GL_CURRENT_PROGRAM, &program);  // draw() leaves it in use
        const std::vector<ActiveUniform> uniforms = active_uniforms(GLuint(program));
        ASSERT_FALSE(uniforms.empty()) << t.name;
        for (const ActiveUniform& u : uniforms) {
            if (binding_query(u.type) != 0) {
                EXPECT_NE(texture_of_sampler(GLuint(program), u), 0)
                    << t.name << ": sampler " << u.name << " reads a unit with no texture";
            } else {
                EXPECT_TRUE(gpu.uniforms_set().contains(u.name))
                    << t.name << ": uniform " << u.name
                    << " is active but the renderer never sets it (it reads 0 on the GPU)";
            }
        }
    }
}

// A scene has only the kinds its technique reads (as the CLI gives it), yet every program keeps
// every member of u_baked: GL refuses a draw where samplers of two types share a unit, so the
// samplers of absent kinds must be parked apart (gpu_renderer.cpp, park_baked_samplers). Each
// technique draws with only its own data, after a technique with other data, without a GL error.
TEST(GpuUniforms, EachTechniqueDrawsWithOnlyItsOwnBakedData) {
    GpuRenderer gpu;
    SceneDescription d;
    d.material.builtin_size = 32;
    d.width = 32;
    d.height = 18;
    for (const TechniqueInfo& t : shader_techniques()) {
        d.technique = t.id;
        Scene scene = build_scene(d);
        testing::attach_small_baked_data(scene);
        EXPECT_NO_THROW(gpu.draw(scene)) << t.name;
    }
}

// The check above is not vacuous: pom's program reads the parameter table's depth and layer
// counts, and the draw set them under the names the program uses.
TEST(GpuUniforms, PomReadsTheTableParametersTheRendererSets) {
    GpuRenderer gpu;
    SceneDescription d;
    d.material.builtin_size = 32;
    d.width = 32;
    d.height = 18;
    d.technique = Technique::pom;
    gpu.draw(build_scene(d));
    GLint program = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    std::set<std::string> active;
    for (const ActiveUniform& u : active_uniforms(GLuint(program))) {
        active.insert(u.name);
    }
    for (const char* key : {"depth_scale", "min_layers", "max_layers"}) {
        const std::string name =
            std::string("u_params.") + technique_parameter(key).field.glsl_name;
        EXPECT_TRUE(active.contains(name)) << name;
        EXPECT_TRUE(gpu.uniforms_set().contains(name)) << name;
    }
}

}  // namespace
}  // namespace parallax

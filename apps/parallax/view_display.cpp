#include "view_display.hpp"

#include <epoxy/gl.h>

#include "core/shader_sources.hpp"
#include "cpu/cpu_renderer.hpp"
#include "gpu/gl_program.hpp"

namespace parallax::cli {
namespace {

constexpr int kLegendMode = 2;     // MODE_LEGEND in view_display.frag
constexpr int kLegendWidth = 256;  // texels; the panel stretches it, linearly filtered

// A standalone file (its own #version line) as compile_program takes it.
AssembledGlsl standalone(const char* name) {
    return AssembledGlsl{shader_file_text(name), {{1, name}}};
}

}  // namespace

ViewDisplay::ViewDisplay() {
    program_ =
        compile_program(standalone("glsl/view_display.vert"), standalone("glsl/view_display.frag"));
    glCreateVertexArrays(1, &vao_);

    glCreateTextures(GL_TEXTURE_2D, 1, &legend_);
    glTextureStorage2D(legend_, 1, GL_RGBA8, kLegendWidth, 1);
    glTextureParameteri(legend_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(legend_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(legend_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    GLuint framebuffer = 0;
    glCreateFramebuffers(1, &framebuffer);
    glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0, legend_, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, kLegendWidth, 1);
    glUseProgram(program_);
    glUniform1i(glGetUniformLocation(program_, "u_mode"), kLegendMode);
    glUniform1f(glGetUniformLocation(program_, "u_legend_width"), float(kLegendWidth));
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &framebuffer);
}

ViewDisplay::~ViewDisplay() {
    glDeleteTextures(1, &legend_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(program_);
}

void ViewDisplay::draw(const GpuRenderer::Targets& targets, Mode mode, float heat_max,
                       unsigned truth) const {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, targets.width, targets.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(program_);
    glUniform1i(glGetUniformLocation(program_, "u_mode"), int(mode));
    glUniform1f(glGetUniformLocation(program_, "u_heat_max"), heat_max);
    glUniform3fv(glGetUniformLocation(program_, "u_background"), 1, kBackground);
    glBindTextureUnit(0, targets.color);
    glBindTextureUnit(1, targets.aov0);
    glBindTextureUnit(2, targets.aov1);
    glBindTextureUnit(3, truth);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace parallax::cli

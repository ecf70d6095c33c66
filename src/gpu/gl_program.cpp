#include "gpu/gl_program.hpp"

#include <epoxy/gl.h>

#include "core/error.hpp"

namespace parallax {

namespace {

unsigned compile_shader(GLenum kind, const AssembledGlsl& assembled) {
    const GLuint shader = glCreateShader(kind);
    const char* text = assembled.source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(length > 0 ? length : 1), '\0');
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        glDeleteShader(shader);
        throw Error(std::string(kind == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                    " shader does not compile: " + assembled.name_files_in_log(log.c_str()));
    }
    return shader;
}

}  // namespace

unsigned compile_program(const AssembledGlsl& vertex_source, const AssembledGlsl& fragment_source) {
    const GLuint vertex = compile_shader(GL_VERTEX_SHADER, vertex_source);
    GLuint fragment = 0;
    try {
        fragment = compile_shader(GL_FRAGMENT_SHADER, fragment_source);
    } catch (...) {
        glDeleteShader(vertex);
        throw;
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, vertex);
    glAttachShader(program, fragment);
    glLinkProgram(program);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(length > 0 ? length : 1), '\0');
        glGetProgramInfoLog(program, length, nullptr, log.data());
        glDeleteProgram(program);
        throw Error("GPU program does not link: " + std::string(log.c_str()));
    }
    return program;
}

}  // namespace parallax

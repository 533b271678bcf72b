// SPDX-License-Identifier: MIT
#include "gl_program.h"

#include <string>
#include <utility>
#include <vector>

#include "meshdiff/errors.h"
#include "meshdiff/render/headless_context.h"

namespace meshdiff::render::detail {

unsigned compile_shader(GLenum kind, const char* source)
{
    const GLuint s = glCreateShader(kind);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        glDeleteShader(s);
        throw GraphicsError(std::string("renderer: shader does not compile: ") + log);
    }
    return s;
}

unsigned link_program(std::initializer_list<std::pair<GLenum, const char*>> stages)
{
    std::vector<GLuint> shaders;
    try {
        for (const auto& [kind, source] : stages) {
            shaders.push_back(compile_shader(kind, source));
        }
    } catch (...) {
        for (GLuint s : shaders) {
            glDeleteShader(s);
        }
        throw;
    }
    const GLuint program = glCreateProgram();
    for (GLuint s : shaders) {
        glAttachShader(program, s);
    }
    glLinkProgram(program);
    for (GLuint s : shaders) {
        glDeleteShader(s);
    }
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        glDeleteProgram(program);
        throw GraphicsError(std::string("renderer: shaders do not link: ") + log);
    }
    return program;
}

}  // namespace meshdiff::render::detail

// SPDX-License-Identifier: MIT
// Shader compiling and linking shared by the renderer's programs (internal to the render library).
#pragma once

#include <initializer_list>
#include <utility>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

namespace meshdiff::render::detail {

//! One compiled shader. \throw GraphicsError with the GL log when it does not compile.
unsigned compile_shader(GLenum kind, const char* source);

//! A program of the given sources, one per stage: {GL_VERTEX_SHADER, src}, ...; the shaders are
//! deleted once linked. \throw GraphicsError with the GL log when one does not compile or link.
unsigned link_program(std::initializer_list<std::pair<GLenum, const char*>> stages);

}  // namespace meshdiff::render::detail

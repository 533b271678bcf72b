# SPDX-License-Identifier: MIT
# libmeshdiff_render (DESIGN §1): the one OpenGL 3.3 renderer. The context (headless EGL here, a
# GLFW window in the GUI) is separate from the drawing; CPU compositing (panels, colour bars,
# histograms, text) needs no GL at all.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

# An OBJECT library: its code is linked into libmeshdiff_engine.so only, so every front end
# (CLI, GUI, Python) shares one copy of it.
add_library(meshdiff_render OBJECT
  src/image.cpp src/font.cpp src/camera.cpp src/figures.cpp
  src/headless_context.cpp src/renderer.cpp src/gl_program.cpp src/visibility_buffer.cpp
  src/prepared_renderer.cpp)
target_include_directories(meshdiff_render PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# Debian's libstb-dev ships the implementations of stb_image, stb_image_write and stb_truetype
# in libstb.so; the headers are under <stb/...>.
find_library(MESHDIFF_STB_LIBRARY stb REQUIRED)
target_link_libraries(meshdiff_render PUBLIC meshdiff_core
  PRIVATE OpenGL::OpenGL OpenGL::EGL ${MESHDIFF_STB_LIBRARY} ZLIB::ZLIB)
target_compile_definitions(meshdiff_render PRIVATE
  MESHDIFF_DEFAULT_FONT="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")

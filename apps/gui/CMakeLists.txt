# SPDX-License-Identifier: MIT
# meshdiff-gui: the interactive host (paper Figure 5). The widget model, the camera and the
# session file are a plain library (meshdiff_gui_lib, unit tested without a window); Dear ImGui,
# GLFW and the window live only in the executable.
add_library(meshdiff_gui_lib STATIC widget_model.cpp view_camera.cpp session.cpp numbers_model.cpp
  view_proxy.cpp)
target_include_directories(meshdiff_gui_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(meshoptimizer REQUIRED CONFIG)
target_link_libraries(meshdiff_gui_lib PUBLIC meshdiff_engine nlohmann_json::nlohmann_json meshdiff_app_log
  PRIVATE meshoptimizer::meshoptimizer)

find_package(glfw3 REQUIRED)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_library(MESHDIFF_IMGUI_LIBRARY imgui REQUIRED)
find_library(MESHDIFF_STB_LIBRARY stb REQUIRED)
# Debian's libimgui-dev ships the backends as sources only.
set(imgui_backends /usr/share/doc/libimgui-dev/examples/backends)
add_executable(meshdiff-gui main.cpp app.cpp app_views.cpp app_panels.cpp app_loop.cpp view_target.cpp
  ${imgui_backends}/imgui_impl_glfw.cpp ${imgui_backends}/imgui_impl_opengl3.cpp)
target_include_directories(meshdiff-gui SYSTEM PRIVATE /usr/include/imgui
  /usr/include/imgui/backends)
target_link_libraries(meshdiff-gui PRIVATE meshdiff_gui_lib glfw
  OpenGL::OpenGL ${MESHDIFF_IMGUI_LIBRARY} ${MESHDIFF_STB_LIBRARY} Threads::Threads)
# Third-party code, built as Debian ships it: no warnings, and no UBSan in the sanitizer build
# (imgui 1.86's GL loader fills a 53-entry array from 54 names through a union; it is harmless
# in memory but aborts a -fno-sanitize-recover=undefined run).
set_source_files_properties(${imgui_backends}/imgui_impl_glfw.cpp
  ${imgui_backends}/imgui_impl_opengl3.cpp PROPERTIES COMPILE_OPTIONS "-w;-fno-sanitize=undefined")
add_dependencies(meshdiff-gui ${MESHDIFF_ALL_PLUGINS})

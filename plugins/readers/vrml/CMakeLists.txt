# SPDX-License-Identifier: MIT
# The generic scene-graph parser and mesh builder, shared with ../inventor (which links it) as
# one static library so no binary ever holds two copies of it.
add_library(reader_scene_graph STATIC scene_parser.cpp scene_mesh.cpp)
target_include_directories(reader_scene_graph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reader_scene_graph PUBLIC meshdiff_core)
set_target_properties(reader_scene_graph PROPERTIES CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)

# VRML 1.0 is read with the Inventor semantics, hence reader_inventor_algo.
meshdiff_add_plugin(reader vrml ALGO_SOURCES vrml_reader.cpp PLUGIN_SOURCES plugin.cpp
                    LIBS reader_scene_graph reader_inventor_algo)

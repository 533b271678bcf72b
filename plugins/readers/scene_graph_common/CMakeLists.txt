# SPDX-License-Identifier: MIT
# Not a plugin: the scene-graph parser, the mesh builder and the Inventor semantics shared by
# reader.vrml and reader.inventor, built once as one static library so that neither plugin links
# the other's algorithm library and no binary holds two copies.
add_library(reader_scene_graph_common STATIC scene_parser.cpp scene_mesh.cpp inventor_scene.cpp)
target_include_directories(reader_scene_graph_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reader_scene_graph_common PUBLIC meshdiff_core)
set_target_properties(reader_scene_graph_common PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

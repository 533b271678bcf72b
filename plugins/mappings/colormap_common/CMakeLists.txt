# SPDX-License-Identifier: MIT
# Not a plugin: the colormap tables, the `range` parser and the pseudo-colouring shared by every
# mapping plugin, built once and linked into each mapping's algorithm library.
add_library(mapping_colormap_common STATIC colormap_tables.cpp colormap.cpp value_range.cpp
  mapping_normals.cpp
  colorize.cpp)
target_include_directories(mapping_colormap_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mapping_colormap_common PUBLIC meshdiff_core)
set_target_properties(mapping_colormap_common PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

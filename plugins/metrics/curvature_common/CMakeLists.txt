# SPDX-License-Identifier: MIT
# Not a plugin: the mesh neighbourhoods and the report shared by the three curvature metrics,
# built once as a static library and linked into each one's algorithm library.
add_library(metric_curvature_common STATIC mesh_neighbourhood.cpp curvature_result.cpp)
target_include_directories(metric_curvature_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(metric_curvature_common PUBLIC meshdiff_core)
set_target_properties(metric_curvature_common PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

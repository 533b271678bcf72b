# SPDX-License-Identifier: MIT
# The neighbourhood and report code shared by the three curvature metrics lives in
# ../curvature_common (plain sources, not a plugin) and is compiled into each algorithm library.
meshdiff_add_plugin(metric edge_curvature
  ALGO_SOURCES edge_curvature.cpp ../curvature_common/mesh_neighbourhood.cpp
               ../curvature_common/curvature_result.cpp
  PLUGIN_SOURCES plugin.cpp)
target_include_directories(metric_edge_curvature_algo PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/../curvature_common)

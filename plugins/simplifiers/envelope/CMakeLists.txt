# SPDX-License-Identifier: MIT
# The editable mesh shared with simplifier.jade lives in ../bounded_common (plain sources,
# compiled into each algorithm library); the bounds use metric.hausdorff's projection bound.
meshdiff_add_plugin(simplifier envelope
  ALGO_SOURCES envelope.cpp ../bounded_common/dynamic_mesh.cpp
  PLUGIN_SOURCES plugin.cpp
  LIBS metric_hausdorff_algo)
target_include_directories(simplifier_envelope_algo PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/../bounded_common)

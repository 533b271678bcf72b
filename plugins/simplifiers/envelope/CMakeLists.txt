# SPDX-License-Identifier: MIT
# The editable mesh shared with simplifier.jade lives in ../bounded_common (plain sources,
# compiled into each algorithm library); the bounds use core's projection bound
# (meshdiff/projection_bound.h).
meshdiff_add_plugin(simplifier envelope
  ALGO_SOURCES envelope.cpp ../bounded_common/dynamic_mesh.cpp
  PLUGIN_SOURCES plugin.cpp)
target_include_directories(simplifier_envelope_algo PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/../bounded_common)

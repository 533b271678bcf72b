# SPDX-License-Identifier: MIT
# The editable mesh shared with simplifier.envelope lives in ../bounded_common (plain sources,
# compiled into each algorithm library).
meshdiff_add_plugin(simplifier jade
  ALGO_SOURCES jade.cpp ../bounded_common/dynamic_mesh.cpp
  PLUGIN_SOURCES plugin.cpp)
target_include_directories(simplifier_jade_algo PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/../bounded_common)

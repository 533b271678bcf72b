# SPDX-License-Identifier: MIT
find_package(meshoptimizer REQUIRED CONFIG)
meshdiff_add_plugin(simplifier meshoptimizer ALGO_SOURCES meshopt_simplifier.cpp
  PLUGIN_SOURCES plugin.cpp LIBS meshoptimizer::meshoptimizer)

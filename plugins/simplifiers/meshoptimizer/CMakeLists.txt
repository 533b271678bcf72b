# SPDX-License-Identifier: MIT
find_package(meshoptimizer REQUIRED CONFIG)
meshdiff_add_plugin(meshoptimizer simplifier SOURCES plugin.cpp
  ALGO_SOURCES meshopt_simplifier.cpp
  LIBS meshoptimizer::meshoptimizer)

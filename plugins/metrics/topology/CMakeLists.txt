# SPDX-License-Identifier: MIT
meshdiff_add_plugin(topology metric SOURCES plugin.cpp
  ALGO_SOURCES topology.cpp)

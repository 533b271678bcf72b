# SPDX-License-Identifier: MIT
find_package(draco REQUIRED CONFIG)
meshdiff_add_plugin(simplifier draco ALGO_SOURCES draco_coder.cpp PLUGIN_SOURCES plugin.cpp
  LIBS draco::draco)

# SPDX-License-Identifier: MIT
find_package(draco REQUIRED CONFIG)
meshdiff_add_plugin(draco simplifier SOURCES plugin.cpp
  ALGO_SOURCES draco_coder.cpp
  LIBS draco::draco)

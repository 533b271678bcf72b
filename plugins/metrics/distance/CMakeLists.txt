# SPDX-License-Identifier: MIT
meshdiff_add_plugin(distance metric SOURCES plugin.cpp
  ALGO_SOURCES distance.cpp)

# SPDX-License-Identifier: MIT
meshdiff_add_plugin(area_volume metric SOURCES plugin.cpp
  ALGO_SOURCES area_volume.cpp)

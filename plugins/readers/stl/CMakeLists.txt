# SPDX-License-Identifier: MIT
meshdiff_add_plugin(stl reader SOURCES plugin.cpp
  ALGO_SOURCES stl_reader.cpp)

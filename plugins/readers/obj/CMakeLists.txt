# SPDX-License-Identifier: MIT
meshdiff_add_plugin(obj reader SOURCES plugin.cpp
  ALGO_SOURCES obj_reader.cpp)

# SPDX-License-Identifier: MIT
meshdiff_add_plugin(off reader SOURCES plugin.cpp
  ALGO_SOURCES off_reader.cpp)

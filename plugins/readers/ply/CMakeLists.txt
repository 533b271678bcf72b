# SPDX-License-Identifier: MIT
meshdiff_add_plugin(ply reader SOURCES plugin.cpp
  ALGO_SOURCES ply_reader.cpp ply_header.cpp ply_layout.cpp ply_fixed_layout.cpp ply_writer.cpp)

# SPDX-License-Identifier: MIT
# The parser, mesh builder and scene traversal are in ../scene_graph_common (shared with
# reader.vrml; CMake resolves the target name when it generates, so the later folder is fine).
meshdiff_add_plugin(inventor reader SOURCES plugin.cpp
  ALGO_SOURCES inventor_reader.cpp
  LIBS reader_scene_graph_common)

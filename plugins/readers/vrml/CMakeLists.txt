# SPDX-License-Identifier: MIT
# The parser, mesh builder and the Inventor semantics of VRML 1.0 are in ../scene_graph_common.
meshdiff_add_plugin(vrml reader SOURCES plugin.cpp
  ALGO_SOURCES vrml_reader.cpp
  LIBS reader_scene_graph_common)

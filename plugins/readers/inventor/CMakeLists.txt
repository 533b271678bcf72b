# SPDX-License-Identifier: MIT
# The scene-graph parser is the target reader_scene_graph of ../vrml (CMake resolves the name
# when it generates, so the later directory is fine).
meshdiff_add_plugin(reader inventor ALGO_SOURCES inventor_reader.cpp PLUGIN_SOURCES plugin.cpp
                    LIBS reader_scene_graph)

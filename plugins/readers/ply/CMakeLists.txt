# SPDX-License-Identifier: MIT
meshdiff_add_plugin(reader ply ALGO_SOURCES ply_reader.cpp ply_header.cpp ply_layout.cpp ply_fixed_layout.cpp
                    ply_writer.cpp PLUGIN_SOURCES plugin.cpp)

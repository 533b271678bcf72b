# SPDX-License-Identifier: MIT
meshdiff_add_plugin(reader ply ALGO_SOURCES ply_reader.cpp PLUGIN_SOURCES plugin.cpp)

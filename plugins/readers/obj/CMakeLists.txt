# SPDX-License-Identifier: MIT
meshdiff_add_plugin(reader obj ALGO_SOURCES obj_reader.cpp PLUGIN_SOURCES plugin.cpp)

# SPDX-License-Identifier: MIT
meshdiff_add_plugin(reader stl ALGO_SOURCES stl_reader.cpp PLUGIN_SOURCES plugin.cpp)

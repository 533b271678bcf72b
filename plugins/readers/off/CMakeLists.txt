# SPDX-License-Identifier: MIT
meshdiff_add_plugin(reader off ALGO_SOURCES off_reader.cpp PLUGIN_SOURCES plugin.cpp)

# SPDX-License-Identifier: MIT
meshdiff_add_plugin(metric distance ALGO_SOURCES distance.cpp PLUGIN_SOURCES plugin.cpp)

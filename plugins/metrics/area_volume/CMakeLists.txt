# SPDX-License-Identifier: MIT
meshdiff_add_plugin(metric area_volume ALGO_SOURCES area_volume.cpp PLUGIN_SOURCES plugin.cpp)

# SPDX-License-Identifier: MIT
meshdiff_add_plugin(metric msdm2 ALGO_SOURCES msdm2.cpp PLUGIN_SOURCES plugin.cpp)

# SPDX-License-Identifier: MIT
meshdiff_add_plugin(metric topology ALGO_SOURCES topology.cpp PLUGIN_SOURCES plugin.cpp)

#SPDX - License - Identifier : MIT
meshdiff_add_plugin(simplifier quadric ALGO_SOURCES quadric.cpp PLUGIN_SOURCES plugin.cpp)

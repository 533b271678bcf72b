# SPDX-License-Identifier: MIT
meshdiff_add_plugin(reader gen ALGO_SOURCES gen.cpp isosurface.cpp PLUGIN_SOURCES plugin.cpp)

# SPDX-License-Identifier: MIT
meshdiff_add_plugin(mapping animation ALGO_SOURCES animation.cpp PLUGIN_SOURCES plugin.cpp
  LIBS mapping_colormap_common)

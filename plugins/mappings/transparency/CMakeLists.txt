# SPDX-License-Identifier: MIT
meshdiff_add_plugin(mapping transparency ALGO_SOURCES transparency.cpp PLUGIN_SOURCES plugin.cpp
  LIBS mapping_colormap_common)

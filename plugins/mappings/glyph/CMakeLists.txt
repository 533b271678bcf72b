# SPDX-License-Identifier: MIT
meshdiff_add_plugin(mapping glyph ALGO_SOURCES glyph.cpp PLUGIN_SOURCES plugin.cpp
  LIBS mapping_colormap_common)

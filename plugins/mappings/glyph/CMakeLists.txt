# SPDX-License-Identifier: MIT
meshdiff_add_plugin(glyph mapping SOURCES plugin.cpp
  ALGO_SOURCES glyph.cpp
  LIBS mapping_colormap_common)

# SPDX-License-Identifier: MIT
meshdiff_add_plugin(texture mapping SOURCES plugin.cpp
  ALGO_SOURCES texture.cpp
  LIBS mapping_colormap_common)

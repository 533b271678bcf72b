# SPDX-License-Identifier: MIT
# One library, seven mappings: mapping.rainbow, gray, white_black_white, red_black_green,
# viridis, cividis and coolwarm.
meshdiff_add_plugin(colormaps mapping SOURCES plugin.cpp
  ALGO_SOURCES colormaps.cpp
  LIBS mapping_colormap_common)

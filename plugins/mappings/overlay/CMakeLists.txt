# SPDX-License-Identifier: MIT
meshdiff_add_plugin(overlay mapping SOURCES plugin.cpp
  ALGO_SOURCES overlay.cpp
  LIBS mapping_colormap_common)

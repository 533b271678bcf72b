# SPDX-License-Identifier: MIT
meshdiff_add_plugin(mapping overlay ALGO_SOURCES overlay.cpp PLUGIN_SOURCES plugin.cpp
  LIBS mapping_colormap_common)

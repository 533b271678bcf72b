# SPDX-License-Identifier: MIT
meshdiff_add_plugin(animation mapping SOURCES plugin.cpp
  ALGO_SOURCES animation.cpp
  LIBS mapping_colormap_common)

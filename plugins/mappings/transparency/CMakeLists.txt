# SPDX-License-Identifier: MIT
meshdiff_add_plugin(transparency mapping SOURCES plugin.cpp
  ALGO_SOURCES transparency.cpp
  LIBS mapping_colormap_common)

# SPDX-License-Identifier: MIT
meshdiff_add_plugin(perturbation mapping SOURCES plugin.cpp
  ALGO_SOURCES perturbation.cpp
  LIBS mapping_colormap_common)

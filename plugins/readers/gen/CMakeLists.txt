# SPDX-License-Identifier: MIT
meshdiff_add_plugin(gen reader SOURCES plugin.cpp
  ALGO_SOURCES gen.cpp isosurface.cpp bumpy.cpp)

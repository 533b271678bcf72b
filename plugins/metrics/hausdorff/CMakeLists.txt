# SPDX-License-Identifier: MIT
meshdiff_add_plugin(hausdorff metric SOURCES plugin.cpp
  ALGO_SOURCES hausdorff.cpp morton_bvh.cpp)

# SPDX-License-Identifier: MIT
meshdiff_add_plugin(metric hausdorff ALGO_SOURCES hausdorff.cpp morton_bvh.cpp
                    PLUGIN_SOURCES plugin.cpp)

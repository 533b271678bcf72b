# SPDX-License-Identifier: MIT
# The neighbourhood and report code shared by the three curvature metrics is the library
# metric_curvature_common (../curvature_common).
meshdiff_add_plugin(metric edge_curvature ALGO_SOURCES edge_curvature.cpp PLUGIN_SOURCES plugin.cpp
                    LIBS metric_curvature_common)

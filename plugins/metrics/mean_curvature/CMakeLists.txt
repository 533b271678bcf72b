# SPDX-License-Identifier: MIT
# The neighbourhood and report code shared by the three curvature metrics is the library
# metric_curvature_common (../curvature_common).
meshdiff_add_plugin(mean_curvature metric SOURCES plugin.cpp
  ALGO_SOURCES mean_curvature.cpp
  LIBS metric_curvature_common)

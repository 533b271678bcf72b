# SPDX-License-Identifier: MIT
meshdiff_add_plugin(msdm2 metric SOURCES plugin.cpp ALGO_SOURCES msdm2.cpp)

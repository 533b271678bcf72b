# SPDX-License-Identifier: MIT
# The editable mesh shared with simplifier.envelope is the library simplifier_bounded_common.
meshdiff_add_plugin(jade simplifier SOURCES plugin.cpp
  ALGO_SOURCES jade.cpp
  LIBS simplifier_bounded_common)

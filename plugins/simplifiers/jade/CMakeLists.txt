# SPDX-License-Identifier: MIT
# The editable mesh shared with simplifier.envelope is the library simplifier_bounded_common.
meshdiff_add_plugin(simplifier jade ALGO_SOURCES jade.cpp PLUGIN_SOURCES plugin.cpp
                    LIBS simplifier_bounded_common)

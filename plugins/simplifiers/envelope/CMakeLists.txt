# SPDX-License-Identifier: MIT
# The editable mesh shared with simplifier.jade is the library simplifier_bounded_common, the
# plane quadric (shared with simplifier.quadric) simplifier_common; the projection bound is in
# core (meshdiff/projection_bound.h).
meshdiff_add_plugin(simplifier envelope ALGO_SOURCES envelope.cpp PLUGIN_SOURCES plugin.cpp
                    LIBS simplifier_bounded_common simplifier_common)

# SPDX-License-Identifier: MIT
# The editable mesh shared with simplifier.jade is the library simplifier_bounded_common, the
# plane quadric (shared with simplifier.quadric) simplifier_common; the projection bound is in
# core (meshdiff/projection_bound.h).
meshdiff_add_plugin(envelope simplifier SOURCES plugin.cpp
  ALGO_SOURCES envelope.cpp
  LIBS simplifier_bounded_common simplifier_common)

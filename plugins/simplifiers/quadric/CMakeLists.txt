# SPDX-License-Identifier: MIT
# quadric.cpp: settings and the entry point; editable_mesh.h: the mesh and its collapse checks;
# heap_schedule.cpp and pass_schedule.cpp: the two collapse orders; the plane quadric is
# simplifier_common's (shared with simplifier.envelope).
meshdiff_add_plugin(quadric simplifier SOURCES plugin.cpp
  ALGO_SOURCES quadric.cpp heap_schedule.cpp pass_schedule.cpp
  LIBS simplifier_common)

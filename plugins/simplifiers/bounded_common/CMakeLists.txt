# SPDX-License-Identifier: MIT
# Not a plugin: the editable mesh and the checks that simplifier.envelope and simplifier.jade
# share, built once as a static library and linked into both algorithm libraries.
add_library(simplifier_bounded_common STATIC dynamic_mesh.cpp)
target_include_directories(simplifier_bounded_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(simplifier_bounded_common PUBLIC meshdiff_core)
set_target_properties(simplifier_bounded_common PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

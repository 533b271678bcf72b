# SPDX-License-Identifier: MIT
# Not a plugin: what simplifier.quadric and simplifier.envelope share (the plane quadric),
# header-only, so an interface library that gives its users the include path.
add_library(simplifier_common INTERFACE)
target_include_directories(simplifier_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(simplifier_common INTERFACE meshdiff_core)

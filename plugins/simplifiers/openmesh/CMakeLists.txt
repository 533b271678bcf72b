# SPDX-License-Identifier: MIT
# Debian's OpenMesh 9 config has no version file and plain target names (OpenMeshCore/Tools).
find_package(OpenMesh REQUIRED)
meshdiff_add_plugin(openmesh simplifier SOURCES plugin.cpp
  ALGO_SOURCES openmesh_decimater.cpp
  LIBS OpenMeshTools OpenMeshCore)
# GCC 12 warns -Wmaybe-uninitialized inside OpenMesh's Property.hh: treat its headers as SYSTEM.
get_target_property(openmesh_includes OpenMeshCore INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(simplifier_openmesh_algo SYSTEM PUBLIC ${openmesh_includes})
# OpenMesh's headers use M_PI and need _USE_MATH_DEFINES on some platforms.
target_compile_definitions(simplifier_openmesh_algo PUBLIC _USE_MATH_DEFINES)

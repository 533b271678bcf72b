# SPDX-License-Identifier: MIT
add_library(meshdiff_core SHARED
  src/errors.cpp src/interfaces.cpp src/mesh.cpp src/params.cpp src/component.cpp
  src/registry.cpp src/plugin_preflight.cpp src/text_scanner.cpp src/mesh_io.cpp src/byte_sink.cpp src/shapes.cpp src/stats.cpp
  src/parallel.cpp src/geometry.cpp src/closest_point.cpp src/triangle_bvh.cpp
  src/point_kd_tree.cpp src/mesh_adjacency.cpp src/pseudo_normal.cpp src/limits.cpp src/output_files.cpp
  src/warnings.cpp src/log.cpp src/projection_bound.cpp src/correspondence.cpp src/comparison.cpp)
# The build kind of the ABI stamp is a generated, installed header (meshdiff/build_kind.h), so an
# out-of-tree plugin stamps it without a compile definition.
configure_file(build_kind.h.in ${MESHDIFF_GENERATED_INCLUDE}/meshdiff/build_kind.h @ONLY)
target_include_directories(meshdiff_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${MESHDIFF_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(meshdiff_core PUBLIC BOOST_DLL_USE_STD_FS)
target_link_libraries(meshdiff_core PUBLIC Boost::headers ${CMAKE_DL_LIBS}
  PRIVATE ZLIB::ZLIB TBB::tbb nanoflann::nanoflann)
set_target_properties(meshdiff_core PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON OUTPUT_NAME meshdiff_core EXPORT_NAME core
  INSTALL_RPATH "$ORIGIN")

# SPDX-License-Identifier: MIT
add_library(meshdiff_core SHARED
  src/errors.cpp src/interfaces.cpp src/mesh.cpp src/params.cpp src/component.cpp
  src/registry.cpp src/plugin_preflight.cpp src/text_scanner.cpp src/mesh_io.cpp src/shapes.cpp src/stats.cpp
  src/parallel.cpp src/geometry.cpp src/closest_point.cpp src/triangle_bvh.cpp
  src/point_kd_tree.cpp src/mesh_adjacency.cpp src/pseudo_normal.cpp src/limits.cpp src/output_files.cpp
  src/warnings.cpp src/projection_bound.cpp src/correspondence.cpp src/comparison.cpp)
target_include_directories(meshdiff_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(meshdiff_core PUBLIC BOOST_DLL_USE_STD_FS
  MESHDIFF_BUILD_KIND="${MESHDIFF_BUILD_KIND}")
target_link_libraries(meshdiff_core PUBLIC Boost::headers ${CMAKE_DL_LIBS}
  PRIVATE ZLIB::ZLIB TBB::tbb nanoflann::nanoflann)
set_target_properties(meshdiff_core PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON OUTPUT_NAME meshdiff_core)

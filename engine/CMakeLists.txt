# SPDX-License-Identifier: MIT
# libmeshdiff_engine (DESIGN §1): the pipeline every front end calls. It reaches plugins only
# through the registry and reads what components declare; it never names a component id.
# Shared, so that the CLI, the GUI, the Python module and out-of-tree tests (meshdiff/testing.h)
# link one installed library; the renderer's objects are inside it.
add_library(meshdiff_engine SHARED
  src/report.cpp src/summary.cpp src/figure_range.cpp src/compare.cpp src/memory_estimate.cpp src/simplify.cpp src/study.cpp src/study_slurm.cpp src/study_images.cpp
  src/study_spec.cpp src/study_tables.cpp src/plot.cpp src/plot_png.cpp src/render_picture.cpp src/compare_images.cpp
  src/plugin_check.cpp src/plugin_check_metric.cpp src/plugin_check_mapping.cpp
  src/plugin_check_simplifier.cpp src/plugin_check_reader.cpp)
target_include_directories(meshdiff_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/render/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(meshdiff_engine PUBLIC meshdiff_core nlohmann_json::nlohmann_json
  PRIVATE meshdiff_render TBB::tbb)
set_target_properties(meshdiff_engine PROPERTIES EXPORT_NAME engine INSTALL_RPATH "$ORIGIN")

# SPDX-License-Identifier: MIT
# libmeshdiff_engine (DESIGN §1): the pipeline every front end calls. It reaches plugins only
# through the registry and reads what components declare; it never names a component id.
add_library(meshdiff_engine STATIC
  src/report.cpp src/summary.cpp src/compare.cpp src/simplify.cpp src/study.cpp src/study_images.cpp
  src/study_spec.cpp src/study_tables.cpp src/plot.cpp src/plot_png.cpp src/render_picture.cpp src/compare_images.cpp)
target_include_directories(meshdiff_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(meshdiff_engine PUBLIC meshdiff_core meshdiff_render
  nlohmann_json::nlohmann_json PRIVATE TBB::tbb)

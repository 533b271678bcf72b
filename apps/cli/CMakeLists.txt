# SPDX-License-Identifier: MIT
add_library(meshdiff_cli_lib STATIC cli.cpp summary.cpp compare.cpp simplify.cpp
  study.cpp study_images.cpp plot.cpp plot_png.cpp render_cmd.cpp images.cpp)
target_include_directories(meshdiff_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(TBB REQUIRED)
target_link_libraries(meshdiff_cli_lib PUBLIC meshdiff_core meshdiff_render Boost::program_options
  nlohmann_json::nlohmann_json TBB::tbb)

add_executable(meshdiff main.cpp)
target_link_libraries(meshdiff PRIVATE meshdiff_cli_lib)
# A build of the CLI always has its plugins next to it.
add_dependencies(meshdiff ${MESHDIFF_ALL_PLUGINS})

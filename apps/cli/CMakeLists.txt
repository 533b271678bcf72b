# SPDX-License-Identifier: MIT
# meshdiff: argument parsing and printing over the engine, one file per command.
add_library(meshdiff_cli_lib STATIC cli.cpp heap_prefault.cpp cmd_plugins.cpp cmd_info.cpp
  cmd_compare.cpp cmd_simplify.cpp cmd_study.cpp cmd_render.cpp)
target_include_directories(meshdiff_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshdiff_cli_lib PUBLIC meshdiff_engine Boost::program_options)

add_executable(meshdiff main.cpp)
target_link_libraries(meshdiff PRIVATE meshdiff_cli_lib)
# A build of the CLI always has its plugins next to it.
add_dependencies(meshdiff ${MESHDIFF_ALL_PLUGINS})

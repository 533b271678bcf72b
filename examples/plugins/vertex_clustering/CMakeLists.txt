# SPDX-License-Identifier: MIT
# simplifier.vertex_clustering, built out of tree against an installed meshdiff:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build && ctest --test-dir build
#   meshdiff simplify in.ply out.ply --method vertex_clustering --faces 1000 --plugin-dir build/plugins
cmake_minimum_required(VERSION 3.20)
project(vertex_clustering LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(meshdiff 0.1 REQUIRED)
meshdiff_add_plugin(vertex_clustering simplifier SOURCES plugin.cpp ALGO_SOURCES vertex_clustering.cpp)

enable_testing()
if(TARGET meshdiff::testing)
  add_executable(vertex_clustering_test vertex_clustering_test.cpp)
  target_link_libraries(vertex_clustering_test PRIVATE simplifier_vertex_clustering_algo meshdiff::testing
    GTest::gtest_main)
  target_compile_definitions(vertex_clustering_test PRIVATE
    PLUGIN_FILE="$<TARGET_FILE:simplifier_vertex_clustering_plugin>")
  add_dependencies(vertex_clustering_test simplifier_vertex_clustering_plugin)
  add_test(NAME vertex_clustering_test COMMAND vertex_clustering_test)
endif()

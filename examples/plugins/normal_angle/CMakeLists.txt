# SPDX-License-Identifier: MIT
# metric.normal_angle, built out of tree against an installed meshdiff:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build && ctest --test-dir build
#   meshdiff compare a.ply b.ply --metrics normal_angle --plugin-dir build/plugins
cmake_minimum_required(VERSION 3.20)
project(normal_angle LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(meshdiff 0.1 REQUIRED)
meshdiff_add_plugin(normal_angle metric SOURCES plugin.cpp ALGO_SOURCES normal_angle.cpp)

enable_testing()
if(TARGET meshdiff::testing)
  add_executable(normal_angle_test normal_angle_test.cpp)
  target_link_libraries(normal_angle_test PRIVATE metric_normal_angle_algo meshdiff::testing
    GTest::gtest_main)
  target_compile_definitions(normal_angle_test PRIVATE
    PLUGIN_FILE="$<TARGET_FILE:metric_normal_angle_plugin>")
  add_dependencies(normal_angle_test metric_normal_angle_plugin)
  add_test(NAME normal_angle_test COMMAND normal_angle_test)
endif()

# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(meshdiff_test_support STATIC support/test_support.cpp support/mesh_checks.cpp
  support/closest_point_oracle.cpp)
target_include_directories(meshdiff_test_support PUBLIC support)
target_link_libraries(meshdiff_test_support PUBLIC meshdiff_core GTest::gtest)
target_compile_definitions(meshdiff_test_support PUBLIC
  MESHDIFF_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  MESHDIFF_TEST_PLUGIN_DIR="${MESHDIFF_PLUGIN_OUTPUT_DIR}"
  MESHDIFF_TEST_FIXTURE_DIR="${CMAKE_BINARY_DIR}/tests/fixtures/plugins"
  MESHDIFF_TEST_CLI="${CMAKE_BINARY_DIR}/bin/meshdiff")

# meshdiff_add_test(NAME SOURCES ... [LIBS ...]): one executable, every TEST a CTest test.
function(meshdiff_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE meshdiff_test_support GTest::gtest_main ${T_LIBS})
  # Integration tests load the real plugins and run the CLI: build them first.
  add_dependencies(${name} meshdiff ${MESHDIFF_ALL_PLUGINS} meshdiff_fixture_plugins)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 30
    PROPERTIES ENVIRONMENT "MESHDIFF_PLUGIN_PATH=;MESHDIFF_USER_PLUGIN_DIR=")
endfunction()

add_subdirectory(fixtures)

# Shared checks of simplifier tests: topology and Hausdorff measured with the metric algorithms.
add_library(meshdiff_simplifier_checks STATIC support/simplifier_checks.cpp)
target_link_libraries(meshdiff_simplifier_checks PUBLIC meshdiff_test_support
  metric_topology_algo metric_hausdorff_algo)

file(GLOB core_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
meshdiff_add_test(core_tests SOURCES ${core_tests})

file(GLOB app_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*_test.cpp)
meshdiff_add_test(app_tests SOURCES ${app_tests} LIBS meshdiff_cli_lib)

# The engine; its tests also drive the commands over it through cli::run.
file(GLOB engine_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*_test.cpp)
meshdiff_add_test(engine_tests SOURCES ${engine_tests} LIBS meshdiff_engine meshdiff_cli_lib)

file(GLOB render_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_test.cpp)
meshdiff_add_test(render_tests SOURCES ${render_tests} LIBS meshdiff_engine)

# The GUI host (apps/gui): widget model, camera and session, and the xvfb-run smoke tests.
add_subdirectory(gui)

# tests/plugins/<kind>s/<name>_test.cpp tests the algorithm library <kind>_<name>_algo directly;
# files whose name matches no plugin (real_data_test.cpp, ...) go into one integration runner.
foreach(kind reader metric mapping simplifier)
  file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/${kind}s/*_test.cpp)
  set(integration "")
  foreach(f ${files})
    get_filename_component(stem ${f} NAME_WE)
    string(REGEX REPLACE "_test$" "" name ${stem})
    if(TARGET ${kind}_${name}_algo)
      set(extra "")
      if(kind STREQUAL "simplifier")
        set(extra meshdiff_simplifier_checks)
      endif()
      meshdiff_add_test(${kind}_${name}_test SOURCES ${f} LIBS ${kind}_${name}_algo ${extra})
    else()
      list(APPEND integration ${f})
    endif()
  endforeach()
  if(integration)
    set(extra "")
    if(kind STREQUAL "simplifier")
      set(extra meshdiff_simplifier_checks)
    endif()
    meshdiff_add_test(${kind}_integration_tests SOURCES ${integration} LIBS ${extra})
  endif()
endforeach()

# The contract kit on every in-tree plugin (meshdiff check-plugin), with the small sample files
# of tests/data/samples for the readers that have no writer.
foreach(target ${MESHDIFF_ALL_PLUGINS})
  string(REGEX REPLACE "_plugin$" "" stem ${target})
  add_test(NAME check_plugin.${stem}
    COMMAND meshdiff check-plugin $<TARGET_FILE:${target}> --data ${CMAKE_SOURCE_DIR}/tests/data/samples)
  set_tests_properties(check_plugin.${stem} PROPERTIES
    ENVIRONMENT "MESHDIFF_PLUGIN_PATH=;MESHDIFF_USER_PLUGIN_DIR=")
endforeach()

# The SDK from an install tree: out-of-tree examples, check-plugin, new-plugin (tests/sdk). Not in
# the sanitizer build: plugins and tests built out of tree without -fsanitize cannot run against
# an instrumented engine (the ASan runtime must come first), and the Release suite covers it.
if(NOT MESHDIFF_SANITIZE)
  add_test(NAME sdk.install_build_and_use_out_of_tree_plugins
    COMMAND bash ${CMAKE_SOURCE_DIR}/tests/sdk/sdk_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(sdk.install_build_and_use_out_of_tree_plugins PROPERTIES TIMEOUT 900)
endif()

# The Python module (tests/python, pytest) against this build's package and command line tool.
if(MESHDIFF_PYTHON)
  add_test(NAME python.pytest
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MESHDIFF_CLI=$<TARGET_FILE:meshdiff>;MESHDIFF_PLUGIN_PATH=;MESHDIFF_USER_PLUGIN_DIR=")
endif()

# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.20)
project(meshdiff VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(MESHDIFF_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(MESHDIFF_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(MESHDIFF_TESTS "Build the tests" ON)
option(MESHDIFF_BENCH "Build the benchmarks (bench/run.sh)" OFF)
# Not in sanitizer builds: an instrumented module cannot load into an uninstrumented python3
# without LD_PRELOAD of the ASan runtime (BUILD-NOTES); the Release pass tests it.
if(MESHDIFF_SANITIZE OR MESHDIFF_FUZZ)
  set(python_default OFF)
else()
  set(python_default ON)
endif()
option(MESHDIFF_PYTHON "Build the Python module (pybind11)" ${python_default})

include(GNUInstallDirs)
# One layout for build and install trees: bin/ and lib/ side by side, the plugins in
# lib/meshdiff/plugins next to libmeshdiff_core.so, where the registry looks (DESIGN §1).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(MESHDIFF_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/meshdiff/plugins)
set(MESHDIFF_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/meshdiff/plugins)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_BUILD_RPATH "$ORIGIN/../lib;$ORIGIN/../..")
# Installed executables find the libraries relative to themselves, so a prefix can move.
file(RELATIVE_PATH MESHDIFF_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${MESHDIFF_BIN_TO_LIB}")

add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
if(MESHDIFF_SANITIZE OR MESHDIFF_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MESHDIFF_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(TBB REQUIRED)
find_package(nanoflann REQUIRED)

# Recorded in every ABI stamp: a plugin from another build kind is refused at load time.
set(MESHDIFF_BUILD_KIND "${CMAKE_BUILD_TYPE}")
if(MESHDIFF_SANITIZE OR MESHDIFF_FUZZ)
  set(MESHDIFF_BUILD_KIND "${MESHDIFF_BUILD_KIND}+asan")
endif()

include(cmake/meshdiff_plugin.cmake)

# Generated headers (meshdiff/build_kind.h), in the build tree and installed.
set(MESHDIFF_GENERATED_INCLUDE ${CMAKE_BINARY_DIR}/generated/include)
add_subdirectory(core)
add_library(meshdiff::core ALIAS meshdiff_core)
file(GLOB MESHDIFF_PLUGIN_DIRS LIST_DIRECTORIES true
     ${CMAKE_SOURCE_DIR}/plugins/readers/* ${CMAKE_SOURCE_DIR}/plugins/metrics/*
     ${CMAKE_SOURCE_DIR}/plugins/mappings/* ${CMAKE_SOURCE_DIR}/plugins/simplifiers/*)
list(SORT MESHDIFF_PLUGIN_DIRS)
foreach(dir ${MESHDIFF_PLUGIN_DIRS})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# Every plugin module target, for the executables and tests that need them built first.
get_property(MESHDIFF_ALL_PLUGINS GLOBAL PROPERTY MESHDIFF_ALL_PLUGINS)
add_subdirectory(render)
add_subdirectory(engine)
add_library(meshdiff::engine ALIAS meshdiff_engine)
add_subdirectory(apps/log)
add_subdirectory(apps/cli)
add_subdirectory(apps/gui)
if(MESHDIFF_PYTHON)
  # Debian's python3, the one python3-numpy serves, not a pyenv one first on PATH (BUILD-NOTES).
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  add_subdirectory(python)
endif()

include(cmake/meshdiff_install.cmake)

if(MESHDIFF_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MESHDIFF_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(MESHDIFF_BENCH)
  add_subdirectory(bench)
endif()

# SPDX-License-Identifier: MIT
# meshdiff_add_plugin(NAME KIND SOURCES plugin.cpp ... [ALGO_SOURCES a.cpp ...] [LIBS ...])
#
# One function for in-tree and out-of-tree plugins (installed with meshdiffConfig.cmake).
# KIND is reader, metric, mapping or simplifier; NAME is snake_case. It builds the MODULE
# `<KIND>.<NAME>.so` (the file name the registry filters on) as target `<KIND>_<NAME>_plugin`:
# - the ABI stamp comes from meshdiff/plugin.h and the installed meshdiff/build_kind.h, so
#   nothing needs defining by hand;
# - symbols are hidden: the library exports only `meshdiff_abi_v1` and `meshdiff_register_v1`;
# - every symbol must resolve at link time (--no-undefined), so a missing one is a build error,
#   not a refusal at load time;
# - it is installed into MESHDIFF_PLUGIN_INSTALL_DIR (default `<libdir>/meshdiff/plugins` of the
#   project's install prefix), where `meshdiff plugins` finds it.
# With ALGO_SOURCES the algorithm is also a static PIC library `<KIND>_<NAME>_algo`, linked into
# the module and into tests; LIBS are linked into it (or into the module without ALGO_SOURCES).
# The module is written to MESHDIFF_PLUGIN_OUTPUT_DIR (default `${CMAKE_BINARY_DIR}/plugins`),
# a folder to give `meshdiff --plugin-dir`.
include_guard(GLOBAL)
include(GNUInstallDirs)

function(meshdiff_add_plugin NAME KIND)
  cmake_parse_arguments(P "" "" "SOURCES;ALGO_SOURCES;LIBS" ${ARGN})
  if(NOT KIND MATCHES "^(reader|metric|mapping|simplifier)$")
    message(FATAL_ERROR "meshdiff_add_plugin(${NAME} ${KIND}): KIND must be reader, metric, "
                        "mapping or simplifier")
  endif()
  if(NOT NAME MATCHES "^[a-z][a-z0-9_]*$")
    message(FATAL_ERROR "meshdiff_add_plugin(${NAME}): NAME must be snake_case (a-z, 0-9, _)")
  endif()
  if(NOT P_SOURCES)
    message(FATAL_ERROR "meshdiff_add_plugin(${NAME} ${KIND}): no SOURCES")
  endif()
  set(hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

  set(mod ${KIND}_${NAME}_plugin)
  add_library(${mod} MODULE ${P_SOURCES})
  if(P_ALGO_SOURCES)
    set(algo ${KIND}_${NAME}_algo)
    add_library(${algo} STATIC ${P_ALGO_SOURCES})
    target_include_directories(${algo} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${algo} PUBLIC meshdiff::core ${P_LIBS})
    set_target_properties(${algo} PROPERTIES POSITION_INDEPENDENT_CODE ON ${hidden})
    target_link_libraries(${mod} PRIVATE ${algo})
  else()
    target_link_libraries(${mod} PRIVATE meshdiff::core ${P_LIBS})
  endif()

  if(DEFINED MESHDIFF_PLUGIN_OUTPUT_DIR)
    set(out ${MESHDIFF_PLUGIN_OUTPUT_DIR})
  else()
    set(out ${CMAKE_BINARY_DIR}/plugins)
  endif()
  if(DEFINED MESHDIFF_PLUGIN_INSTALL_DIR)
    set(dest ${MESHDIFF_PLUGIN_INSTALL_DIR})
  else()
    set(dest ${CMAKE_INSTALL_LIBDIR}/meshdiff/plugins)
  endif()
  # The build tree finds core through the imported target's folder (out of tree) or ../..
  # (in tree); installed plugins sit in <libdir>/meshdiff/plugins, two levels below core.
  set(build_rpath "$ORIGIN/../..")
  get_target_property(core_imported meshdiff::core IMPORTED)
  if(core_imported)
    get_target_property(core_location meshdiff::core LOCATION)
    get_filename_component(core_dir "${core_location}" DIRECTORY)
    list(APPEND build_rpath "${core_dir}")
  endif()
  set_target_properties(${mod} PROPERTIES
    PREFIX "" SUFFIX ".so" OUTPUT_NAME "${KIND}.${NAME}"
    LIBRARY_OUTPUT_DIRECTORY ${out}
    BUILD_RPATH "${build_rpath}" INSTALL_RPATH "$ORIGIN/../.."
    POSITION_INDEPENDENT_CODE ON ${hidden})
  if(NOT MESHDIFF_SANITIZE AND NOT MESHDIFF_FUZZ)
    target_link_options(${mod} PRIVATE -Wl,--no-undefined)
  endif()
  install(TARGETS ${mod} LIBRARY DESTINATION ${dest})
  set_property(GLOBAL APPEND PROPERTY MESHDIFF_ALL_PLUGINS ${mod})
endfunction()

# SPDX-License-Identifier: MIT
# meshdiff_add_plugin(KIND NAME ALGO_SOURCES a.cpp ... PLUGIN_SOURCES plugin.cpp [LIBS ...])
#
# Builds the algorithm as a static PIC library `<kind>_<name>_algo` (linked into tests and the
# fuzzers) and a MODULE `<kind>.<name>.so` in the plugin folder that the registry scans.
# Plugins export only their ABI stamp and entry symbol (-fvisibility=hidden) and must resolve
# every symbol at link time (--no-undefined), so a missing symbol is a build error, not a
# load-time surprise.
function(meshdiff_add_plugin KIND NAME)
  cmake_parse_arguments(P "" "" "ALGO_SOURCES;PLUGIN_SOURCES;LIBS" ${ARGN})
  set(algo ${KIND}_${NAME}_algo)
  add_library(${algo} STATIC ${P_ALGO_SOURCES})
  target_include_directories(${algo} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${algo} PUBLIC meshdiff_core ${P_LIBS})
  set_target_properties(${algo} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

  set(mod ${KIND}_${NAME}_plugin)
  add_library(${mod} MODULE ${P_PLUGIN_SOURCES})
  target_link_libraries(${mod} PRIVATE ${algo})
  set_target_properties(${mod} PROPERTIES
    PREFIX "" OUTPUT_NAME "${KIND}.${NAME}"
    LIBRARY_OUTPUT_DIRECTORY ${MESHDIFF_PLUGIN_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    BUILD_RPATH "$ORIGIN/../..")
  if(NOT MESHDIFF_SANITIZE AND NOT MESHDIFF_FUZZ)
    target_link_options(${mod} PRIVATE -Wl,--no-undefined)
  endif()
  set(MESHDIFF_ALL_PLUGINS ${MESHDIFF_ALL_PLUGINS} ${mod} CACHE INTERNAL "")
endfunction()

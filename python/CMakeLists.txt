# The Python module (pybind11 from Debian): build/python/meshdiff is an importable package
# (the extension next to __init__.py), installed into Debian's dist-packages layout.
set(MESHDIFF_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/meshdiff)

# NO_EXTRAS: no LTO pass (the work is in the engine; LTO only slowed the build).
pybind11_add_module(meshdiff_python MODULE NO_EXTRAS
  src/module.cpp
  src/mesh_arrays.cpp)
target_link_libraries(meshdiff_python PRIVATE meshdiff_engine meshdiff_core)
set_target_properties(meshdiff_python PROPERTIES
  OUTPUT_NAME _meshdiff
  LIBRARY_OUTPUT_DIRECTORY ${MESHDIFF_PYTHON_PACKAGE_DIR}
  BUILD_RPATH "$ORIGIN/../../lib")

# The pure-Python part and the type stubs, copied beside the extension at build time.
set(meshdiff_python_files __init__.py __init__.pyi py.typed)
set(copied)
foreach(f ${meshdiff_python_files})
  add_custom_command(OUTPUT ${MESHDIFF_PYTHON_PACKAGE_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/meshdiff/${f}
            ${MESHDIFF_PYTHON_PACKAGE_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/meshdiff/${f})
  list(APPEND copied ${MESHDIFF_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(meshdiff_python_files ALL DEPENDS ${copied})
add_dependencies(meshdiff_python meshdiff_python_files)

# Where Debian's /usr/bin/python3 looks: /usr/lib/python3/dist-packages for the /usr prefix,
# <prefix>/lib/python3.X/dist-packages otherwise (/usr/local included). The extension's RPATH
# is relative, so the prefix can move.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_dir lib/python3/dist-packages)
else()
  set(default_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(MESHDIFF_PYTHON_INSTALL_DIR ${default_dir} CACHE STRING
    "Folder (relative to the prefix) the meshdiff Python package is installed into")
file(RELATIVE_PATH module_to_lib ${CMAKE_INSTALL_PREFIX}/${MESHDIFF_PYTHON_INSTALL_DIR}/meshdiff
     ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(meshdiff_python PROPERTIES INSTALL_RPATH "$ORIGIN/${module_to_lib}")
install(TARGETS meshdiff_python LIBRARY DESTINATION ${MESHDIFF_PYTHON_INSTALL_DIR}/meshdiff)
foreach(f ${meshdiff_python_files})
  install(FILES meshdiff/${f} DESTINATION ${MESHDIFF_PYTHON_INSTALL_DIR}/meshdiff)
endforeach()

# SPDX-License-Identifier: MIT
# The install tree (`cmake --install build --prefix PREFIX`) and its CMake package:
#   bin/meshdiff, bin/meshdiff-gui
#   <libdir>/libmeshdiff_core.so, <libdir>/libmeshdiff_engine.so, <libdir>/meshdiff/plugins/*.so
#   include/meshdiff/...                       core, engine, render and testing headers
#   <libdir>/cmake/meshdiff/meshdiffConfig.cmake (+ version, targets, meshdiff_plugin.cmake)
# An out-of-tree plugin needs only `find_package(meshdiff)` and `meshdiff_add_plugin`.
include(CMakePackageConfigHelpers)
set(MESHDIFF_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/meshdiff)

install(TARGETS meshdiff_core meshdiff_engine EXPORT meshdiffTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS meshdiff meshdiff-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY core/include/meshdiff engine/include/meshdiff render/include/meshdiff
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${MESHDIFF_GENERATED_INCLUDE}/meshdiff/build_kind.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshdiff)
install(EXPORT meshdiffTargets NAMESPACE meshdiff:: DESTINATION ${MESHDIFF_CMAKE_INSTALL_DIR})

configure_package_config_file(cmake/meshdiffConfig.cmake.in
  ${CMAKE_BINARY_DIR}/generated/meshdiffConfig.cmake
  INSTALL_DESTINATION ${MESHDIFF_CMAKE_INSTALL_DIR}
  PATH_VARS CMAKE_INSTALL_BINDIR CMAKE_INSTALL_LIBDIR CMAKE_INSTALL_INCLUDEDIR)
# Plugins are checked against the ABI stamp anyway; the version file admits the same minor.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/generated/meshdiffConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/generated/meshdiffConfig.cmake
  ${CMAKE_BINARY_DIR}/generated/meshdiffConfigVersion.cmake cmake/meshdiff_plugin.cmake
  DESTINATION ${MESHDIFF_CMAKE_INSTALL_DIR})

# `cpack -G DEB` in the build folder: one Debian package of the install tree.
set(CPACK_PACKAGE_NAME meshdiff)
set(CPACK_PACKAGE_VENDOR "meshdiff")
set(CPACK_PACKAGE_CONTACT "meshdiff developers <meshdiff@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Compare surface meshes: distances, curvature, simplifiers")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libboost-dev, nlohmann-json3-dev")
set(CPACK_GENERATOR DEB)
include(CPack)

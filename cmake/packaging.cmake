# Packages (cpack -G DEB in the build folder; tests/package/deb_test.sh): one Debian package with the
# CLI, the library, its headers, CMake config and pkg-config file, the Python module, robots/, meshes/
# and the documents. Runtime dependencies are found by dpkg-shlibdeps from what the binaries link.
# Relocatable: the prefix is found from the .pc file's own folder (the package installs under /usr, a
# plain install under CMAKE_INSTALL_PREFIX, an unpacked one anywhere).
file(RELATIVE_PATH SWZ_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${PROJECT_SOURCE_DIR}/cmake/swz.pc.in ${PROJECT_BINARY_DIR}/swz.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/swz.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
foreach(document README.md CHANGELOG.md CITATION.cff)  # LICENSE: CMakeLists.txt
  if(EXISTS ${PROJECT_SOURCE_DIR}/${document})
    install(FILES ${PROJECT_SOURCE_DIR}/${document} DESTINATION ${CMAKE_INSTALL_DOCDIR})
  endif()
endforeach()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME swz)
set(CPACK_PACKAGE_VENDOR "The swz authors")
set(CPACK_PACKAGE_CONTACT "The swz authors <swz@users.noreply.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The headers and the CMake config need the dependencies' headers to be used from C++.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libeigen3-dev, python3-numpy, python3-matplotlib")
set(CPACK_PACKAGE_DESCRIPTION "The safe working zone of a 3-RRS parallel manipulator described in URDF:
the part of its workspace free of loss- and gain-type singularities, link interference
and joint limits, every radius proven. The swz command, the C++ library (headers, CMake
package swz::swz, pkg-config swz), the Python module and the default robots.")
include(CPack)

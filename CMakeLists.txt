# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.22)
project(swz VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Safe working zones of 3-RRS parallel manipulators")
# The licence (LICENSE; every dependency's in docs/licences.md), as an SPDX expression: the package config
# exports it as swz_LICENSE.
set(SWZ_LICENSE "BSD-3-Clause")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SWZ_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SWZ_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" OFF)
option(SWZ_WERROR "Treat compiler warnings as errors" ON)
option(SWZ_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(SWZ_MPI AUTO CACHE STRING "swz sweep over MPI ranks: AUTO (when MPI is found), ON (required) or OFF")
set_property(CACHE SWZ_MPI PROPERTY STRINGS AUTO ON OFF)
option(SWZ_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; instruments the library)" OFF)
# SWZ_ASSERT's checks (src/common/demand.h): on in Debug and sanitizer builds unless asked otherwise.
if(CMAKE_BUILD_TYPE STREQUAL "Debug" OR SWZ_SANITIZE)
  set(swz_assertions_default ON)
else()
  set(swz_assertions_default OFF)
endif()
option(SWZ_ASSERTIONS "Compile SWZ_ASSERT's internal checks in (SWZ_DEMAND's are always on)" ${swz_assertions_default})
# libswz as a shared library (libswz.so.MAJOR.MINOR, src/CMakeLists.txt); BUILD_SHARED_LIBS=ON sets it too.
option(SWZ_SHARED "Build libswz as a shared library (the default: static)" ${BUILD_SHARED_LIBS})

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(assimp REQUIRED)
find_package(CGAL REQUIRED)  # exact predicates (the kernel, LGPL-3.0+; header-only; GMP, MPFR)
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# swz plan (issue 34): OMPL's planners (Debian's libompl-dev, BSD-3-Clause), optional. Without it the CLI
# builds and `swz plan` says how to get it (exit 2).
set(SWZ_OMPL AUTO CACHE STRING "swz plan with OMPL: AUTO (when OMPL is found), ON (required) or OFF")
set_property(CACHE SWZ_OMPL PROPERTY STRINGS AUTO ON OFF)
set(SWZ_WITH_OMPL OFF)
if(SWZ_OMPL STREQUAL "ON")
  find_package(ompl REQUIRED)
  set(SWZ_WITH_OMPL ON)
elseif(SWZ_OMPL STREQUAL "AUTO")
  find_package(ompl QUIET)
  if(OMPL_FOUND)
    set(SWZ_WITH_OMPL ON)
  endif()
elseif(NOT SWZ_OMPL STREQUAL "OFF")
  message(FATAL_ERROR "SWZ_OMPL must be AUTO, ON or OFF, not '${SWZ_OMPL}'")
endif()
message(STATUS "swz plan with OMPL: ${SWZ_WITH_OMPL}")
set(SWZ_WITH_MPI OFF)
if(SWZ_MPI STREQUAL "ON")
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(SWZ_WITH_MPI ON)
elseif(SWZ_MPI STREQUAL "AUTO")
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
  set(SWZ_WITH_MPI ${MPI_CXX_FOUND})
elseif(NOT SWZ_MPI STREQUAL "OFF")
  message(FATAL_ERROR "SWZ_MPI must be AUTO, ON or OFF, not '${SWZ_MPI}'")
endif()
message(STATUS "swz sweep with MPI: ${SWZ_WITH_MPI}")
# swz optimize's algorithms: pagmo2 (Debian's libpagmo-dev; LGPL-3.0+ / GPL-3.0+, linked dynamically).
# AUTO builds the command when pagmo is found; without it, swz optimize says how to get it (exit 2).
set(SWZ_PAGMO AUTO CACHE STRING "swz optimize with pagmo2: AUTO, ON (required) or OFF")
set_property(CACHE SWZ_PAGMO PROPERTY STRINGS AUTO ON OFF)
set(SWZ_WITH_PAGMO OFF)
if(SWZ_PAGMO STREQUAL "ON")
  find_package(Pagmo REQUIRED)
  set(SWZ_WITH_PAGMO ON)
elseif(SWZ_PAGMO STREQUAL "AUTO")
  find_package(Pagmo QUIET)
  set(SWZ_WITH_PAGMO ${Pagmo_FOUND})
elseif(NOT SWZ_PAGMO STREQUAL "OFF")
  message(FATAL_ERROR "SWZ_PAGMO must be AUTO, ON or OFF, not '${SWZ_PAGMO}'")
endif()
message(STATUS "swz optimize with pagmo2: ${SWZ_WITH_PAGMO}")
# Python bindings (python/): AUTO builds them when pybind11 and Python 3 are found, not in the sanitizer
# and fuzzing builds (an instrumented module cannot load into the system's python3).
set(SWZ_PYTHON AUTO CACHE STRING "Python bindings: AUTO, ON (required) or OFF")
set_property(CACHE SWZ_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(SWZ_WITH_PYTHON OFF)
if(NOT SWZ_PYTHON STREQUAL "OFF" AND NOT SWZ_SANITIZE AND NOT SWZ_FUZZ)
  # The interpreter: -DPython_EXECUTABLE=... when given (setup.py passes the one running pip). Otherwise
  # the Python of the installation that provides pybind11 (Debian's python3 for pybind11-dev, a venv's or
  # a conda env's for theirs): the module is built with that pybind11 and is tested with its packages
  # (pytest, NumPy), which another python3 earlier on PATH (pyenv's, say) may not have.
  if(NOT Python_EXECUTABLE AND NOT Python_ROOT_DIR)
    foreach(prefix IN LISTS CMAKE_PREFIX_PATH CMAKE_SYSTEM_PREFIX_PATH)
      if(EXISTS "${prefix}/lib/cmake/pybind11/pybind11Config.cmake"
         OR EXISTS "${prefix}/share/cmake/pybind11/pybind11Config.cmake")
        set(Python_ROOT_DIR "${prefix}")  # searched first (FindPython's LOCATION strategy), then PATH
        break()
      endif()
    endforeach()
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    find_package(pybind11 CONFIG)
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    set(SWZ_WITH_PYTHON ON)
  elseif(SWZ_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "SWZ_PYTHON=ON: pybind11-dev and python3-dev are needed")
  endif()
endif()
message(STATUS "swz Python bindings: ${SWZ_WITH_PYTHON}")

set(SWZ_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(SWZ_WERROR)
  list(APPEND SWZ_WARNINGS -Werror)
endif()

if(SWZ_SANITIZE)
  # Compiled at -O1 with line tables only (-g1: the reports' stack traces keep file and line), whatever the
  # build type: the same checks, in about half the compile time of -O2 -g (README.md, "Checked builds").
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -O1 -g1)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 reports false maybe-uninitialized warnings inside libstdc++ under the sanitizers.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
  # SWZ_SANITIZED: for the tests that run a smaller case there (with GCC or clang alike, which
  # __SANITIZE_ADDRESS__ is not: clang does not define it).
  add_compile_definitions(SWZ_SANITIZED)
endif()
if(SWZ_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SWZ_FUZZ needs clang (CXX=clang++); see tools/run_fuzzers.sh")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(SWZ_ASSERTIONS)
  add_compile_definitions(SWZ_ASSERTIONS)
endif()
message(STATUS "swz internal assertions (SWZ_ASSERT): ${SWZ_ASSERTIONS}")
add_subdirectory(src)
if(SWZ_WITH_PYTHON)
  add_subdirectory(python)
endif()

# The API reference (Doxygen over include/swz): cmake --build build --target doc, build/doc/html.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  configure_file(docs/Doxyfile.in ${PROJECT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc COMMAND Doxygen::doxygen ${PROJECT_BINARY_DIR}/Doxyfile
                    WORKING_DIRECTORY ${PROJECT_BINARY_DIR} COMMENT "swz: API reference (build/doc/html)")
endif()

# The suite needs GoogleTest, which only the test tools install (tools/install-deps.sh without --run):
# without it the library and the CLI still build, and the configure step says so.
if(SWZ_BUILD_TESTS)
  find_package(GTest QUIET)
  if(GTest_FOUND)
    enable_testing()
    add_subdirectory(tests)
  else()
    message(STATUS "swz tests: not built (GoogleTest not found; tools/install-deps.sh installs it)")
  endif()
endif()
if(SWZ_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SWZ_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Package config so that other projects can find_package(swz) and link swz::swz.
install(EXPORT swzTargets NAMESPACE swz:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swz)
configure_package_config_file(cmake/swzConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/swzConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swz)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/swzConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/swzConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/swzConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swz)
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/swz/robots)
# The meshes and the package manifest beside them: share/swz is the ROS package "swz" whose URIs
# package://swz/meshes/... the mesh robot uses.
install(DIRECTORY meshes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/swz/meshes)
install(FILES package.xml LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/swz)
# The licence and the dependencies' licences, with the package's documentation (share/doc/swz).
install(FILES LICENSE docs/licences.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
include(cmake/packaging.cmake)


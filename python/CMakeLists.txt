# SPDX-License-Identifier: BSD-3-Clause
# The Python module `swz` (pybind11), built into build/python/; tests/python runs its pytest suite.
pybind11_add_module(swz_python MODULE swz_python.cpp)
set_target_properties(swz_python PROPERTIES OUTPUT_NAME swz)
target_include_directories(swz_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swz_python PRIVATE swz swz_plan swz_study nlohmann_json::nlohmann_json)  # the library, not the CLI's code
target_compile_options(swz_python PRIVATE ${SWZ_WARNINGS})
# Where the module installs, under the prefix (-DSWZ_PYTHON_INSTALL_DIR=... sets it). Derived from the
# interpreter's sysconfig: Debian's python3 (its "deb_system" scheme) reads modules from
# PREFIX/lib/python3/dist-packages, the layout of the .deb (installed under /usr) and of an install to
# /usr; any other interpreter from its "platlib" path under the prefix (lib/python3.X/site-packages).
if(NOT SWZ_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c "import os, sysconfig
scheme = 'deb_system' if 'deb_system' in sysconfig.get_scheme_names() else 'posix_prefix'
base = '/swz-prefix'
print(os.path.relpath(sysconfig.get_path('platlib', scheme, vars={'base': base, 'platbase': base}), base))"
    OUTPUT_VARIABLE SWZ_PYTHON_SITE_DIR OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE SWZ_PYTHON_SITE_RESULT)
  if(NOT SWZ_PYTHON_SITE_RESULT EQUAL 0 OR SWZ_PYTHON_SITE_DIR STREQUAL "" OR SWZ_PYTHON_SITE_DIR MATCHES "^[.][.]")
    message(FATAL_ERROR "${Python_EXECUTABLE} does not say where its modules go; set SWZ_PYTHON_INSTALL_DIR")
  endif()
  set(SWZ_PYTHON_INSTALL_DIR "${SWZ_PYTHON_SITE_DIR}" CACHE STRING "Python module folder, under the prefix")
endif()
message(STATUS "swz Python module installs to PREFIX/${SWZ_PYTHON_INSTALL_DIR}")
if(SWZ_SHARED)  # the installed module finds the installed libswz.so under any prefix
  file(RELATIVE_PATH SWZ_PYTHON_TO_LIB /prefix/${SWZ_PYTHON_INSTALL_DIR} /prefix/${CMAKE_INSTALL_LIBDIR})
  set_target_properties(swz_python PROPERTIES INSTALL_RPATH "$ORIGIN/${SWZ_PYTHON_TO_LIB}")
endif()
install(TARGETS swz_python LIBRARY DESTINATION ${SWZ_PYTHON_INSTALL_DIR})

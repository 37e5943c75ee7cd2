# SPDX-License-Identifier: BSD-3-Clause
# The Python module `swz` (pybind11), built into build/python/; tests/python runs its pytest suite.
pybind11_add_module(swz_python MODULE swz_python.cpp)
set_target_properties(swz_python PROPERTIES OUTPUT_NAME swz)
target_include_directories(swz_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swz_python PRIVATE swz swz_cli_io)
target_compile_options(swz_python PRIVATE ${SWZ_WARNINGS})
install(TARGETS swz_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)

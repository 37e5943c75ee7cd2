# SPDX-License-Identifier: BSD-3-Clause
# The Python module `swz` (pybind11), built into build/python/; tests/python runs its pytest suite.
pybind11_add_module(swz_python MODULE swz_python.cpp)
set_target_properties(swz_python PROPERTIES OUTPUT_NAME swz)
target_include_directories(swz_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swz_python PRIVATE swz swz_plan nlohmann_json::nlohmann_json)  # the library, not the CLI's code
target_compile_options(swz_python PRIVATE ${SWZ_WARNINGS})
# Where Debian's python3 looks for modules under the prefix (not the multiarch library folder).
set(SWZ_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Python module folder, under the prefix")
install(TARGETS swz_python LIBRARY DESTINATION ${SWZ_PYTHON_INSTALL_DIR})

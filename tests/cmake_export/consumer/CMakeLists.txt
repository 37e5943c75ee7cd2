# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.22)
project(swz_consumer LANGUAGES CXX)
find_package(swz REQUIRED)
# The package says its licence (the SPDX expression of LICENSE).
if(NOT swz_LICENSE STREQUAL "BSD-3-Clause")
  message(FATAL_ERROR "swz_LICENSE is '${swz_LICENSE}', not BSD-3-Clause")
endif()
add_executable(swz_consumer main.cpp)
target_link_libraries(swz_consumer PRIVATE swz::swz)

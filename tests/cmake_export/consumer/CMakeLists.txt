# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.22)
project(swz_consumer LANGUAGES CXX)
find_package(swz REQUIRED)
add_executable(swz_consumer main.cpp)
target_link_libraries(swz_consumer PRIVATE swz::swz)

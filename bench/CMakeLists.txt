# SPDX-License-Identifier: BSD-3-Clause
# Google Benchmark programs (off by default: cmake -DSWZ_BUILD_BENCHMARKS=ON).
#   cmake -S . -B build-bench -DSWZ_BUILD_BENCHMARKS=ON && cmake --build build-bench -j2
#   build-bench/bench/swz_bench --benchmark_min_time=0.2
find_package(benchmark REQUIRED)

add_executable(swz_bench swz_bench.cpp)
# Private headers (src/collision/tri_tri_intersect.h) are benchmarked too.
target_include_directories(swz_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swz_bench PRIVATE swz benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(swz_bench PRIVATE SWZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(swz_bench PRIVATE ${SWZ_WARNINGS})

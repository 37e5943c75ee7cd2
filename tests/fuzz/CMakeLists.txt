# libFuzzer targets (-DSWZ_FUZZ=ON, clang only): run them with tools/run_fuzzers.sh.
add_executable(fuzz_robot_loader fuzz_robot_loader.cpp)
target_link_libraries(fuzz_robot_loader PRIVATE swz)
add_executable(fuzz_csv_readers fuzz_csv_readers.cpp)
target_link_libraries(fuzz_csv_readers PRIVATE swz_cli_io)
foreach(target fuzz_robot_loader fuzz_csv_readers)
  target_compile_options(${target} PRIVATE ${SWZ_WARNINGS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

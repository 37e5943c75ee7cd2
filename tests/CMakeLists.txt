# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)

# A command-line test script: bash SCRIPT PATH/TO/swz [ARGS...], run from the repository root.
function(swz_cli_test name script timeout)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:swz_cli> ${ARGN}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout})
endfunction()
include(GoogleTest)

# The pipeline's direction: no stage includes a later one (tools/check_stages.py, docs/architecture.md).
add_test(NAME pipeline_stages COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/check_stages.py ${PROJECT_SOURCE_DIR})

# tests/ mirrors src/: one folder per stage.
add_executable(swz_tests
  common/parallel_for_test.cpp
  common/demand_test.cpp
  common/proof_arithmetic_test.cpp
  io/units_test.cpp
  io/input_limits_test.cpp
  io/utf8_text_test.cpp
  io/mesh_face_count_test.cpp
  io/urdf_loader_test.cpp
  io/srdf_loader_test.cpp
  io/triangle_mesh_test.cpp
  io/isolated_read_test.cpp
  io/mesh_isolation_test.cpp
  io/inertial_test.cpp
  io/urdf_writer_test.cpp
  kinematics/kinematics_test.cpp
  kinematics/singularity_test.cpp
  kinematics/motion_bounds_test.cpp
  kinematics/interval_test.cpp
  kinematics/cell_enclosure_test.cpp
  kinematics/cell_body_poses_test.cpp
  kinematics/numerics_test.cpp
  kinematics/rate_rounding_test.cpp
  collision/interference_test.cpp
  collision/mesh_interference_test.cpp
  collision/contact_policy_test.cpp
  collision/packing_test.cpp
  collision/collision_limits_test.cpp
  margins/pose_margins_test.cpp
  margins/evaluate_pose_test.cpp
  margins/sigma_min_bound_test.cpp
  search/slice_search_test.cpp
  search/s3_search_test.cpp
  search/certified_audit_test.cpp
  search/cover_tiling_test.cpp
  search/polar_cells_test.cpp
  search/cell_refiner_test.cpp
  search/level_order_test.cpp
  search/scaled_cells_test.cpp
  search/readme_numbers_test.cpp
  search/slice_boundary_test.cpp
  search/ray_march_test.cpp
  search/search_stop_test.cpp
  search/design_space_test.cpp
  results/swz_run_test.cpp
  results/pose_margin_zone_test.cpp
  results/cylinders_test.cpp
  results/path_check_test.cpp
  results/safe_zone_test.cpp
  results/region_shapes_test.cpp
  results/convex_solids_test.cpp
  results/scene_export_test.cpp
  design/design_variation_test.cpp
  design/design_evaluation_test.cpp
  plan/path_planner_test.cpp
  design/design_stop_test.cpp
  cli/run_state_test.cpp
  cli/json_text_test.cpp
  cli/run_folder_unit_test.cpp
  cli/csv_fields_test.cpp
  cli/progress_line_test.cpp
  cli/output_target_test.cpp
  study/optimize_study_test.cpp
)
target_include_directories(swz_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swz_tests PRIVATE swz swz_plan swz_study swz_cli_io assimp::assimp urdfdom::urdfdom_model GTest::gtest GTest::gmock
                      GTest::gtest_main)
target_compile_definitions(swz_tests PRIVATE SWZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(swz_tests PRIVATE ${SWZ_WARNINGS})
gtest_discover_tests(swz_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# The shipped robots as ROS tools read them (Debian's ROS packages, installed by tools/install-deps.sh):
# resource_retriever resolves their mesh URIs, kdl_parser + orocos-kdl close their loops at the joint
# vector swz pose exports. Built when the three are found, but not in a sanitizer build: there KDL's solvers
# and a full pose report per pose take 230 s, and the reports' code runs under the sanitizers in cli too.
find_path(SWZ_KDL_PARSER_INCLUDE kdl_parser/kdl_parser.hpp)
find_path(SWZ_RESOURCE_RETRIEVER_INCLUDE resource_retriever/retriever.h)
find_library(SWZ_KDL_PARSER_LIBRARY kdl_parser)
find_library(SWZ_OROCOS_KDL_LIBRARY orocos-kdl)
find_library(SWZ_RESOURCE_RETRIEVER_LIBRARY resource_retriever)
if(SWZ_SANITIZE)
  message(STATUS "swz: ROS consumer tests off in a sanitizer build (the Release suite runs them)")
elseif(SWZ_KDL_PARSER_INCLUDE AND SWZ_RESOURCE_RETRIEVER_INCLUDE AND SWZ_KDL_PARSER_LIBRARY
       AND SWZ_OROCOS_KDL_LIBRARY AND SWZ_RESOURCE_RETRIEVER_LIBRARY)
  add_executable(swz_ros_tests ros/ros_consumers_test.cpp)
  target_include_directories(swz_ros_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src
                             ${SWZ_KDL_PARSER_INCLUDE} ${SWZ_RESOURCE_RETRIEVER_INCLUDE})
  target_link_libraries(swz_ros_tests PRIVATE swz swz_cli_io tinyxml2::tinyxml2 ${SWZ_KDL_PARSER_LIBRARY}
                        ${SWZ_OROCOS_KDL_LIBRARY} ${SWZ_RESOURCE_RETRIEVER_LIBRARY} GTest::gtest GTest::gtest_main)
  target_compile_definitions(swz_ros_tests PRIVATE SWZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(swz_ros_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
else()
  message(STATUS "swz: ROS consumer tests off (libkdl-parser-dev, liborocos-kdl-dev, libresource-retriever-dev)")
endif()

# The Python bindings (python/), against swz run and against themselves, with Debian's python3 + pytest.
if(SWZ_WITH_PYTHON)
  add_test(NAME python_bindings COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                        ${PROJECT_SOURCE_DIR}/python/tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_bindings PROPERTIES TIMEOUT 300 ENVIRONMENT
                       "PYTHONPATH=$<TARGET_FILE_DIR:swz_python>;SWZ_CLI=$<TARGET_FILE:swz_cli>")
  # The package (pyproject.toml): pip installs it into a fresh venv, without network, and it imports there.
  add_test(NAME python_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/python_package_test.sh
                                       ${Python_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/python_package_work
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_package PROPERTIES TIMEOUT 900)
endif()

# The paper's triangle test against CGAL's exact kernel.
add_executable(swz_triangle_tests collision/tri_tri_intersect_test.cpp)
target_include_directories(swz_triangle_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swz_triangle_tests PRIVATE swz CGAL::CGAL GTest::gtest GTest::gtest_main)
target_compile_options(swz_triangle_tests PRIVATE ${SWZ_WARNINGS})
gtest_discover_tests(swz_triangle_tests DISCOVERY_TIMEOUT 60)

# Our convex hull against CGAL's convex_hull_3: a test-only oracle (GPL-3.0+; docs/licences.md).
add_executable(swz_convex_hull_tests geometry/convex_hull_test.cpp)
target_include_directories(swz_convex_hull_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swz_convex_hull_tests PRIVATE swz CGAL::CGAL GTest::gtest GTest::gtest_main)
target_compile_definitions(swz_convex_hull_tests PRIVATE SWZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(swz_convex_hull_tests PRIVATE ${SWZ_WARNINGS})
gtest_discover_tests(swz_convex_hull_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# The clearance bounds against CGAL's exact distance of polytopes (Polytope_distance_d, Gmpzf), and
# the sigma_min bound against an exact (Gmpq) test of J^T J - b^2 I >= 0, the engineering margins
# (--clearance, --joint-margin) against the exact distance and the solved joint angles, and the
# singularity margin's measures against long double oracles (the knee's angle, a Jacobi SVD).
add_executable(swz_clearance_tests collision/clearance_oracle_test.cpp collision/gjk_direction_test.cpp
               collision/cell_separation_test.cpp margins/sigma_min_exact_test.cpp
               margins/margin_oracle_test.cpp margins/singularity_margin_test.cpp)
target_include_directories(swz_clearance_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swz_clearance_tests PRIVATE swz CGAL::CGAL GTest::gtest GTest::gtest_main)
# CGAL_QP_NO_ASSERTIONS: CGAL's QP solver (the oracle's Polytope_distance_d) does not re-check its basis
# inverse (B times B^-1 = I in Gmpzf, after every pivot) in a build without NDEBUG. In the Debug checked
# build swz's own code was 0.3 % of these tests' samples (perf, 2026-12-24), the QP solver's Gmpzf under
# ASan's allocator the rest; without that self-check the Debug tests take the user CPU of RelWithDebInfo.
# CGAL's other assertions, assert, Eigen's asserts and SWZ_ASSERT stay on (docs/reliability.md).
target_compile_definitions(swz_clearance_tests PRIVATE SWZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CGAL_QP_NO_ASSERTIONS)
target_compile_options(swz_clearance_tests PRIVATE ${SWZ_WARNINGS})
# GCC 12 warns inside CGAL's QP solver (Polytope_distance_d, Access_coordinates_begin_3) that a default
# iterator is used uninitialized when the sanitizers change the inlining: CGAL's code, not ours.
if(SWZ_SANITIZE)
  target_compile_options(swz_clearance_tests PRIVATE -Wno-uninitialized)
endif()
gtest_discover_tests(swz_clearance_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# The same tests with the triangle test and its predicates built for this CPU with fused multiply-add
# contraction (-march=native -ffp-contract=fast): the verdicts must not depend on compiler flags. One
# target with one set of flags (Eigen's alignment must agree across its translation units).
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-march=native -ffp-contract=fast" SWZ_HAS_MARCH_NATIVE)
if(SWZ_HAS_MARCH_NATIVE AND NOT SWZ_SANITIZE)
  add_executable(swz_triangle_tests_fma collision/tri_tri_intersect_test.cpp
                 ${PROJECT_SOURCE_DIR}/src/collision/tri_tri_intersect.cpp
                 ${PROJECT_SOURCE_DIR}/src/geometry/exact_predicates.cpp)
  target_include_directories(swz_triangle_tests_fma PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/include)
  target_compile_options(swz_triangle_tests_fma PRIVATE ${SWZ_WARNINGS} -march=native -ffp-contract=fast)
  target_link_libraries(swz_triangle_tests_fma PRIVATE Eigen3::Eigen CGAL::CGAL GTest::gtest GTest::gtest_main)
  gtest_discover_tests(swz_triangle_tests_fma TEST_PREFIX fma. DISCOVERY_TIMEOUT 60)
endif()

# Every shipped robot passes urdfdom's own checker.
find_program(CHECK_URDF check_urdf REQUIRED)
foreach(robot 3rrs_iztech 3rrs_iztech_mesh)
  add_test(NAME check_urdf.${robot} COMMAND ${CHECK_URDF} ${PROJECT_SOURCE_DIR}/robots/${robot}.urdf)
  set_tests_properties(check_urdf.${robot} PROPERTIES TIMEOUT 20)
endforeach()
add_test(NAME check_urdf.relabelled COMMAND ${CHECK_URDF} ${CMAKE_CURRENT_SOURCE_DIR}/data/3rrs_iztech_relabelled.urdf)
set_tests_properties(check_urdf.relabelled PROPERTIES TIMEOUT 20)

# The mesh robot and meshes/ are what tools/make_meshes.py makes from the box robot.
find_program(SWZ_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME meshes_up_to_date COMMAND ${SWZ_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/make_meshes.py --check)
set_tests_properties(meshes_up_to_date PROPERTIES TIMEOUT 60)
# Every source, header, script and CMake file starts with its licence's SPDX line (LICENSE).
add_test(NAME spdx_headers COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_spdx.sh)
set_tests_properties(spdx_headers PROPERTIES TIMEOUT 60)

# The command line, end to end: outputs, units, exit codes, nothing half-written on bad input.
swz_cli_test(cli cli/cli_test.sh 300)

# Meshes on the command line: every collision method agrees, swz pack, bad meshes refused.
swz_cli_test(mesh_cli cli/mesh_cli_test.sh 600)

# Another project finds the installed package and calls the engine (not in a sanitizer build, whose
# library needs the sanitizer runtime in the consumer too).
if(NOT SWZ_SANITIZE)
# With the Python module: the interpreter it is for and its folder under the prefix (python/CMakeLists.txt).
set(SWZ_PYTHON_TEST_ARGS "")
if(SWZ_WITH_PYTHON)
  set(SWZ_PYTHON_TEST_ARGS ${Python_EXECUTABLE} ${SWZ_PYTHON_INSTALL_DIR})
endif()
add_test(NAME cmake_export
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake_export/run.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/cmake_export_work ${SWZ_PYTHON_TEST_ARGS})
set_tests_properties(cmake_export PROPERTIES TIMEOUT 600)
# The API reference builds without a Doxygen warning (WARN_AS_ERROR in docs/Doxyfile.in).
if(DOXYGEN_FOUND)
  add_test(NAME doxygen COMMAND Doxygen::doxygen ${PROJECT_BINARY_DIR}/Doxyfile WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

# The Debian package (cpack -G DEB): unpacked into an empty root, its CLI, Python module, pkg-config file
# and CMake package work from there. Release only: a sanitizer build would package instrumented binaries.
add_test(NAME deb_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/deb_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/deb_package_work ${SWZ_PYTHON_TEST_ARGS})
set_tests_properties(deb_package PROPERTIES TIMEOUT 600 LABELS release_suite_only)
endif()

# The Fig. 5 plot from a small run (Debian's python3 with matplotlib, installed by tools/install-deps.sh).
swz_cli_test(plot_swz cli/plot_test.sh 120)
# The SWZ in 3-D: proven convex solids, the closed volume mesh, swz path against the solids.
swz_cli_test(volume cli/volume_test.sh 300)
# One run per results folder (issue 36): the earlier run's files removed, every reader checking the summary.
swz_cli_test(run_folder cli/run_folder_test.sh 300)
# docs/summary_json.md lists every field of summary.json, and only those.
swz_cli_test(summary_fields cli/summary_fields_test.sh 120)
# swz margins (the price of safety) at a coarse resolution, and its plot.
swz_cli_test(margins cli/margins_test.sh 180)

# swz sweep end to end: threads, mpirun -n 1 and -n 3 (when built with MPI), resume, invalid designs, bad specs.
if(SWZ_WITH_MPI)
  set(SWZ_SWEEP_TEST_MPI 1)
else()
  set(SWZ_SWEEP_TEST_MPI 0)
endif()
swz_cli_test(sweep cli/sweep_test.sh 900 ${SWZ_SWEEP_TEST_MPI})
# swz optimize end to end (pagmo2): single- and multi-objective, the best design rerun, threads and
# mpirun -n 1 / -n 2 identical, resume without recomputing.
if(SWZ_WITH_PAGMO)
  swz_cli_test(optimize cli/optimize_test.sh 600 ${SWZ_SWEEP_TEST_MPI})
  set_tests_properties(optimize PROPERTIES LABELS release_suite_only)  # its bad specs run in bad_input
endif()
# The docs' mpirun commands: README.md's runs as written (as root on CI), none asks for more ranks than cores.
swz_cli_test(mpi_docs cli/mpi_docs_test.sh 300 ${SWZ_SWEEP_TEST_MPI})
# Interrupt (SIGINT, SIGTERM, --stop-after-slices) and --resume: the same table as an uninterrupted run.
swz_cli_test(resume cli/resume_test.sh 900)
# Progress on stderr (--progress, --quiet, --verbose), results the same with or without it; Ctrl-C on swz
# boundary; the long-run guard refusing before its sample is done (issue 36).
swz_cli_test(progress cli/progress_test.sh 600 ${SWZ_SWEEP_TEST_MPI})
# One run per output folder (the lock): also under the sanitizers, so not release_suite_only.
swz_cli_test(output_lock cli/lock_test.sh 300)
# Writers that keep what is not theirs (issue 37): FIFOs, devices and links written into or through, a
# full standard output, a finished run kept until the new one completes, quoted CSV names, the resume
# command quoted. Uses mkfifo and mknod (the device case is skipped where mknod is refused).
swz_cli_test(output_targets cli/output_targets_test.sh 300)
# glTF scenes through the Khronos glTF Validator (Node.js; skipped when the machine has none).
swz_cli_test(gltf_validate cli/gltf_validate_test.sh 300)
set_tests_properties(gltf_validate PROPERTIES SKIP_RETURN_CODE 77)
# What three.js viewers show: urdf-loader, GLTFLoader and OBJLoader in headless Chromium (tools/check_viewers.js).
swz_cli_test(viewers cli/viewers_test.sh 300)
set_tests_properties(viewers PROPERTIES SKIP_RETURN_CODE 77)
# swz plan end to end: a path around the region's notch re-checked by swz path, seeds, exits 2 and 3, the
# trajectory files, and the animation in headless Chromium (tools/check_animation.js). Skipped without OMPL.
swz_cli_test(plan cli/plan_test.sh 300)
set_tests_properties(plan PROPERTIES SKIP_RETURN_CODE 77)

# Golden slice tables of coarse runs (box robot, mesh robot, a mixed working mode, rays, scan): a
# refactor must leave them byte-identical (tests/cli/golden_tables_test.sh --update after an intended change).
swz_cli_test(golden_tables cli/golden_tables_test.sh 300)

# The checked build (tests/checked_build.h: SWZ_SANITIZE or Debug): these scripts take a coarser grid there
# (SWZ_CHECKED_BUILD=1, tests/cli/cli_common.sh; docs/reliability.md, "The checked build's samples").
if(SWZ_SANITIZE OR CMAKE_BUILD_TYPE STREQUAL "Debug")
  set_tests_properties(progress margins PROPERTIES ENVIRONMENT "SWZ_CHECKED_BUILD=1")
endif()

# The sanitizer suite (README "Checked builds", .ci/run) leaves these out with -LE release_suite_only:
# long end-to-end runs of code that cli, bad_input and the fuzzers' seed corpora run under the sanitizers
# too; there about 10x slower (mesh_cli 440 s, resume 220 s, sweep 215 s, golden_tables 90 s), past the
# CI budget. The Release suite runs them.
set_tests_properties(mesh_cli golden_tables sweep resume PROPERTIES LABELS release_suite_only)

# Soak: 500 random designs, valid and broken, as URDF (+ STL) files, each through a coarse swz run: each
# computes or is refused in one line, none crashes, hangs or writes a partial file (about a minute).
add_test(NAME soak COMMAND ${SWZ_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/soak_test.py $<TARGET_FILE:swz_cli>
                           --designs 500)
set_tests_properties(soak PROPERTIES TIMEOUT 900 LABELS release_suite_only)
# The longest tests first (ctest -j2 runs in descending COST while a build has no CTestCostData.txt yet, as
# on CI's fresh clone): started late, python_package (about 190 s: it builds the module again), soak and
# the sweep/resume/progress runs would leave one core idle at the suite's end. Seconds of the Release suite.
foreach(long_test python_package:190 soak:95 sweep:40 resume:40 progress:35 run_folder:25)
  string(REPLACE ":" ";" long_test "${long_test}")
  list(GET long_test 0 long_name)
  list(GET long_test 1 long_cost)
  if(TEST ${long_name})
    set_tests_properties(${long_name} PROPERTIES COST ${long_cost})
  endif()
endforeach()

# The figures README.md and docs/*.md quote (<!-- fig:NAME --> markers), computed again by the code
# (tools/doc_figures.py; the paper's run three times and a few small ones, about half a minute). The
# figures of longer runs are checked by `tools/doc_figures.py --check --slow`, by hand before a release.
add_test(NAME doc_figures COMMAND ${SWZ_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/doc_figures.py --check
                                  --swz $<TARGET_FILE:swz_cli>)
set_tests_properties(doc_figures PROPERTIES TIMEOUT 600 LABELS release_suite_only)

# Every input path against bad input: exit 2, one line, nothing written; docs/bad_input.md is its table.
swz_cli_test(bad_input cli/bad_input_test.sh 600)

# The fuzz targets (tests/fuzz) built with a plain main that replays their seed corpora: the fuzzers keep
# compiling, and their seeds pass, in every build (the fuzzing itself is tools/run_fuzzers.sh).
foreach(target robot_loader csv_readers mesh_reader sweep_spec)
  add_executable(fuzz_${target}_replay fuzz/fuzz_${target}.cpp fuzz/replay_main.cpp)
  target_link_libraries(fuzz_${target}_replay PRIVATE swz swz_cli_io tinyxml2::tinyxml2)
  target_compile_options(fuzz_${target}_replay PRIVATE ${SWZ_WARNINGS})
  target_compile_definitions(fuzz_${target}_replay PRIVATE SWZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME fuzz_seeds.${target}
           COMMAND fuzz_${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
  set_tests_properties(fuzz_seeds.${target} PROPERTIES TIMEOUT 120 ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/lsan_suppressions.txt:print_suppressions=0")
endforeach()

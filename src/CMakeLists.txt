# SPDX-License-Identifier: BSD-3-Clause
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/swz/version.h @ONLY)

# The library, one folder per stage of the pipeline (docs/architecture.md; tools/check_stages.py):
# common -> geometry -> model -> io -> kinematics -> collision -> margins (the pose verdict) -> search ->
# results -> design -> study (swz_study, below) -> plan (swz_plan).
if(SWZ_SHARED)
  set(SWZ_LIBRARY_TYPE SHARED)
else()
  set(SWZ_LIBRARY_TYPE STATIC)
endif()
add_library(swz ${SWZ_LIBRARY_TYPE}
  geometry/convex_hull.cpp
  geometry/triangle_mesh.cpp
  io/units.cpp
  io/input_limits.cpp
  io/urdf_schema.cpp
  io/utf8_text.cpp
  io/mesh_face_count.cpp
  io/ros_package.cpp
  io/urdf_loader.cpp
  io/srdf_loader.cpp
  io/robot_loader.cpp
  io/mesh_reader.cpp
  io/isolated_read.cpp
  io/urdf_writer.cpp
  io/file_fingerprint.cpp
  model/robot_model.cpp
  model/robot_builder.cpp
  kinematics/kinematics.cpp
  kinematics/singularity.cpp
  kinematics/link_poses.cpp
  kinematics/joint_limits.cpp
  kinematics/motion_bounds.cpp
  kinematics/cell_kinematics.cpp
  kinematics/cell_enclosure.cpp
  kinematics/cell_body_poses.cpp
  kinematics/heave_bounds.cpp
  kinematics/pose_sampling.cpp
  collision/collision_pairs.cpp
  collision/convex_separation.cpp
  collision/cell_separation.cpp
  collision/gjk_direction.cpp
  collision/interference_checker.cpp
  collision/tri_tri_intersect.cpp
  collision/packing.cpp
  margins/sigma_min_bound.cpp
  margins/pose_margins.cpp
  search/slice_search.cpp
  search/ray_march.cpp
  search/search_boundary.cpp
  search/search_cover.cpp
  search/scaled_cells.cpp
  search/cell_pairs.cpp
  search/cell_proof.cpp
  search/heave_proofs.cpp
  search/search_rays.cpp
  search/search_scan.cpp
  common/thread_limits.cpp
  results/swz_run.cpp
  results/run_estimate.cpp
  results/convex_solids.cpp
  results/certified_shapes.cpp
  results/pose_report.cpp
  results/cylinders.cpp
  results/pose_margin_zone.cpp
  results/path_check.cpp
  results/results_folder.cpp
  results/safe_zone.cpp
  results/region_mesh.cpp
  results/region_shapes.cpp
  results/scene_export.cpp
  results/scene_writer.cpp
  results/gltf_extras.cpp
  design/design_variation.cpp
  design/design_evaluation.cpp
)
add_library(swz::swz ALIAS swz)
# Consumers of the installed package compile its headers as C++17 too.
target_compile_features(swz PUBLIC cxx_std_17)
target_include_directories(swz
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(swz PUBLIC Eigen3::Eigen Threads::Threads PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2 fcl assimp::assimp
                                  nlohmann_json::nlohmann_json)
# The exact predicates (CGAL's kernel, LGPL-3.0+: docs/licences.md) in an object library of their own: CGAL's
# compile flags (-frounding-math) reach only that file, its libraries (GMP, MPFR) the link. Nothing else of CGAL
# is in the library (its GPL packages, convex_hull_3 among them, are test oracles only).
add_library(swz_exact_predicates OBJECT geometry/exact_predicates.cpp)
target_include_directories(swz_exact_predicates PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swz_exact_predicates PRIVATE Eigen3::Eigen CGAL::CGAL)
target_compile_options(swz_exact_predicates PRIVATE ${SWZ_WARNINGS})
set_target_properties(swz_exact_predicates PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_sources(swz PRIVATE $<TARGET_OBJECTS:swz_exact_predicates>)
target_link_libraries(swz PRIVATE $<LINK_ONLY:CGAL::CGAL>)
target_compile_options(swz PRIVATE ${SWZ_WARNINGS})
set_target_properties(swz PROPERTIES POSITION_INDEPENDENT_CODE ON)
# SWZ_SHARED: libswz.so.0.1.0, soname libswz.so.0.1. While the major version is 0 a minor version may
# change the ABI (the CMake package's SameMinorVersion compatibility), so the soname carries both.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(SWZ_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(SWZ_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
set_target_properties(swz PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${SWZ_SOVERSION})

# The planner (swz plan, the Python module's plan): a stage after design (src/plan), in a library of its
# own so that OMPL (optional: SWZ_WITH_OMPL) reaches only it and its consumers, never swz's package.
add_library(swz_plan STATIC
  plan/path_planner.cpp
  plan/joint_trajectory.cpp
)
target_include_directories(swz_plan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swz_plan PUBLIC swz)
if(SWZ_WITH_OMPL)
  target_compile_definitions(swz_plan PRIVATE SWZ_WITH_OMPL)
  target_include_directories(swz_plan SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(swz_plan PRIVATE ${OMPL_LIBRARIES})
endif()
target_compile_options(swz_plan PRIVATE ${SWZ_WARNINGS})
set_target_properties(swz_plan PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into the Python module

# The design studies (swz sweep, swz optimize, the Python module's optimize and sweep): a stage after
# design (src/study), in a library of its own so that pagmo2 (optional: SWZ_WITH_PAGMO) reaches only it,
# never swz's package: the specs, the checksummed journal, the runner over threads (the CLI's MPI session
# plugs in as a RemoteWorkers), the tables, the output folder's files and lock, and the whole study
# (optimize_study.h, sweep_study.h).
add_library(swz_study STATIC
  study/checksum.cpp
  study/csv_fields.cpp
  study/shell_words.cpp
  study/output_target.cpp
  study/output_files.cpp
  study/output_lock.cpp
  study/folder_results.cpp
  study/margin_options.cpp
  study/sweep_spec.cpp
  study/sweep_records.cpp
  study/study_journal.cpp
  study/sweep_journal.cpp
  study/sweep_runner.cpp
  study/optimize_spec.cpp
  study/optimize_tables.cpp
  study/optimize_study.cpp
  study/sweep_study.cpp
)
target_include_directories(swz_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swz_study PUBLIC swz nlohmann_json::nlohmann_json)
# pagmo2 only in the optimiser, only in one file: study/optimizer.cpp (optimizer_none.cpp without it).
if(SWZ_WITH_PAGMO)
  target_sources(swz_study PRIVATE study/optimizer.cpp)
  target_link_libraries(swz_study PRIVATE Pagmo::pagmo)
else()
  target_sources(swz_study PRIVATE study/optimizer_none.cpp)
endif()
target_compile_options(swz_study PRIVATE ${SWZ_WARNINGS})
set_target_properties(swz_study PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into the Python module

# The command line's file readers and pose report, in a library of their own so that the fuzzers
# (tests/fuzz/) and the tests link them.
add_library(swz_cli_io STATIC
  cli/io/data_folders.cpp
  cli/io/csv_readers.cpp
  cli/io/run_folder.cpp
  cli/io/progress.cpp
  cli/io/solids_json.cpp
  cli/run/run_state.cpp
)
target_include_directories(swz_cli_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swz_cli_io PUBLIC swz swz_study nlohmann_json::nlohmann_json PRIVATE CLI11::CLI11)
target_compile_options(swz_cli_io PRIVATE ${SWZ_WARNINGS})
set_target_properties(swz_cli_io PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into the Python module
# The last data folder searched for the default robot: this source tree (cli/io/data_folders.h).
set_source_files_properties(cli/io/data_folders.cpp PROPERTIES COMPILE_DEFINITIONS SWZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(swz_cli
  cli/main.cpp
  cli/io/command_line.cpp
  cli/io/margin_flags.cpp
  cli/verbosity_flags.cpp
  cli/io/robot_input.cpp
  cli/io/stop_signals.cpp
  cli/run/cmd_boundary.cpp
  cli/run/cmd_run.cpp
  cli/run/cmd_margins.cpp
  cli/run/long_run_guard.cpp
  cli/run/run_arguments.cpp
  cli/run/run_checkpoint.cpp
  cli/run/run_outputs.cpp
  cli/run/run_resume.cpp
  cli/sweep/cmd_sweep.cpp
  cli/sweep/study_options.cpp
  cli/inspect/cmd_pose.cpp
  cli/inspect/cmd_path.cpp
  cli/inspect/cmd_compare.cpp
  cli/inspect/cmd_collision_list.cpp
  cli/inspect/cmd_pack.cpp
  cli/inspect/cmd_design.cpp
  cli/inspect/cmd_plan.cpp
  cli/optimize/cmd_optimize.cpp
)
# MPI only in the command line, only in sweep/sweep_mpi.cpp (sweep_mpi_none.cpp without MPI): the session of
# swz sweep and swz optimize.
if(SWZ_WITH_MPI)
  target_sources(swz_cli PRIVATE cli/sweep/sweep_mpi.cpp)
  target_link_libraries(swz_cli PRIVATE MPI::MPI_CXX)
else()
  target_sources(swz_cli PRIVATE cli/sweep/sweep_mpi_none.cpp)
endif()
set_target_properties(swz_cli PROPERTIES OUTPUT_NAME swz)
# The git revision of the sources (swz --version, summary.json), refreshed at every build.
add_custom_target(swz_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/swz/git_revision.h -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/swz/git_revision.h
  COMMENT "swz: git revision")
add_dependencies(swz_cli swz_git_revision)
target_include_directories(swz_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swz_cli PRIVATE swz swz_plan swz_study swz_cli_io CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(swz_cli PRIVATE ${SWZ_WARNINGS})

install(TARGETS swz EXPORT swzTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
if(SWZ_SHARED)  # the installed swz finds the installed libswz.so under any prefix
  file(RELATIVE_PATH SWZ_BIN_TO_LIB /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR})
  set_target_properties(swz_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${SWZ_BIN_TO_LIB}")
endif()
install(TARGETS swz_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/swz ${CMAKE_CURRENT_BINARY_DIR}/generated/swz
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

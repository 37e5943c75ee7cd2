configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/swz/version.h @ONLY)

add_library(swz
  robot_model.cpp
  robot_builder.cpp
  design_variation.cpp
  design_evaluation.cpp
  urdf_loader.cpp
  srdf_loader.cpp
  kinematics.cpp
  singularity.cpp
  link_poses.cpp
  slice_search.cpp
  swz_run.cpp
  run_estimate.cpp
  units.cpp
  cylinders.cpp
  path_check.cpp
  scene_export.cpp
  triangle_mesh.cpp
  packing.cpp
  collision_pairs.cpp
  pose_sampling.cpp
  joint_limits.cpp
  motion_bounds.cpp
  collision/interference_checker.cpp
  collision/tri_tri_intersect.cpp
)
add_library(swz::swz ALIAS swz)
target_include_directories(swz
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(swz PUBLIC Eigen3::Eigen Threads::Threads PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2 fcl assimp::assimp)
target_compile_options(swz PRIVATE ${SWZ_WARNINGS})
set_target_properties(swz PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The command line's file readers, in a library of their own so that the fuzzers (tests/fuzz/) link them.
add_library(swz_cli_io STATIC
  cli/csv_readers.cpp
  cli/run_state.cpp
)
target_include_directories(swz_cli_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swz_cli_io PUBLIC swz PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(swz_cli_io PRIVATE ${SWZ_WARNINGS})

add_executable(swz_cli
  cli/main.cpp
  cli/cmd_run.cpp
  cli/cmd_pose.cpp
  cli/output_files.cpp
  cli/pose_json.cpp
  cli/cmd_collision_list.cpp
  cli/cmd_compare.cpp
  cli/cmd_path.cpp
  cli/cmd_pack.cpp
  cli/cmd_sweep.cpp
  cli/sweep_spec.cpp
  cli/sweep_records.cpp
  cli/sweep_journal.cpp
  cli/sweep_runner.cpp
  cli/run_arguments.cpp
  cli/run_checkpoint.cpp
  cli/run_resume.cpp
  cli/stop_signals.cpp
)
# MPI only in the command line, only in one file: sweep_mpi.cpp (sweep_mpi_none.cpp without MPI).
if(SWZ_WITH_MPI)
  target_sources(swz_cli PRIVATE cli/sweep_mpi.cpp)
  target_link_libraries(swz_cli PRIVATE MPI::MPI_CXX)
else()
  target_sources(swz_cli PRIVATE cli/sweep_mpi_none.cpp)
endif()
set_target_properties(swz_cli PROPERTIES OUTPUT_NAME swz)
target_include_directories(swz_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swz_cli PRIVATE swz swz_cli_io CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(swz_cli PRIVATE ${SWZ_WARNINGS})

install(TARGETS swz EXPORT swzTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS swz_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/swz ${CMAKE_CURRENT_BINARY_DIR}/generated/swz
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

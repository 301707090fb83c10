# The serial DEM engine: no MPI, no HDF5.

# version/build_info.cpp: the project's version, the git revision (looked up at every build,
# rewritten only when it changes) and the versions of the libraries the binaries are built with.
string(REGEX REPLACE ",.*" "" jam_mpi_library "${MPI_CXX_LIBRARY_VERSION_STRING}")
add_custom_target(jam_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/version/build_info.cpp.in
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/version/build_info.cpp
          -DPROJECT_VERSION=${PROJECT_VERSION} -DHDF5_VERSION=${HDF5_VERSION}
          -DJAM_MPI_LIBRARY=${jam_mpi_library} -DMPI_CXX_VERSION=${MPI_CXX_VERSION}
          -DCMAKE_CXX_COMPILER_ID=${CMAKE_CXX_COMPILER_ID}
          -DCMAKE_CXX_COMPILER_VERSION=${CMAKE_CXX_COMPILER_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/version/build_info.cpp
  VERBATIM)
add_library(jam_core
  material/material.cpp
  particles/particles.cpp
  cell/periodic_cell.cpp
  neighbor/cell_list.cpp
  neighbor/coincident_grains.cpp
  neighbor/neighbor_list.cpp
  contact/force_loop.cpp
  integrate/leapfrog.cpp
  integrate/time_step.cpp
  integrate/packing_time_step.cpp
  observe/stress_invariants.cpp
  observe/coordination.cpp
  observe/fabric.cpp
  io/state.cpp
  io/field_file.cpp
  io/state_file.cpp
  io/packing_file.cpp
  health/health_monitor.cpp
  numeric/least_squares_line.cpp
  system/simulation.cpp
  protocol/row.cpp
  protocol/stages.cpp
  protocol/steadiness.cpp
  protocol/stage_outcome.cpp
  protocol/stage_context.cpp
  protocol/instant_controllers.cpp
  protocol/relax_controller.cpp
  protocol/isotropic_controller.cpp
  protocol/shear_controller.cpp
  protocol/job_runner.cpp
  protocol/job_state_file.cpp
  io/lammps_data_file.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version/build_info.cpp
)
add_library(jam::core ALIAS jam_core)
add_dependencies(jam_core jam_build_info)
target_include_directories(jam_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:include/jamcampaign>)
# Installed as jam::core (cmake/install.cmake). A module that includes the headers must see
# Eigen's types as the library does: with AVX their alignment, and so the layout of every type
# holding one, differs (without the same flag the installed engine crashes in a consumer).
set_target_properties(jam_core PROPERTIES EXPORT_NAME core)
if(JAM_NATIVE)
  target_compile_options(jam_core INTERFACE $<INSTALL_INTERFACE:-march=native>)
elseif(JAM_AVX2)
  target_compile_options(jam_core INTERFACE $<INSTALL_INTERFACE:-mavx2>)
endif()
target_link_libraries(jam_core PUBLIC Eigen3::Eigen)

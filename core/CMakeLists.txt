# The serial DEM engine: no MPI, no HDF5.
add_library(jam_core
  material/material.cpp
  particles/particles.cpp
  cell/periodic_cell.cpp
  neighbor/cell_list.cpp
  neighbor/neighbor_list.cpp
  contact/force_loop.cpp
  integrate/leapfrog.cpp
  integrate/time_step.cpp
  integrate/packing_time_step.cpp
  observe/stress_invariants.cpp
  observe/coordination.cpp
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
)
add_library(jam::core ALIAS jam_core)
target_include_directories(jam_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jam_core PUBLIC Eigen3::Eigen)

# Jobs from JSON (no MPI): the parser, content hashes and the single-job front end.
# run/interrupts.cpp (signals to a stop request, no MPI), run/step_slice.cpp (steps between
# looks at the clock) and run/test_freeze.cpp (the tests' stop at an event) serve jamjob as well
# as the campaign.
jam_library(job
  SOURCES
  job/json_fields.cpp
  job/job_json.cpp
  job/json_file.cpp
  job/starting_specimen.cpp
  plan/content_hash.cpp
  plan/job_role.cpp
  run/interrupts.cpp
  run/step_slice.cpp
  run/test_freeze.cpp
  LINKS jam::core nlohmann_json::nlohmann_json)

add_executable(jamjob job/jamjob.cpp)
target_link_libraries(jamjob PRIVATE jam::job jam::cli)

# The campaign engine: plan (expansion, hashes, cost), store (HDF5 through the MPI-IO driver),
# run (job execution with checkpoints, scheduling, the MPI master and workers).
find_package(Threads REQUIRED)
jam_library(campaign
  SOURCES
  plan/campaign_plan.cpp
  plan/cost_estimate.cpp
  plan/plan_summary.cpp
  plan/cost_calibration.cpp
  plan/systematic_errors.cpp
  store/hdf5_handle.cpp
  store/hdf5_fields.cpp
  store/h5md_particles.cpp
  store/row_datasets.cpp
  store/store_layout.cpp
  store/store_identity.cpp
  store/store.cpp
  store/store_reader.cpp
  run/atomic_file.cpp
  run/job_files.cpp
  run/live_job.cpp
  run/set_aside.cpp
  run/store_lock.cpp
  run/store_path.cpp
  run/job_execution.cpp
  run/startup_check.cpp
  run/scheduler.cpp
  run/schedule_forecast.cpp
  run/status_report.cpp
  run/progress.cpp
  run/local_worker.cpp
  run/worker_ranks.cpp
  run/master.cpp
  run/campaign_run.cpp
  LINKS jam::job MPI::MPI_CXX HDF5::HDF5 Threads::Threads)

add_executable(jamcampaign jamcampaign.cpp)
target_link_libraries(jamcampaign PRIVATE jam::campaign jam::cli)

# mpirun with jamcampaign's exit statuses on SIGINT and SIGTERM (see the script).
configure_file(jamcampaign-mpirun ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/jamcampaign-mpirun COPYONLY)

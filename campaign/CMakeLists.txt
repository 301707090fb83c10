# Jobs from JSON (no MPI): the parser, content hashes and the single-job front end.
add_library(jam_job job/json_fields.cpp job/job_json.cpp job/json_file.cpp plan/content_hash.cpp plan/job_role.cpp)
add_library(jam::job ALIAS jam_job)
target_include_directories(jam_job PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jam_job PUBLIC jam::core nlohmann_json::nlohmann_json)

add_executable(jamjob job/jamjob.cpp)
target_link_libraries(jamjob PRIVATE jam::job CLI11::CLI11)

# The campaign engine: plan (expansion, hashes, cost), store (HDF5 through the MPI-IO driver),
# run (job execution with checkpoints, scheduling, the MPI master and workers).
add_library(jam_campaign
  plan/campaign_plan.cpp
  plan/cost_estimate.cpp
  plan/plan_summary.cpp
  store/hdf5_handle.cpp
  store/hdf5_fields.cpp
  store/row_datasets.cpp
  store/store_layout.cpp
  store/store_identity.cpp
  store/store.cpp
  store/store_reader.cpp
  run/job_files.cpp
  run/set_aside.cpp
  run/store_lock.cpp
  run/store_path.cpp
  run/interrupts.cpp
  run/job_execution.cpp
  run/scheduler.cpp
  run/campaign_run.cpp)
add_library(jam::campaign ALIAS jam_campaign)
target_include_directories(jam_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jam_campaign PUBLIC jam::job MPI::MPI_CXX HDF5::HDF5)

add_executable(jamcampaign jamcampaign.cpp)
target_link_libraries(jamcampaign PRIVATE jam::campaign CLI11::CLI11)

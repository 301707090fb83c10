# Jobs from JSON (no MPI): the parser and the single-job front end.
add_library(jam_job job/job_json.cpp)
add_library(jam::job ALIAS jam_job)
target_include_directories(jam_job PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jam_job PUBLIC jam::core nlohmann_json::nlohmann_json)

add_executable(jamjob job/jamjob.cpp)
target_link_libraries(jamjob PRIVATE jam::job CLI11::CLI11)

# The MPI master-worker and the HDF5 store (the campaign engine) will be built here on top of
# this target, which carries the MPI and parallel-HDF5 usage requirements found at the top level.
add_library(jam_parallel_io INTERFACE)
target_link_libraries(jam_parallel_io INTERFACE MPI::MPI_CXX HDF5::HDF5)

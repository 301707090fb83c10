include(GoogleTest)
# common/: what tests of every folder share.
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(core)
add_subdirectory(campaign)
add_subdirectory(analysis)
add_subdirectory(campaigns)
add_subdirectory(cmake)
add_subdirectory(slurm)

# The MPI master-worker and the HDF5 store (issue 4) will be built here; this target carries the
# MPI and parallel-HDF5 usage requirements they will need, found at the top level.
add_library(jam_parallel_io INTERFACE)
target_link_libraries(jam_parallel_io INTERFACE MPI::MPI_CXX HDF5::HDF5)

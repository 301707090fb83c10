cmake_minimum_required(VERSION 3.25)
project(jamcampaign VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the benchmarks and campaigns are only meaningful optimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(JAM_AVX2 "Use AVX2 for the four-lane pair loop (any x86-64 since 2013; same numbers)" ON)
option(JAM_NATIVE "Optimise for this machine's processor (-march=native)" OFF)
option(JAM_WERROR "Treat compiler warnings as errors" ON)
option(JAM_BUILD_TESTS "Build the GoogleTest suite" ON)

# -fno-math-errno lets sqrt compile to one instruction; it changes no result.
# Floating-point contraction into FMA changes the last bits of every force: keep it off so that
# the same source gives the same numbers whatever the target flags (SPEC: bit-for-bit campaigns).
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                    -ffp-contract=off -fno-math-errno)
if(JAM_WERROR)
  add_compile_options(-Werror)
endif()
# -Wno-psabi: GCC notes that passing 32-byte vectors changes the ABI without AVX; all such
# functions are inline and internal.
add_compile_options(-Wno-psabi)
if(JAM_AVX2 AND NOT JAM_NATIVE)
  add_compile_options(-mavx2)
endif()
if(JAM_NATIVE)
  # GCC 12 warns inside its own AVX-512 headers when Eigen uses them.
  add_compile_options(-march=native -Wno-maybe-uninitialized)
endif()
string(REPLACE "-O2" "-O3" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
set(MPI_DETERMINE_LIBRARY_VERSION TRUE)  # the library named by --version
find_package(MPI REQUIRED COMPONENTS CXX)
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "jamcampaign needs a parallel HDF5 (Debian: libhdf5-openmpi-dev); found a serial one at ${HDF5_INCLUDE_DIRS}")
endif()

include(cmake/jam_library.cmake)
add_subdirectory(cli)
add_subdirectory(core)
add_subdirectory(campaign)
add_subdirectory(analysis)
add_subdirectory(bench)
include(cmake/install.cmake)

if(JAM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

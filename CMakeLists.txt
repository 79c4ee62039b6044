cmake_minimum_required(VERSION 3.25)
# C is enabled because HDF5's and MPI's CMake components need it.
project(rubdyn VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Tests and benchmarks are built when rubdyn is the top-level project, not when another project
# adds it with add_subdirectory or FetchContent.
option(RUBDYN_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(RUBDYN_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(RUBDYN_WITH_MPI "Build the rubdyn program with MPI (rubdyn sweep under mpirun)" ON)
option(RUBDYN_WITH_HDF5 "Write HDF5 result files (transient.h5, results.h5)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Spectra REQUIRED CONFIG)
find_package(tomlplusplus REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED CONFIG)
if(RUBDYN_WITH_HDF5)
  find_package(HDF5 REQUIRED COMPONENTS C)
endif()
find_package(Threads REQUIRED)

add_library(rubdyn_warnings INTERFACE)
target_compile_options(rubdyn_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_subdirectory(src)
add_subdirectory(apps/rubdyn)

if(RUBDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RUBDYN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

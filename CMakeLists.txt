cmake_minimum_required(VERSION 3.25)
# C is enabled because HDF5's and MPI's CMake components need it.
project(rubdyn VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Tests, benchmarks and examples are built when rubdyn is the top-level project, not when another
# project adds it with add_subdirectory or FetchContent.
option(RUBDYN_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(RUBDYN_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(RUBDYN_BUILD_EXAMPLES "Build the example programs of examples/cpp" ${PROJECT_IS_TOP_LEVEL})
option(RUBDYN_WITH_MPI "Build the rubdyn program with MPI (rubdyn sweep under mpirun)" ON)
option(RUBDYN_WITH_HDF5 "Write HDF5 result files (transient.h5, results.h5)" ON)
# Opt-in: code for this machine's processor only (AVX-512 where it has it). The default build
# runs on any x86-64; a native one is faster per time step (bench/, docs/theory.md §5.4) and
# must not be copied to another machine.
option(RUBDYN_NATIVE "Compile for this machine's processor (-march=native)" OFF)
if(RUBDYN_NATIVE)
  add_compile_options(-march=native)
  # GCC 12 warns of an uninitialised variable inside its own avx512fintrin.h when Eigen uses
  # AVX-512 (a false report in the compiler's header, not in our code).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# The Python module: on when pybind11 and the interpreter's headers are found. Debian's
# /usr/bin/python3 is preferred to another python3 on the PATH (its numpy and matplotlib are the
# ones the install script provides).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python_FOUND AND pybind11_FOUND)
  set(_rubdyn_python_default ON)
else()
  set(_rubdyn_python_default OFF)
endif()
option(RUBDYN_WITH_PYTHON "Build the Python module (pybind11)" ${_rubdyn_python_default})
if(RUBDYN_WITH_PYTHON AND NOT (Python_FOUND AND pybind11_FOUND))
  message(FATAL_ERROR "RUBDYN_WITH_PYTHON needs Python 3 with its headers and pybind11 "
                      "(Debian: python3-dev pybind11-dev)")
endif()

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

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The exported libraries take the flags directly (an exported target cannot link a build-only
# one); everything else links rubdyn_warnings.
set(RUBDYN_WARNING_FLAGS -Wall -Wextra -Wpedantic)
add_library(rubdyn_warnings INTERFACE)
target_compile_options(rubdyn_warnings INTERFACE ${RUBDYN_WARNING_FLAGS})

# rubdyn/version.hpp (RUBDYN_VERSION_*, rubdyn::version()) from the project's version.
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/rubdyn/version.hpp @ONLY)

if(RUBDYN_BUILD_TESTS)
  enable_testing()  # before python/, which adds its own tests
endif()
add_subdirectory(src)
add_subdirectory(apps/rubdyn)
if(RUBDYN_WITH_PYTHON)
  # The module is a shared object: the static libraries it links must be position independent.
  set_target_properties(rubdyn rubdyn_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_subdirectory(python)
endif()

# The installable package: find_package(rubdyn 0.2 CONFIG) gives rubdyn::rubdyn, rubdyn::io and
# rubdyn::cli, from an install prefix (cmake --install) or from this build tree (rubdyn_DIR set to
# the build folder). The validation library and its headers stay out of it.
install(TARGETS rubdyn rubdyn_io rubdyn_cli EXPORT rubdynTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/rubdyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp"
  PATTERN "validation" EXCLUDE)
install(FILES ${PROJECT_BINARY_DIR}/include/rubdyn/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rubdyn)

set(RUBDYN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rubdyn)
get_target_property(_rubdyn_type rubdyn TYPE)
if(_rubdyn_type STREQUAL "STATIC_LIBRARY")
  set(RUBDYN_STATIC_LIBRARIES ON)
else()
  set(RUBDYN_STATIC_LIBRARIES OFF)
endif()
# One config file serves both trees: it only includes rubdynTargets.cmake beside itself.
configure_package_config_file(cmake/rubdynConfig.cmake.in ${PROJECT_BINARY_DIR}/rubdynConfig.cmake
  INSTALL_DESTINATION ${RUBDYN_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rubdynConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)  # 0.x: a minor release may change the API
install(EXPORT rubdynTargets NAMESPACE rubdyn:: DESTINATION ${RUBDYN_CMAKE_DIR})
install(FILES ${PROJECT_BINARY_DIR}/rubdynConfig.cmake ${PROJECT_BINARY_DIR}/rubdynConfigVersion.cmake
  DESTINATION ${RUBDYN_CMAKE_DIR})
export(EXPORT rubdynTargets NAMESPACE rubdyn:: FILE ${PROJECT_BINARY_DIR}/rubdynTargets.cmake)

if(RUBDYN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(RUBDYN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(RUBDYN_BUILD_EXAMPLES)
  add_subdirectory(examples/cpp)
endif()

find_package(GTest REQUIRED)
include(GoogleTest)

set(RUBDYN_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(RUBDYN_EXAMPLES_DIR ${PROJECT_SOURCE_DIR}/examples)

add_library(rubdyn_test_support STATIC support/reference_case.cpp support/test_models.cpp
  support/test_systems.cpp support/tangent_check.cpp)
target_include_directories(rubdyn_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rubdyn_test_support PUBLIC rubdyn::rubdyn rubdyn::io rubdyn::validation
  nlohmann_json::nlohmann_json fmt::fmt
  GTest::gtest PRIVATE rubdyn_warnings)
target_compile_definitions(rubdyn_test_support PUBLIC
  RUBDYN_TEST_DATA_DIR="${RUBDYN_TEST_DATA_DIR}"
  RUBDYN_EXAMPLES_DIR="${RUBDYN_EXAMPLES_DIR}" RUBDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One executable per folder keeps link times short; each test is registered with CTest.
function(rubdyn_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rubdyn_test_support rubdyn::rubdyn GTest::gtest_main
    rubdyn_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)  # io/detail
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

file(GLOB UNIT_TESTS CONFIGURE_DEPENDS unit/*.cpp)
file(GLOB VERIFICATION_TESTS CONFIGURE_DEPENDS verification/*.cpp)
rubdyn_test_suite(rubdyn_unit_tests ${UNIT_TESTS})
target_link_libraries(rubdyn_unit_tests PRIVATE tomlplusplus::tomlplusplus)  # input_docs_test
if(RUBDYN_WITH_HDF5)
  target_link_libraries(rubdyn_unit_tests PRIVATE hdf5::hdf5)  # hdf5_writer_test reads back
else()
  set_source_files_properties(unit/hdf5_writer_test.cpp PROPERTIES HEADER_FILE_ONLY ON)
endif()
rubdyn_test_suite(rubdyn_verification_tests ${VERIFICATION_TESTS})

add_executable(rubdyn_cli_tests cli/cli_test.cpp cli/run_test.cpp cli/sweep_test.cpp
  cli/stability_test.cpp cli/validate_test.cpp cli/outputs_test.cpp)
target_link_libraries(rubdyn_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json
  rubdyn_warnings)
target_compile_definitions(rubdyn_cli_tests PRIVATE RUBDYN_CLI="$<TARGET_FILE:rubdyn_cli>"
  RUBDYN_EXAMPLES_DIR="${RUBDYN_EXAMPLES_DIR}" RUBDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RUBDYN_TEST_DATA_DIR="${RUBDYN_TEST_DATA_DIR}"
  RUBDYN_PROJECT_VERSION="${PROJECT_VERSION}")
# The sweep's MPI test runs `mpiexec -n 2 rubdyn sweep …` (skipped if CMake found no mpiexec, or
# the program is built without MPI).
if(RUBDYN_WITH_MPI AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(rubdyn_cli_tests PRIVATE RUBDYN_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(rubdyn_cli_tests rubdyn_cli)
gtest_discover_tests(rubdyn_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Paper reproductions: the paper's claims checked on numbers the committed studies produce.
file(GLOB VALIDATION_TESTS CONFIGURE_DEPENDS validation/*.cpp)
rubdyn_test_suite(rubdyn_validation_tests ${VALIDATION_TESTS})

# The installable package used from outside, by its own small project (tests/package): installed
# into a prefix under this build folder (cmake --install), and from the build tree's export.
foreach(mode install build)
  add_test(NAME Package.${mode} COMMAND ${CMAKE_COMMAND}
    -DMODE=${mode} -DRUBDYN_BUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package
    -DEXAMPLES=${RUBDYN_EXAMPLES_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package-${mode}
    "-DGENERATOR=${CMAKE_GENERATOR}" -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DCXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.cmake)
  set_tests_properties(Package.${mode} PROPERTIES LABELS package TIMEOUT 300)
endforeach()

# Fuzzing of the readers (libFuzzer; a clang build of its own when this compiler has none).
add_subdirectory(fuzz)

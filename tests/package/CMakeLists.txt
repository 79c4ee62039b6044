# A project outside the rubdyn build that uses the rubdyn package as a user's project would.
# tests/package/package_test.cmake configures it against an install prefix (CMAKE_PREFIX_PATH)
# or against rubdyn's build tree (rubdyn_DIR), builds it and runs it.
cmake_minimum_required(VERSION 3.25)
project(rubdyn_package_test LANGUAGES CXX)

find_package(rubdyn 0.2 CONFIG REQUIRED)
message(STATUS "found rubdyn ${rubdyn_VERSION} in ${rubdyn_DIR}")

# rubdyn::rubdyn brings C++20, its include folder and Eigen; rubdyn::io the TOML readers.
add_executable(package_test package_test.cpp)
target_link_libraries(package_test PRIVATE rubdyn::rubdyn rubdyn::io)
target_compile_options(package_test PRIVATE -Wall -Wextra -Wpedantic)

# The program of the package, for the test script to run.
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/rubdyn_cli.txt CONTENT "$<TARGET_FILE:rubdyn::cli>")

find_package(benchmark REQUIRED CONFIG)
add_executable(rubdyn_bench_modal modal_bench.cpp)
target_link_libraries(rubdyn_bench_modal PRIVATE rubdyn::rubdyn rubdyn::io benchmark::benchmark
  rubdyn_warnings)
target_compile_definitions(rubdyn_bench_modal PRIVATE RUBDYN_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

add_executable(rubdyn_bench_transient transient_bench.cpp)
target_link_libraries(rubdyn_bench_transient PRIVATE rubdyn::rubdyn rubdyn::io rubdyn::validation
  benchmark::benchmark rubdyn_warnings)
target_compile_definitions(rubdyn_bench_transient PRIVATE RUBDYN_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

add_executable(rubdyn_bench_interaction interaction_bench.cpp)
target_link_libraries(rubdyn_bench_interaction PRIVATE rubdyn::rubdyn rubdyn::io benchmark::benchmark
  rubdyn_warnings)
target_compile_definitions(rubdyn_bench_interaction PRIVATE RUBDYN_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# Runs the rubdyn program itself: the sweep's cost includes reading, journal, tables, picture.
add_executable(rubdyn_bench_sweep sweep_bench.cpp)
target_link_libraries(rubdyn_bench_sweep PRIVATE benchmark::benchmark rubdyn_warnings)
target_compile_definitions(rubdyn_bench_sweep PRIVATE RUBDYN_CLI="$<TARGET_FILE:rubdyn_cli>"
  RUBDYN_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(rubdyn_bench_sweep rubdyn_cli)
if(RUBDYN_WITH_MPI AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(rubdyn_bench_sweep PRIVATE RUBDYN_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

# The C++ side of the Python-overhead benchmark (bench/python_overhead.py).
add_executable(rubdyn_bench_run_study run_study_timer.cpp)
target_link_libraries(rubdyn_bench_run_study PRIVATE rubdyn::rubdyn rubdyn::io rubdyn_warnings)

# The system model: a NASTRAN deck's import and the modes of a rotor in its casing.
add_executable(rubdyn_bench_system system_bench.cpp)
target_link_libraries(rubdyn_bench_system PRIVATE rubdyn::rubdyn rubdyn::io benchmark::benchmark
  fmt::fmt rubdyn_warnings)

# The whole `rubdyn run` command of the README's blade-out, as a process.
add_executable(rubdyn_bench_cli cli_bench.cpp)
target_link_libraries(rubdyn_bench_cli PRIVATE benchmark::benchmark rubdyn_warnings)
target_compile_definitions(rubdyn_bench_cli PRIVATE RUBDYN_CLI="$<TARGET_FILE:rubdyn_cli>"
  RUBDYN_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(rubdyn_bench_cli rubdyn_cli)

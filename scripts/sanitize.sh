#!/usr/bin/env bash
# Builds the whole project with AddressSanitizer and UndefinedBehaviorSanitizer (g++, -O2, with
# assertions) in its own build folder and runs the whole test suite there with CTest. Any
# sanitizer report fails the test it happens in.
#
#   bash scripts/sanitize.sh [BUILD_DIR]          # default build-asan/
#
# The fuzz harnesses have their own script (scripts/fuzz.sh, also sanitized), so the CTest test
# that would run them is left out here. The package tests configure projects of their own: they
# get the sanitizer flags through CXXFLAGS/LDFLAGS.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-$root/build-asan}"
jobs="${RUBDYN_SANITIZE_JOBS:-2}"
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
export CXXFLAGS="$flags" CFLAGS="$flags" LDFLAGS="-fsanitize=address,undefined"
cmake -S "$root" -B "$build_dir" -G Ninja "${launcher[@]}" -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O2 -g" -DCMAKE_C_FLAGS_DEBUG="-O2 -g" \
  -DRUBDYN_WITH_PYTHON=OFF -DRUBDYN_FUZZ_IN_CTEST=OFF >/dev/null
cmake --build "$build_dir" -j "$jobs"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# The sweep under mpirun runs with every check but the leak check: Open MPI leaves allocations of
# plugins it has already unloaded at exit, which LeakSanitizer reports from unknown modules and
# no suppression can name. Every other test runs with the leak check.
mpi_tests='TwoMpiRanks'
status=0
ctest --test-dir "$build_dir" -j "$jobs" --output-on-failure -E "$mpi_tests" || status=$?
ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" \
  ctest --test-dir "$build_dir" --output-on-failure -R "$mpi_tests" || status=$?
exit "$status"

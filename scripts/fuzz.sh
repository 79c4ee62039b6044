#!/usr/bin/env bash
# Fuzzes the model, study and sweep readers and the NASTRAN importer with libFuzzer: configures a clang build with
# AddressSanitizer, UndefinedBehaviorSanitizer and assertions on (toml++'s included), builds the
# harnesses of tests/fuzz/ and runs each for SECONDS from the committed seed corpus.
#
#   bash scripts/fuzz.sh [SECONDS [BUILD_DIR]]     # defaults: 300 s each, build-fuzz/
#
# A crash, a sanitizer report, a hang (10 s) or an exception other than a reader's InputError or
# ModelError fails the run; the input is kept in BUILD_DIR/tests/fuzz/artifacts/. New inputs are
# kept in BUILD_DIR/tests/fuzz/corpus-<reader>/ and reused by the next run. CTest runs this with
# 20 s per harness when the main build's compiler has no libFuzzer (g++).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-300}"
build_dir="${2:-$root/build-fuzz}"
jobs="${RUBDYN_FUZZ_JOBS:-2}"

cxx="$(command -v clang++ || command -v clang++-14 || true)"
cc="$(command -v clang || command -v clang-14 || true)"
if [[ -z "$cxx" || -z "$cc" ]]; then
  echo "fuzz.sh: clang is not installed (scripts/install-deps.sh installs it)" >&2
  exit 1
fi
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

# Debug at -O0 for the numerical core, which keeps the build short; tests/fuzz/CMakeLists.txt
# builds the io library, toml++ and the harnesses at -O1 with assertions, coverage for libFuzzer,
# AddressSanitizer and UndefinedBehaviorSanitizer.
cmake -S "$root" -B "$build_dir" -G Ninja "${launcher[@]}" \
  -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O0" -DCMAKE_C_FLAGS_DEBUG="-O0" -DRUBDYN_FUZZ=ON \
  -DRUBDYN_BUILD_TESTS=ON -DRUBDYN_BUILD_BENCHMARKS=OFF -DRUBDYN_BUILD_EXAMPLES=OFF \
  -DRUBDYN_WITH_MPI=OFF -DRUBDYN_WITH_PYTHON=OFF -DRUBDYN_FUZZ_SECONDS="$seconds" >/dev/null
if ! grep -q '^RUBDYN_HAVE_LIBFUZZER:INTERNAL=1' "$build_dir/CMakeCache.txt"; then
  echo "fuzz.sh: $cxx cannot link -fsanitize=fuzzer (Debian: libclang-rt-14-dev)" >&2
  exit 1
fi
cmake --build "$build_dir" -j "$jobs" --target rubdyn_fuzz_model rubdyn_fuzz_study rubdyn_fuzz_sweep \
  rubdyn_fuzz_nastran
status=0
ctest --test-dir "$build_dir" -L fuzz -j "$jobs" --output-on-failure || status=$?
# The executions of each harness (libFuzzer's final stats), for the record.
grep -E '(Test: Fuzz|stat::number_of_executed_units|stat::peak_rss_mb)' \
  "$build_dir/Testing/Temporary/LastTest.log" || true
exit "$status"

#!/usr/bin/env bash
# Quick start (2): builds rubdyn and runs the whole test suite with CTest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
ctest --test-dir "${RUBDYN_BUILD_DIR:-$root/build}" --output-on-failure -j "$(nproc)"

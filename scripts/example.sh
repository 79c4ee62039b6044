#!/usr/bin/env bash
# Quick start (1): builds rubdyn and runs the main example, a blade-out of the reference rotor
# (blade lost at 6000 rpm, spin-down to rest in 1 s), plus its Campbell diagram, into out/example/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh" --target rubdyn_cli
rubdyn="${RUBDYN_BUILD_DIR:-$root/build}/apps/rubdyn/rubdyn"
out="$root/out/example"
"$rubdyn" run "$root/examples/blade_out/spin_down_6000rpm.toml" -o "$out/blade_out"
"$rubdyn" campbell "$root/examples/reference_rotor/rotor.toml" --rpm 0:10000:41 -o "$out/campbell"
echo "rubdyn: pictures and data in $out/blade_out and $out/campbell"

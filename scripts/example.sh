#!/usr/bin/env bash
# Quick start (1): builds rubdyn and runs the main example, a blade-out of the reference rotor
# (blade lost at 6000 rpm, spin-down to rest in 1 s), the same blade-out with the speed computed
# from the rub, windmilling and drag torques, and the rotor's Campbell diagram, into out/example/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh" --target rubdyn_cli
rubdyn="${RUBDYN_BUILD_DIR:-$root/build}/apps/rubdyn/rubdyn"
out="$root/out/example"
"$rubdyn" run "$root/examples/blade_out/spin_down_6000rpm.toml" -o "$out/blade_out"
"$rubdyn" run "$root/examples/blade_out/free_spin_6000rpm.toml" -o "$out/free_spin"
"$rubdyn" campbell "$root/examples/reference_rotor/rotor.toml" --rpm 0:10000:41 -o "$out/campbell"
echo "rubdyn: pictures and data in $out/blade_out, $out/free_spin and $out/campbell"

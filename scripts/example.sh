#!/usr/bin/env bash
# Quick start (1): builds rubdyn and runs the main example into out/example/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh" --target rubdyn
out="$root/out/example"
"$root/build/apps/rubdyn/rubdyn" campbell "$root/examples/reference_rotor/rotor.toml" \
  --rpm 0:10000:41 --harmonics 1 -o "$out"
echo "rubdyn: pictures and data in $out"

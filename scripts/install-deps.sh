#!/usr/bin/env bash
# Installs the Debian 12 packages rubdyn needs, only those that are missing.
set -euo pipefail
packages=(g++ cmake ninja-build pkg-config ccache libeigen3-dev libspectra-dev libtomlplusplus-dev
  libcli11-dev libfmt-dev nlohmann-json3-dev libhdf5-dev gnuplot-nox libgtest-dev libgmock-dev
  libbenchmark-dev libopenmpi-dev openmpi-bin
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-matplotlib python3-pytest
  clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "rubdyn: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs every Debian 12 package foisph needs to build, test and plot.
#   scripts/setup.sh          build, tests, plots
#   scripts/setup.sh --fuzz   also clang and its fuzzer runtime (tests/fuzz)
set -euo pipefail
packages=(
  cmake g++ make pkg-config git
  libeigen3-dev libfftw3-dev libhdf5-dev libopenvdb-dev libboost-iostreams-dev
  libtbb-dev libgsl-dev libtomlplusplus-dev libgtest-dev libgmock-dev
  libbenchmark-dev nlohmann-json3-dev libcli11-dev python3-matplotlib python3-h5py python3-numpy
  gmsh  # the command that meshes a CAD file in a [[shell]] mesh (STEP, IGES)
)
if [ "${1:-}" = "--fuzz" ]; then
  packages+=(clang libclang-rt-14-dev libomp-14-dev)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

#!/usr/bin/env bash
# Installs every Debian 12 package Ocular needs to build, test and benchmark.
# Idempotent: packages already present are left as they are. Run as root.
set -euo pipefail
PKGS=(
  build-essential cmake pkg-config git ca-certificates
  libembree-dev libtbb-dev
  libopenvdb-dev libboost-iostreams-dev
  libopenimageio-dev openimageio-tools libopenexr-dev
  gemmi-dev tao-pegtl-dev zlib1g-dev
  nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  ocl-icd-opencl-dev opencl-headers opencl-clhpp-headers pocl-opencl-icd clinfo
  libegl-dev libopengl-dev libgl-dev libgl1-mesa-dri libegl-mesa0
  tachyon freesasa pymol
  ffmpeg
  pybind11-dev python3-dev python3-numpy
  python3-mdanalysis python3-mdtraj
  openmpi-bin libopenmpi-dev
  clang-14 libclang-rt-14-dev llvm-14
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

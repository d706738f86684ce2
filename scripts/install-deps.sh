#!/usr/bin/env bash
# Installs every Debian 12 package arisim needs to build, test and plot.
# Run as root (or with sudo). Safe to run again: apt skips what is present.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake pkg-config git \
  libeigen3-dev libsimbody-dev libsundials-dev libhdf5-dev \
  libgtest-dev libgmock-dev libbenchmark-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfftw3-dev \
  python3 python3-numpy python3-h5py python3-matplotlib openmpi-bin libopenmpi-dev \
  python3-dev pybind11-dev python3-pybind11 \
  clang libclang-rt-14-dev >/dev/null
# clang and its runtime (libFuzzer, sanitizers) serve scripts/fuzz.sh only; MPI serves arisim sweep under mpirun; python3-dev and pybind11 build the Python package (docs/python.md)
echo "install-deps: done"

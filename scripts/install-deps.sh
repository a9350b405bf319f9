#!/usr/bin/env bash
# Installs what LanderGait needs from Debian 12's archive; does nothing for
# packages already present (idempotent). Run as root.
set -euo pipefail
packages=(build-essential cmake pkg-config git
  libeigen3-dev coinor-libipopt-dev libnlopt-dev libnlopt-cxx-dev libceres-dev libsimbody-dev
  libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libyaml-cpp-dev libcli11-dev gnuplot-nox
  libssl-dev  # SHA-256 of the inputs a results folder copies
  procps time  # pgrep and /usr/bin/time for tests/cli
  pybind11-dev python3-pybind11 python3-numpy python3-dev
  libsleef-dev  # optional: bench_simd_math and the SleefMath tests measure simd_math.hpp against SLEEF
  libopenmpi-dev openmpi-bin)  # optional: lander-gait bench over MPI
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

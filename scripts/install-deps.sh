#!/usr/bin/env bash
# Installs the Debian 12 packages elevsim needs, when they are missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libmujoco-dev          # MuJoCo 2.2.2, the physics engine
  libeigen3-dev          # linear algebra, matrix exponential
  libfftw3-dev           # spectra and rail-profile synthesis
  libmatio-dev           # results as MATLAB MAT-files (--format mat)
  libslicot-dev          # Riccati equations (LQR, Kalman filter)
  libpagmo-dev           # genetic algorithm (GA-LQR)
  libboost1.74-dev       # Boost.Math: Student-t quantiles of the benchmark's intervals
  libosmesa6-dev         # off-screen OpenGL for rendering (no display, no GPU)
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev  # H.264 MP4 and PNG
  libtomlplusplus-dev    # sweep files
  libopenmpi-dev openmpi-bin  # sweeps over many machines (mpirun)
  libcli11-dev           # command line
  nlohmann-json3-dev     # JSON results
  libgtest-dev           # tests
  libbenchmark-dev       # benchmarks
  gnuplot-nox            # PNG figures
  clang-format-14        # the tree's format (.clang-format), checked by scripts/test.sh
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

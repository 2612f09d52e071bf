#!/usr/bin/env bash
# Installs missing packages, configures and builds elevsim into build/ (binaries in build/bin/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# ccache, where the machine has it, makes a rebuild of unchanged sources cheap
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DELEVSIM_BUILD_TESTS=ON -DELEVSIM_BUILD_BENCHMARKS=ON "${launcher[@]}" >/dev/null
cmake --build build -j"$(nproc)"

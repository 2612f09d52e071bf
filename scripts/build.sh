#!/usr/bin/env bash
# Installs missing packages, configures and builds elevsim into build/ (binaries in build/bin/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DELEVSIM_BUILD_TESTS=ON -DELEVSIM_BUILD_BENCHMARKS=ON >/dev/null
cmake --build build -j"$(nproc)"

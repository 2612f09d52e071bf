#!/usr/bin/env bash
# Builds elevsim and runs the whole test suite (GoogleTest through ctest),
# after checking that the C++ sources are formatted as .clang-format says.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
bash scripts/dev/check-format.sh
cd build
ctest -j"$(nproc)" --output-on-failure

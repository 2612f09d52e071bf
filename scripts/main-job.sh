#!/usr/bin/env bash
# The main job on its defaults: build, then the controller comparison (passive,
# GA-LQR, IM-SMC and the lqr-oracle reference, light and heavy car, Tables 3-5),
# and for both load cases the cross-check of the analytic model against the
# engine and the identification of the Hankel-Toeplitz model.
# Results go to the folder given as the first argument (default: results/).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-results}"
bash scripts/build.sh
mkdir -p "$out"
build/bin/elevsim compare --load both --out "$out/compare"
for load in light heavy; do
  echo "== $load load =="
  build/bin/elevsim crosscheck --load "$load" --out "$out/crosscheck-$load"
  build/bin/elevsim identify --load "$load" --out "$out/identify-$load"
done
echo "results in $out/"

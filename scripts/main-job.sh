#!/usr/bin/env bash
# The main job on its defaults: build, then
#  - the controller benchmark: every controller of its default list (passive,
#    skyhook, GA-skyhook, LQG, GA-LQR, IM-SMC, GA-SMC, the IM-SMC ablations and
#    the lqr-oracle reference) on the same 20
#    evaluation seeds, light and heavy car, each figure with its 95 % interval
#    (Table 5);
#  - the one-seed comparison of Tables 3 and 4 (elevsim compare);
#  - a short video, passive | IM-SMC side by side (OSMesa, H.264);
#  - for both load cases the cross-check of the analytic model against the
#    engine and the identification of the Hankel-Toeplitz model.
# Results go to the folder given as the first argument (default: results/).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-results}"
bash scripts/build.sh
mkdir -p "$out"
# --overwrite: a second run of the main job replaces its own earlier results
build/bin/elevsim benchmark --load both --seeds 1-20 --overwrite --out "$out/benchmark"
build/bin/elevsim compare --load both --overwrite --out "$out/compare"
build/bin/elevsim render --compare passive,im-smc --duration 16 --start 10 --overwrite --out "$out/passive-vs-im-smc.mp4"
for load in light heavy; do
  echo "== $load load =="
  build/bin/elevsim crosscheck --load "$load" --overwrite --out "$out/crosscheck-$load"
  build/bin/elevsim identify --load "$load" --overwrite --out "$out/identify-$load"
done
echo "results in $out/"

#!/usr/bin/env bash
# Sweep throughput: cases per second with --jobs 1 and --jobs 2 on the same
# sweep (models/sweeps/speed_and_force_limit.toml, 32 cases of 30 s), and the
# speed-up. Needs a build (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
spec="${1:-models/sweeps/speed_and_force_limit.toml}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cases=$(build/bin/elevsim sweep "$spec" --dry-run | head -1 | cut -d' ' -f1)
declare -A secs
for jobs in 1 2; do
  start=$(date +%s.%N)
  build/bin/elevsim sweep "$spec" --jobs "$jobs" --out "$tmp/j$jobs" > /dev/null
  end=$(date +%s.%N)
  secs[$jobs]=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
  awk -v j="$jobs" -v n="$cases" -v s="${secs[$jobs]}" 'BEGIN { printf "jobs %d: %d cases in %.2f s, %.2f cases/s\n", j, n, s, n / s }'
done
cmp -s "$tmp/j1/results.csv" "$tmp/j2/results.csv" && echo "results.csv identical"
awk -v a="${secs[1]}" -v b="${secs[2]}" 'BEGIN { printf "speed-up with 2 jobs: %.2fx\n", a / b }'

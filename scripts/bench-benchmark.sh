#!/usr/bin/env bash
# Benchmark throughput: cases per second of `elevsim benchmark` with --jobs 1
# and --jobs 2 on the same cases, the speed-up, and that the two give the same
# benchmark.csv. The preparation (the identification IM-SMC and, on the
# identified basis, LQG need) runs once per load in both, single-threaded, and
# is included in the times.
#   scripts/bench-benchmark.sh [CONTROLLERS] [SEEDS]   (default: "passive,lqg,im-smc" "1-6")
# Needs a build (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
controllers=${1:-passive,lqg,im-smc}
seeds=${2:-1-6}
elevsim=${ELEVSIM:-$PWD/build/bin/elevsim}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
declare -A secs
for jobs in 1 2; do
  start=$(now)
  "$elevsim" benchmark --load both --seeds "$seeds" --controllers "$controllers" --jobs "$jobs" \
    --out "$tmp/j$jobs" > "$tmp/j$jobs.log" 2>&1
  secs[$jobs]=$(awk -v a="$start" -v b="$(now)" 'BEGIN { print b - a }')
done
cases=$(($(wc -l < "$tmp/j1/benchmark.csv") - 1))
for jobs in 1 2; do
  awk -v j="$jobs" -v n="$cases" -v s="${secs[$jobs]}" \
    'BEGIN { printf "jobs %d: %d cases in %.1f s (preparation included), %.2f cases/s\n", j, n, s, n / s }'
done
cmp -s "$tmp/j1/benchmark.csv" "$tmp/j2/benchmark.csv" && echo "benchmark.csv identical"
awk -v a="${secs[1]}" -v b="${secs[2]}" 'BEGIN { printf "speed-up with 2 jobs: %.2fx\n", a / b }'

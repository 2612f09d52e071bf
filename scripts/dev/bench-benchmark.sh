#!/usr/bin/env bash
# Benchmark throughput (docs/performance.md).
#   scripts/dev/bench-benchmark.sh [speedup] [CONTROLLERS] [SEEDS]
#       `elevsim benchmark --load both` with --jobs 1 and --jobs 2 on the same
#       cases: wall times (preparation included), cases/s, the speed-up, and
#       that the two give the same benchmark.csv and benchmark.json
#       (default: every default controller, seeds 1-20: the main job's benchmark)
#   scripts/dev/bench-benchmark.sh scaling
#       --jobs 2 on 5, 10 and 20 seeds (passive,lqg,im-smc,ga-lqr) and on 1, 2
#       and 4 controllers (seeds 1-10): wall time and cases/s of each, and the
#       fixed cost (preparation) and the cost per case from a straight line
#       through the seed runs
# Needs a build (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/../.."
mode=speedup
if [[ ${1:-} == speedup || ${1:-} == scaling ]]; then
  mode=$1
  shift
fi
elevsim=${ELEVSIM:-$PWD/build/bin/elevsim}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }

# run NAME JOBS ARGS...: the wall time of one benchmark into secs[NAME], its cases into cases[NAME]
declare -A secs cases
run() {
  local name=$1 jobs=$2
  shift 2
  local start
  start=$(now)
  "$elevsim" benchmark --load both --jobs "$jobs" "$@" --out "$tmp/$name" > "$tmp/$name.log" 2>&1
  secs[$name]=$(awk -v a="$start" -v b="$(now)" 'BEGIN { print b - a }')
  cases[$name]=$(($(wc -l < "$tmp/$name/benchmark.csv") - 1))
  awk -v n="$name" -v c="${cases[$name]}" -v s="${secs[$name]}" \
    'BEGIN { printf "%-28s %5d cases in %7.1f s, %6.2f cases/s\n", n, c, s, c / s }'
}

if [[ $mode == speedup ]]; then
  controllers=()
  [[ -n ${1:-} ]] && controllers=(--controllers "$1")
  seeds=${2:-1-20}
  for jobs in 1 2; do run "jobs-$jobs" "$jobs" --seeds "$seeds" "${controllers[@]}"; done
  cmp -s "$tmp/jobs-1/benchmark.csv" "$tmp/jobs-2/benchmark.csv" && echo "benchmark.csv identical" ||
    echo "benchmark.csv DIFFERS"
  cmp -s "$tmp/jobs-1/benchmark.json" "$tmp/jobs-2/benchmark.json" && echo "benchmark.json identical" ||
    echo "benchmark.json DIFFERS"
  awk -v a="${secs[jobs-1]}" -v b="${secs[jobs-2]}" 'BEGIN { printf "speed-up with 2 jobs: %.2fx\n", a / b }'
  exit 0
fi

for n in 5 10 20; do run "seeds-1-$n" 2 --seeds "1-$n" --controllers passive,lqg,im-smc,ga-lqr; done
# fixed cost and cost per case: least squares through (cases, seconds) of the seed runs
for n in 5 10 20; do echo "${cases[seeds-1-$n]} ${secs[seeds-1-$n]}"; done | awk '
  { x[NR] = $1; y[NR] = $2; sx += $1; sy += $2 }
  END {
    mx = sx / NR; my = sy / NR
    for (i = 1; i <= NR; ++i) { sxy += (x[i] - mx) * (y[i] - my); sxx += (x[i] - mx) ^ 2 }
    b = sxy / sxx; a = my - b * mx
    printf "passive,lqg,im-smc,ga-lqr, --jobs 2: fixed cost (preparation) %.1f s, %.3f s per case (%.2f cases/s)\n", a, b, 1 / b
  }'
for list in passive passive,lqg passive,lqg,im-smc,ga-lqr; do
  run "controllers-$list" 2 --seeds 1-10 --controllers "$list"
done

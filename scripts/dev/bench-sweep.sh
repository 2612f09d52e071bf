#!/usr/bin/env bash
# Sweep throughput (docs/performance.md).
#   scripts/dev/bench-sweep.sh [SPEC]
#       cases per second with --jobs 1 and --jobs 2 on the same sweep
#       (default models/sweeps/smoke.toml), the speed-up, and that the two
#       give the same results.csv
#   scripts/dev/bench-sweep.sh mpi [SPEC]
#       --jobs 2 in one process against mpirun -n 2 with --jobs 1 each
#       (default models/sweeps/thousand_short_cases.toml, 1,000 cases of 3 s)
# Needs a build (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/../.."
mode=jobs
if [[ ${1:-} == mpi ]]; then
  mode=mpi
  shift
fi
default=models/sweeps/smoke.toml
[[ $mode == mpi ]] && default=models/sweeps/thousand_short_cases.toml
spec="${1:-$default}"
elevsim=${ELEVSIM:-$PWD/build/bin/elevsim}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cases=$("$elevsim" sweep "$spec" --dry-run | awk 'NR == 1 { print $1 }')  # awk reads it all: no SIGPIPE
declare -A secs
# timed NAME COMMAND...: the wall time of one sweep into secs[NAME]
timed() {
  local name=$1
  shift
  local start end
  start=$(date +%s.%N)
  "$@" > /dev/null 2>&1
  end=$(date +%s.%N)
  secs[$name]=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
  awk -v j="$name" -v n="$cases" -v s="${secs[$name]}" 'BEGIN { printf "%-22s %d cases in %.2f s, %.2f cases/s\n", j, n, s, n / s }'
}
if [[ $mode == jobs ]]; then
  for jobs in 1 2; do timed "jobs $jobs" "$elevsim" sweep "$spec" --jobs "$jobs" --out "$tmp/j$jobs"; done
  cmp -s "$tmp/j1/results.csv" "$tmp/j2/results.csv" && echo "results.csv identical" || echo "results.csv DIFFERS"
  awk -v a="${secs[jobs 1]}" -v b="${secs[jobs 2]}" 'BEGIN { printf "speed-up with 2 jobs: %.2fx\n", a / b }'
  exit 0
fi
command -v mpirun > /dev/null || { echo "bench-sweep.sh mpi: mpirun not installed" >&2; exit 2; }
timed "jobs 2" "$elevsim" sweep "$spec" --jobs 2 --out "$tmp/j2"
# root may run mpirun on these machines; two ranks on one machine
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
timed "mpirun -n 2, jobs 1" mpirun --oversubscribe -n 2 "$elevsim" sweep "$spec" --jobs 1 --out "$tmp/mpi"
cmp -s "$tmp/j2/results.csv" "$tmp/mpi/results.csv" && echo "results.csv identical" || echo "results.csv DIFFERS"
awk -v a="${secs[jobs 2]}" -v b="${secs[mpirun -n 2, jobs 1]}" \
  'BEGIN { printf "mpirun -n 2 against --jobs 2: %.2fx the speed\n", a / b }'

#!/usr/bin/env bash
# Engine steps per CPU-second, bare and with each controller hosted in the
# control callback, as ratios to the bare engine measured in the same run of
# build/bin/elevsim_bench (docs/performance.md).
#   scripts/dev/bench-engine.sh [REPS]        medians of REPS repetitions (default
#                                         5), interleaved at random so that a
#                                         machine's drift hits every benchmark
#   scripts/dev/bench-engine.sh --instructions
#                                         instructions per mj_step (callgrind,
#                                         counted inside mj_step only, 4000
#                                         steps): repeatable to the instruction
#                                         on a shared or noisy machine
# ELEVSIM_BENCH names another elevsim_bench. Needs a build (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/../.."
bench=${ELEVSIM_BENCH:-$PWD/build/bin/elevsim_bench}
if [[ ${1:-} == --instructions ]]; then
  command -v valgrind > /dev/null || { echo "bench-engine.sh: valgrind is not installed" >&2; exit 2; }
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  # libhwy's timer calibration uses rdtscp, which valgrind does not decode on some CPUs: a stand-in, preloaded
  g++ -shared -fPIC -O1 -o "$tmp/hwy-stub.so" scripts/dev/valgrind-hwy-stub.cc
  printf '%-44s %16s %12s\n' "benchmark (about 4000 steps)" "instructions/step" "bare / this"
  bare=""
  for b in BM_BareEngine/fixed BM_EngineRailOnly/fixed BM_EngineWithController/passive_fixed \
    BM_EngineWithController/lqg_fixed BM_EngineWithController/im_smc_fixed; do
    LD_PRELOAD=$tmp/hwy-stub.so valgrind --tool=callgrind --toggle-collect=mj_step --callgrind-out-file="$tmp/cg" \
      "$bench" --benchmark_filter="^$b/" > /dev/null 2>&1
    ir=$(callgrind_annotate "$tmp/cg" 2> /dev/null | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }')
    # the steps: mj_step's calls to mj_RungeKutta (Google Benchmark may run a fixed benchmark's body once more)
    steps=$(callgrind_annotate --tree=caller "$tmp/cg" 2> /dev/null | grep -B1 '\* .*:mj_RungeKutta ' |
      grep -o 'mj_step ([0-9,]*x)' | grep -o '[0-9,]*x' | tr -d ',x')
    per=$(awk -v i="$ir" -v s="$steps" 'BEGIN { printf "%.0f", i / s }')
    [[ -z $bare ]] && bare=$per
    awk -v n="$b" -v p="$per" -v b="$bare" 'BEGIN { printf "%-44s %16d %12.3f\n", n, p, b / p }'
  done
  exit 0
fi
reps=${1:-5}
"$bench" --benchmark_filter='^(BM_BareEngine|BM_EnginePassiveCallback|BM_EngineWithController/(passive|lqg|im_smc|im_smc_adaptive)|BM_AnalyticDiscreteStep)$' \
  --benchmark_repetitions="$reps" --benchmark_enable_random_interleaving=true --benchmark_min_time=0.3 \
  --benchmark_report_aggregates_only=true --benchmark_color=false 2> /dev/null |
  awk '
    # NAME_median  REAL UNIT  CPU UNIT  ...: the medians, CPU time per step
    $1 ~ /_median$/ {
      name = $1; sub(/_median$/, "", name)
      scale = $5 == "ns" ? 1e-9 : $5 == "us" ? 1e-6 : $5 == "ms" ? 1e-3 : 1
      rate[name] = 1 / ($4 * scale); order[++n] = name
    }
    END {
      bare = rate["BM_BareEngine"]
      printf "%-44s %14s %12s\n", "benchmark (median of the repetitions)", "steps/s", "/ bare"
      for (i = 1; i <= n; ++i)
        printf "%-44s %14.0f %12.3f\n", order[i], rate[order[i]], rate[order[i]] / bare
    }'

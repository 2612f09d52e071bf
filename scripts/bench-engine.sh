#!/usr/bin/env bash
# Engine steps per CPU-second, bare and with each controller hosted in the
# control callback, as ratios to the bare engine measured in the same run of
# build/bin/elevsim_bench (docs/performance.md). Medians of REPS repetitions.
#   scripts/bench-engine.sh [REPS]   (default 3)
# Needs a build (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-3}
bench=${ELEVSIM_BENCH:-$PWD/build/bin/elevsim_bench}
"$bench" --benchmark_filter='BM_BareEngine|BM_EnginePassiveCallback|BM_EngineWithController|BM_AnalyticDiscreteStep' \
  --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true --benchmark_format=csv 2> /dev/null |
  awk -F, '
    # name,iterations,real_time,cpu_time,time_unit,...: the medians, CPU time per step
    $1 ~ /_median"?$/ {
      name = $1; gsub(/"/, "", name); sub(/_median$/, "", name)
      unit = $5; gsub(/"/, "", unit)
      scale = unit == "ns" ? 1e-9 : unit == "us" ? 1e-6 : unit == "ms" ? 1e-3 : 1
      rate[name] = 1 / ($4 * scale); order[++n] = name
    }
    END {
      bare = rate["BM_BareEngine"]
      printf "%-44s %14s %12s\n", "benchmark (median of the repetitions)", "steps/s", "/ bare"
      for (i = 1; i <= n; ++i)
        printf "%-44s %14.0f %12.3f\n", order[i], rate[order[i]], rate[order[i]] / bare
    }'

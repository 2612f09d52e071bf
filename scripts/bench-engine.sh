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

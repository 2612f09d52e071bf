#!/usr/bin/env bash
# Runs each fuzz harness (tests/fuzz/) as a libFuzzer target, with ASan and
# UBSan, for a bounded number of executions on a copy of its seed corpus, and
# prints the executions per harness. Inputs that fail are written to
# build-fuzz-clang/fuzz/findings/; a finding fails the run.
#   scripts/dev/fuzz.sh                       # 100000 executions each
#   scripts/dev/fuzz.sh 1000000 mjcf smc_spec # more, for the named harnesses
#   FUZZ_JOBS=2 scripts/dev/fuzz.sh           # two harnesses at a time
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
runs=${1:-100000}
(($# > 0)) && shift
harnesses=("$@")
((${#harnesses[@]})) || harnesses=(rail_csv data_csv rail_spec smc_spec trip_spec sweep_toml identified_model lqr_weights smc_parameters skyhook_gains mjcf)

# clang with libFuzzer's runtime (Debian 12: clang, libclang-rt-14-dev)
if ! command -v clang++ >/dev/null || ! compgen -G "$(clang++ -print-resource-dir 2>/dev/null)/lib/linux/libclang_rt.fuzzer-x86_64.a" >/dev/null; then
  sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev
fi
bash scripts/install-deps.sh

build=$root/build-fuzz-clang
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DELEVSIM_FUZZ=ON -DELEVSIM_BUILD_TESTS=ON -DELEVSIM_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
cmake --build "$build" -j"$(nproc)" --target "${harnesses[@]/#/fuzz_}"

# per harness: largest input (bytes) and dictionary
declare -A max_len=([rail_csv]=2048 [data_csv]=4096 [rail_spec]=256 [smc_spec]=256 [trip_spec]=256 [sweep_toml]=2048
                    [identified_model]=2048 [lqr_weights]=1024 [smc_parameters]=1024 [skyhook_gains]=1024 [mjcf]=9000)
declare -A dict=([rail_csv]=csv [data_csv]=csv [rail_spec]=rail_spec [smc_spec]=smc_spec [trip_spec]=trip_spec [sweep_toml]=sweep_toml
                 [identified_model]=json [lqr_weights]=json [smc_parameters]=json [skyhook_gains]=json [mjcf]=mjcf)
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
[[ -d /dev/shm ]] && export TMPDIR=/dev/shm  # the harnesses write each input to a file there
fuzz=$build/fuzz
mkdir -p "$fuzz/findings" "$fuzz/logs"

# one harness: its executions (from libFuzzer's "Done N runs") to logs/NAME.summary
run_one() {
  local h=$1 work=$fuzz/corpus/$1 log=$fuzz/logs/$1.log start=$SECONDS rc=0
  mkdir -p "$work"
  local inputs=("$work" "$root/tests/fuzz/corpus/$h")
  [[ -d $root/tests/fuzz/regressions/$h ]] && inputs+=("$root/tests/fuzz/regressions/$h")
  "$build/bin/fuzz_$h" -runs="$runs" -max_len="${max_len[$h]}" -dict="$root/tests/fuzz/dict/${dict[$h]}.dict" \
    -timeout=10 -rss_limit_mb=2560 -print_final_stats=1 -artifact_prefix="$fuzz/findings/$h-" \
    "${inputs[@]}" >"$log" 2>&1 || rc=$?
  local done_runs line
  done_runs=$(sed -n 's/^Done \([0-9]*\) runs.*/\1/p' "$log" | tail -1)
  line="$h: ${done_runs:-?} executions in $((SECONDS - start)) s"
  ((rc == 0)) || line+=", FINDING (exit $rc): $(grep -m1 -E 'ERROR|runtime error|uncaught|deadly' "$log" || true); see $log"
  echo "$line" | tee "$fuzz/logs/$h.summary"
  return $rc
}

# FUZZ_JOBS harnesses at a time (default 1)
parallel=${FUZZ_JOBS:-1}
for h in "${harnesses[@]}"; do
  while (($(jobs -rp | wc -l) >= parallel)); do wait -n || true; done
  run_one "$h" &
done
wait || true
status=0
echo "fuzz: ${#harnesses[@]} harnesses, -runs=$runs each"
for h in "${harnesses[@]}"; do
  echo "  $(cat "$fuzz/logs/$h.summary")"
  grep -q FINDING "$fuzz/logs/$h.summary" && status=1
done
exit $status

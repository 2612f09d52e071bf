#!/usr/bin/env bash
# Builds elevsim with AddressSanitizer and UndefinedBehaviorSanitizer into
# build-sanitize/ and runs the test suite under them; any finding fails the run.
#   scripts/dev/test-sanitizers.sh                 # the whole suite (through ctest)
#   scripts/dev/test-sanitizers.sh -R '^Cli'       # extra arguments go to ctest
#   scripts/dev/test-sanitizers.sh --engine-free   # the engine-free tests (both binaries)
#   scripts/dev/test-sanitizers.sh --controllers   # controllers/ alone (what CI runs: its build is the shortest)
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
start=$SECONDS
# the test binaries to build and run; empty: the whole suite through ctest
binaries=()
case ${1:-} in
  --engine-free) binaries=(elevsim_controller_tests elevsim_unit_tests); shift ;;
  --controllers) binaries=(elevsim_controller_tests); shift ;;
esac
bash scripts/install-deps.sh
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DELEVSIM_SANITIZE=ON -DELEVSIM_BUILD_TESTS=ON -DELEVSIM_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
if ((${#binaries[@]})); then
  cmake --build build-sanitize -j"$(nproc)" --target "${binaries[@]}"
else
  cmake --build build-sanitize -j"$(nproc)"
fi
built=$SECONDS

# findings of the tests and of the elevsim processes they start go to logs/;
# a test that expects the command to fail would not notice its report otherwise
logs=$root/build-sanitize/logs
rm -rf "$logs" && mkdir -p "$logs"
asan="halt_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:log_path=$logs/asan"
export ASAN_OPTIONS=$asan
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:log_path=$logs/ubsan"
# leaks inside third-party libraries only (tests/sanitizers/lsan.supp says which)
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"

status=0
if ((${#binaries[@]})); then
  for t in "${binaries[@]}"; do
    build-sanitize/bin/$t "$@" || status=$?
  done
else
  # The Open MPI test (sweep --mpi under mpirun) needs the slow unwinder: its
  # leak stacks must reach the libraries tests/sanitizers/lsan.supp names. Every
  # other test keeps the fast one: under the slow one a process that renders
  # deadlocks (llvmpipe's JIT registers its frames with a malloc inside libgcc's
  # unwinder, whose lock ASan's unwinding of that malloc then waits for).
  slow_unwind='^CliSweep\.TwoMpiRanksGiveTheUnshardedTable$'
  selected=$(cd build-sanitize && ctest -N "$@" | sed -n 's/^ *Test *#[0-9]*: //p')
  # the names as one anchored alternation for ctest -R
  alternation() { sed 's/[][\\.*^$()+?{}|]/\\&/g' | paste -sd'|' | sed 's/.*/^(&)$/'; }
  fast=$(grep -vE "$slow_unwind" <<<"$selected" || true)
  slow=$(grep -E "$slow_unwind" <<<"$selected" || true)
  # a hung test fails at the timeout instead of stopping the run
  if [[ -n $fast ]]; then
    (cd build-sanitize && ctest -j"$(nproc)" --timeout 1800 --output-on-failure -R "$(alternation <<<"$fast")") ||
      status=$?
  fi
  if [[ -n $slow ]]; then
    (cd build-sanitize && ASAN_OPTIONS="fast_unwind_on_malloc=0:$asan" ctest --timeout 1800 --output-on-failure \
      -R "$(alternation <<<"$slow")") || status=$?
  fi
fi
if compgen -G "$logs/*" >/dev/null; then
  echo "sanitizer reports:" >&2
  for f in "$logs"/*; do echo "== $f" >&2; cat "$f" >&2; done
  status=1
fi
echo "sanitizers: build $((built - start)) s, tests $((SECONDS - built)) s, status $status"
exit $status

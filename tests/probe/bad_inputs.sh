#!/usr/bin/env bash
# Bad input, as a careful user gives it, to every subcommand and file format:
# each case must end with exit status 2, name its culprit (a flag, a file, a
# key) in the message, leave no --out behind and nothing beside it.
#   tests/probe/bad_inputs.sh ELEVSIM SOURCE_DIR   (run by ctest: BadInputs.Probe)
set -uo pipefail
elevsim=$1
src=$2
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
inputs="$root/inputs"  # the files the cases read
mkdir -p "$inputs"
cases=0
failures=0

# files of every format, each wrong in one way
printf 'height,left,right\n0,0,0\n1,NaN,0\n' > "$inputs/rail_nan.csv"
printf 'height,left,right\n0,0,0\n1,0\n' > "$inputs/rail_short_row.csv"
printf '' > "$inputs/empty.csv"
printf 't,u1,y1\n0,1,2\n0.001,1,2\n0.002,1,2\n' > "$inputs/few_rows.csv"
printf '{"format": "elevsim-identified-model-1"}\n' > "$inputs/model_no_keys.json"
printf '{"format": "something-else"}\n' > "$inputs/model_other.json"
printf 'not json\n' > "$inputs/not.json"
printf '{"format": "elevsim-lqr-weights-1", "q": {"acceleration": -1}}\n' > "$inputs/weights_negative.json"
printf '[sweep]\nduration_s = 2\nwarmup_s = 1\n[grid]\nrail = ["pink"]\n' > "$inputs/sweep_rail.toml"
printf '[sweep]\nduration_s = inf\nwarmup_s = 1\n' > "$inputs/sweep_inf.toml"
printf '[sweep]\nduration_s = 2\nwarmup_s = 1\n[grid]\nmass_kg = [inf]\n' > "$inputs/sweep_mass.toml"
printf '[sweep]\nduration_s = 2\nwarmup_s = 1\n[grid]\nload = ["medium"]\n' > "$inputs/sweep_load.toml"
printf '[sweep]\nduration_s = 2\nwarmup_s = 1\n[grid]\ncontroller = ["nosuch"]\n' > "$inputs/sweep_controller.toml"
printf '[sweep]\nduration_s = 2\nwarmup_s = 1\n[grid]\ncolour = ["red"]\n' > "$inputs/sweep_key.toml"
printf '[sweep]\nduration_s = 1.5\nwarmup_s = 1\n' > "$inputs/sweep_window.toml"
printf '[sweep]\nduration_s = 2\nwarmup_s = 1\n[grid]\nactuator_lag_s = [1e308]\n' > "$inputs/sweep_lag.toml"
printf '[sweep]\nduration_s = 2\nwarmup_s = 1\n[grid]\nnoise_scale = [1e308]\n' > "$inputs/sweep_noise.toml"
printf '[sweep\nduration_s = 2\n' > "$inputs/sweep_syntax.toml"
printf '<mujoco><worldbody><body></mujoco>' > "$inputs/bad.xml"

# probe EXPECTED ARGS...: one case, run with --out (or the output named in ARGS) in a folder of its own
probe() {
  local expected=$1
  shift
  cases=$((cases + 1))
  local dir="$root/case$cases"
  mkdir -p "$dir"
  local args=("$@") out="$dir/out"
  local have_out=0
  for a in "${args[@]}"; do [[ $a == --out ]] && have_out=1; done
  ((have_out)) || args+=(--out "$out")
  local text status start=$SECONDS
  text=$(cd "$dir" && timeout 120 "$elevsim" "${args[@]//@OUT@/$out}" 2>&1 < /dev/null)
  status=$?
  (( SECONDS - start > 10 )) && echo "slow ($((SECONDS - start)) s): ${args[*]}"
  local left
  left=$(ls -A "$dir")
  local why=""
  [[ $status -eq 2 ]] || why="exit status $status, not 2"
  [[ -z $why && $text != *"$expected"* ]] && why="the message does not name '$expected'"
  [[ -z $why && -n $left ]] && why="left behind: $left"
  if [[ -n $why ]]; then
    failures=$((failures + 1))
    printf 'FAIL %s: %s\n    %s\n' "${args[*]}" "$why" "$(printf '%s' "$text" | head -3)"
  fi
}

# numeric flags of the commands that simulate: not numbers, not finite, out of range
for cmd in run compare benchmark trip render; do
  for flag in --duration --warmup --speed --force-limit --noise-scale --delay --actuator-lag --control-rate; do
    [[ $cmd == trip && ($flag == --duration || $flag == --warmup || $flag == --speed) ]] && continue
    [[ $cmd == render && $flag == --warmup ]] && continue
    for v in nan inf -1 abc 1e308; do
      [[ $flag == --warmup && $v == 1e308 ]] && continue
      extra=()
      [[ $cmd == trip ]] && extra=(--trip height=20,speed=2,acceleration=1,jerk=1)
      [[ $cmd == render ]] && extra=(--out "@OUT@.mp4")
      probe "$flag" "$cmd" "${extra[@]}" "$flag" "$v"
    done
  done
done

# choices and names
for cmd in run trip render; do
  probe "--controller" "$cmd" --controller nosuch
  probe "--sensors" "$cmd" --sensors perfect
  probe "--noise" "$cmd" --noise maybe
done
for cmd in run compare benchmark; do
  probe "--load" "$cmd" --load medium
  probe "--rail" "$cmd" --rail pink
  probe "--rail" "$cmd" --rail white+
  probe "--rail" "$cmd" --rail "white:fmin=abc"
  probe "rail_nan.csv:3" "$cmd" --rail "csv:$inputs/rail_nan.csv"
  probe "rail_short_row.csv" "$cmd" --rail "csv:$inputs/rail_short_row.csv"
  probe "nosuch.csv" "$cmd" --rail "csv:$inputs/nosuch.csv"
  probe "--seed" "$cmd" --seed 18446744073709551616
  probe "--seed" "$cmd" --seed -3
  probe "--seed" "$cmd" --seed 1.5
  probe "bad.xml" "$cmd" --mjcf "$inputs/bad.xml"
  probe "--mjcf" "$cmd" --mjcf "$inputs/nosuch.xml"
  probe "--adapt" "$cmd" --adapt maybe
  probe "--experiment" "$cmd" --experiment sideways
  probe "--design-model" "$cmd" --design-model guessed
  probe "--warmup" "$cmd" --duration 1 --warmup 0.5
  probe "--warmup" "$cmd" --duration 5 --warmup 6
  probe "--delay" "$cmd" --delay 0.0005
done
probe "--controllers" compare --controllers passive,nosuch
probe "--controllers" benchmark --controllers nosuch
probe "--seeds" benchmark --seeds 5-1
probe "--reference" benchmark --controllers lqg --reference im-smc
probe "--format" run --format xls
probe "--seeds" benchmark --seeds abc
probe "--seeds" benchmark --seeds 1
probe "--preparation-seed" benchmark --seeds 1-20 --preparation-seed 5
probe "--jobs" benchmark --jobs 0
probe "--mismatch" benchmark --mismatch mass=0.3
probe "--draws" benchmark --draws 3
probe "--mismatch" benchmark --mismatch colour=0.3 --draws 2
probe "--mismatch" benchmark --mismatch mass=2 --draws 2
probe "--skyhook-gains" benchmark --skyhook-gains "$inputs/nosuch.json"

# files given to a controller that does not read them, and broken files
probe "--identified" run --controller passive --identified "$inputs/model_no_keys.json"
probe "--weights" run --controller passive --weights "$inputs/weights_negative.json"
probe "--smc" run --controller passive --smc eta=0.1
probe "--smc" run --controller lqg --smc q=5
probe "--smc" compare --controllers passive,ga-lqr --smc eta=0.1
probe "--smc" trip --trip height=20,speed=4,acceleration=1,jerk=1.5 --controller skyhook --smc eta=0.1
probe "--skyhook-gains" run --controller lqg --skyhook-gains "$inputs/not.json"
probe "model_no_keys.json" run --controller im-smc --identified "$inputs/model_no_keys.json"
probe "model_other.json" run --controller im-smc --identified "$inputs/model_other.json"
probe "not.json" run --controller im-smc --identified "$inputs/not.json"
probe "weights_negative.json" run --controller ga-lqr --weights "$inputs/weights_negative.json"
probe "--smc" run --controller im-smc --smc "lambda=abc"
probe "--smc" run --controller im-smc --smc "colour=1"

# trips
for t in "height=2" "height=2,height=3,speed=1,acceleration=1,jerk=1" "height=20,speed=2,acceleration=1,jerk=1," \
         "height=-20,speed=2,acceleration=1,jerk=1" "height=20,speed=abc,acceleration=1,jerk=1" \
         "height=20,speed=2,acceleration=1,jerk=1,colour=red" "height=20,,speed=2,acceleration=1,jerk=1" \
         "height=20,speed=2,acceleration=1,jerk=1,direction=sideways"; do
  probe "--trip" trip --trip "$t"
  probe "--trip" run --trip "$t"
done

# identify
probe "--order" identify --order -3
probe "--order" identify --order 2.5
probe "--dt" identify --dt -0.001
probe "--dt" identify --dt abc
probe "--excite" identify --excite chirp
probe "nosuch.csv" identify --data "$inputs/nosuch.csv" --inputs u1 --outputs y1
probe "--inputs" identify --data "$inputs/few_rows.csv" --outputs y1
probe "few_rows.csv" identify --data "$inputs/few_rows.csv" --inputs u1 --outputs y1 --time t
probe "--outputs" identify --data "$inputs/few_rows.csv" --inputs u1 --outputs u1 --time t
probe "empty.csv" identify --data "$inputs/empty.csv" --inputs u1 --outputs y1
probe "--holdout" identify --data "$inputs/few_rows.csv" --inputs u1 --outputs y1 --holdout 2

# render
probe "--out" render --out "@OUT@.avi"
probe "--fps" render --fps 0 --out "@OUT@.mp4"
probe "--size" render --size 641x480 --out "@OUT@.mp4"
probe "--size" render --size big --out "@OUT@.mp4"
probe "--exaggerate" render --exaggerate -2 --out "@OUT@.mp4"
probe "--snapshot" render --snapshot 99 --out "@OUT@.mp4"
probe "--duration" render --duration 0.02 --out "@OUT@.mp4"
probe "--compare" render --compare passive,nosuch --out "@OUT@.mp4"

# crosscheck and ride
probe "--duration" crosscheck --duration -1
probe "--load" crosscheck --load medium
probe "--json" crosscheck --json "/nonexistent/dir/cc.json"
probe "nosuch.csv" ride --data "$inputs/nosuch.csv" --column a
probe "rail_nan.csv" ride --data "$inputs/rail_nan.csv" --column left
probe "--column" ride --data "$inputs/few_rows.csv" --column nosuch
probe "--weighting" ride --data "$inputs/few_rows.csv" --column y1 --weighting wz

# sweeps: every case checked when the file is read, with the file named
for f in sweep_rail sweep_inf sweep_mass sweep_load sweep_controller sweep_key sweep_window sweep_lag sweep_noise \
         sweep_syntax; do
  probe "$f.toml" sweep "$inputs/$f.toml"
done
probe "--jobs" sweep "$src/models/sweeps/smoke.toml" --jobs -1
probe "--shard" sweep "$src/models/sweeps/smoke.toml" --shard 3/2
probe "--plot" sweep "$src/models/sweeps/smoke.toml" --plot nosuch:speed_mps
probe "--resume" sweep "$src/models/sweeps/smoke.toml" --resume

# outputs that cannot be, and commands that are not
probe "--out" run --out /
probe "--out" run --out .
probe "--out" run --out "/nonexistent/dir/out"
probe "unknown subcommand 'fly'" fly
probe "unknown subcommand 'runn'" runn
probe "--frobnicate" run --frobnicate
probe "unknown flag '--sedds' (the closest is '--seed')" run --sedds 1
probe "unknown flag '--seeds' (the closest is '--seed')" run --seeds=1-2
probe "unknown flag '--contollers' (the closest is '--controllers')" benchmark --seeds 1-2 --contollers lqg

echo "bad inputs: $cases cases, $failures failed"
[[ $failures -eq 0 ]]

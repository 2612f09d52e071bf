#!/usr/bin/env bash
# Accuracy and cost of the engine's timestep and integrator. For each
# integrator (MuJoCo's RK4 and semi-implicit Euler; elevsim refuses the
# implicit one, which damps the car's modes numerically) and timestep, a copy
# of models/car.xml with that <option> runs the same case as
#   elevsim run --mjcf VARIANT --controller C --rail R --duration 20 --warmup 5 --noise off
# and the centre-of-mass acceleration RMS is compared with a reference run
# (RK4 at 50 us); the cost is the run's CPU time (user + system, one thread),
# so a loaded machine changes it less than wall time would.
#   scripts/dev/bench-timestep.sh [CONTROLLERS] [RAILS]   (default: "passive lqg" "white")
# ELEVSIM_ARGS adds flags to every run (for example "--design-model analytic",
# so that a GA-tuned law's training does not change with the engine's timestep).
# Needs a build (scripts/build.sh). Prints one Markdown table per controller and rail.
set -euo pipefail
cd "$(dirname "$0")/../.."
controllers=${1:-"passive lqg"}
rails=${2:-"white"}
elevsim=${ELEVSIM:-$PWD/build/bin/elevsim}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

variant() {  # integrator timestep -> path of the MJCF variant
  local f="$tmp/car_$1_$2.xml"
  sed -E "s|<option timestep=\"[^\"]*\" integrator=\"[^\"]*\">|<option timestep=\"$2\" integrator=\"$1\">|" \
    models/car.xml > "$f"
  grep -q "timestep=\"$2\" integrator=\"$1\"" "$f" || { echo "bench-timestep: could not set the option in models/car.xml" >&2; exit 1; }
  echo "$f"
}

acc_rms() {  # metrics.json -> the centre-of-mass acceleration RMS (m/s^2)
  awk '/^  "acceleration": \{/ { f = 1 } f && /"rms"/ { gsub(/[",]/, "", $2); print $2; exit }' "$1"
}

run_case() {  # integrator timestep controller rail -> "rms cpu_s"
  local out="$tmp/run_$1_$2_$3"
  rm -rf "$out"
  local t
  /usr/bin/time -o "$out.time" -f "%U %S" "$elevsim" run --mjcf "$(variant "$1" "$2")" --controller "$3" \
    --rail "$4" --duration 20 --warmup 5 --noise off ${ELEVSIM_ARGS:-} --out "$out" > /dev/null 2> "$out.err" ||
    { echo "$1 $2 $3: elevsim failed: $(cat "$out.err")" >&2; echo "failed -"; return; }
  echo "$(acc_rms "$out/metrics.json") $(awk '{ print $1 + $2 }' "$out.time")"
}

for rail in $rails; do
  for c in $controllers; do
    read -r ref ref_cpu < <(run_case RK4 0.00005 "$c" "$rail")
    echo
    echo "controller $c, rail $rail: reference RK4 at 5e-05 s, acceleration RMS $ref m/s^2, CPU $ref_cpu s"
    echo
    echo "| integrator | timestep (s) | acceleration RMS (m/s^2) | error against the reference | CPU time (s) |"
    echo "|---|---|---|---|---|"
    for integ in RK4 Euler; do
      for dt in 0.001 0.0005 0.00025; do
        read -r rms cpu < <(run_case "$integ" "$dt" "$c" "$rail")
        if [[ $rms == failed ]]; then
          echo "| $integ | $dt | refused or failed | | |"
        else
          awk -v i="$integ" -v dt="$dt" -v r="$rms" -v ref="$ref" -v cpu="$cpu" \
            'BEGIN { printf "| %s | %s | %.6g | %+.3f %% | %.2f |\n", i, dt, r, 100 * (r - ref) / ref, cpu }'
        fi
      done
    done
  done
done

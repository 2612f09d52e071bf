#!/usr/bin/env bash
# Re-runs the closed-loop figures of the README into OUT/NAME/ (one folder per
# figure, with its command in OUT/NAME/command, its terminal output in
# OUT/NAME/log and its wall time in OUT/NAME/seconds), so that every table can
# be checked against the run that made it.
#   scripts/dev/readme-figures.sh OUT [NAME...]   (default: every figure; the population and drift runs take about an hour of it on 2 cores, the effort sweeps about 25 minutes)
# The figures the docs show are copied into docs/img at the end.
# The learned-map study of the trips has its own script (scripts/dev/trip-learned-map.sh),
# the timestep study too (scripts/dev/bench-timestep.sh); the adaptive law on the wrong car
# needs a model from a first run (docs/control.md, "Adaptation"). The online
# identification reads x_c'' as a_com + g theta, which an inclinometer's
# coupling cancels, and the load estimate spreads by about 20 % with the typical
# set's noise: their figures are on `ideal` sensors, and say so.
# Needs a build (scripts/build.sh); ELEVSIM=BINARY runs another binary.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:?usage: scripts/dev/readme-figures.sh OUT [NAME...]}
shift
elevsim=${ELEVSIM:-$PWD/build/bin/elevsim}
mkdir -p "$out"
mismatch=mass=0.3,inertia=0.3,k1=0.2,k2=0.3,c1=0.5,c2=0.5,lag=0.5
population=mass=0.15,inertia=0.15,k1=0.15,k2=0.2,c1=0.3,c2=0.3,lag=0.2
drift=mass=1.5,inertia=1.5,k2=0.7,c2=0.7,lag=1.2
laws=passive,skyhook,ga-skyhook,lqg,ga-lqr,hinf,im-smc,ga-smc,lqr-oracle
trip=height=400,speed=10,acceleration=1,jerk=1.5,dwell=5
declare -A figures=(
  [table5]="benchmark --load both --seeds 1-20 --commissioning paper"
  [table5-analytic]="benchmark --load both --seeds 1-20 --design-model analytic --commissioning paper"
  [table5-ideal]="benchmark --load both --seeds 1-20 --sensors ideal --commissioning paper"
  [table5-low-cost]="benchmark --load both --seeds 1-20 --sensors low-cost --commissioning paper"
  [table5-no-offsets]="benchmark --load both --seeds 1-20 --sensor-bias off --commissioning paper"
  [table5-installation]="benchmark --load both --seeds 1-20 --commissioning installation"
  [table5-installation-ideal]="benchmark --load both --seeds 1-20 --commissioning installation --sensors ideal"
  [table5-installation-low-cost]="benchmark --load both --seeds 1-20 --commissioning installation --sensors low-cost"
  [parked]="benchmark --load both --seeds 1-20 --experiment parked --controllers passive,lqg,ga-lqr,im-smc,lqr-oracle --commissioning paper"
  [mismatch]="benchmark --load both --seeds 1-2 --mismatch $mismatch --draws 40 --commissioning paper"
  [population]="benchmark --load both --seeds 1-5 --population $population --cars 20"
  [drift]="benchmark --load light --seeds 1-5 --population $population --cars 20 --drift $drift"
  [drift-adapt]="benchmark --load light --seeds 1-5 --population $population --cars 20 --drift $drift --adapt on"
  [drift-none]="benchmark --load light --seeds 1-5 --population $population --cars 20"
  [drift-load]="benchmark --load light --seeds 1-5 --population $population --cars 20 --drift mass=1.5,inertia=1.5"
  [drift-rollers]="benchmark --load light --seeds 1-5 --population $population --cars 20 --drift k2=0.7,c2=0.7"
  [drift-lag]="benchmark --load light --seeds 1-5 --population $population --cars 20 --drift lag=1.2"
  [effort]="benchmark --load both --seeds 1-20 --effort-sweep 7 --controllers $laws"
  [effort-fine]="benchmark --load both --seeds 1-20 --effort-sweep 13 --controllers passive,lqg,ga-lqr,im-smc,ga-smc"
  [load-change]="benchmark --load both --seeds 1-20 --load-change 15 --controllers $laws"
  [adaptive-load-change]="benchmark --load both --seeds 1-20 --load-change 15 --controllers passive,im-smc,im-smc-adaptive"
  [adaptive-lifted-load-change]="benchmark --load light --seeds 1-20 --load-change 15 --controllers passive,im-smc,im-smc-adaptive --smc adaptive_lifted=1"
  [adaptive-drift-load]="benchmark --load light --seeds 1-5 --population $population --cars 20 --drift mass=1.5,inertia=1.5 --controllers passive,im-smc,im-smc-adaptive"
  [adaptive-drift]="benchmark --load light --seeds 1-5 --population $population --cars 20 --drift $drift --controllers passive,im-smc,im-smc-adaptive"
  [compare]="compare --load both --commissioning paper"
  [compare-installation]="compare --load both"
  [experiments-parked]="compare --load both --controllers im-smc --seed 1 --experiment parked --commissioning paper"
  [experiments-moving]="compare --load both --controllers im-smc --seed 1 --experiment moving --commissioning paper"
  [eq15]="compare --load both --controllers im-smc --seed 1 --smc-model eq15 --commissioning paper"
  [rail-map]="compare --load both --controllers im-smc,im-smc-map --commissioning paper"
  [rail-map-seed2]="compare --load both --controllers im-smc,im-smc-map --seed 2 --commissioning paper"
  [adaptation]="run --controller im-smc --load light --adapt on --load-change 15 --sensors ideal --commissioning paper"
  [adaptation-typical]="run --controller im-smc --load light --adapt on --load-change 15 --commissioning paper"
  [online-id]="run --controller prbs --online-id on --load-change 15 --sensors ideal"
  [passive-light]="run --load light --seed 1"
  [render-compare]="render --compare passive,im-smc --duration 12 --size 960x540 --snapshot 11"
  [sweep-speed]="sweep models/sweeps/speed_and_force_limit.toml --plot acceleration_rms_m_s2:speed_mps"
  [crosscheck-light]="crosscheck --load light"
  [crosscheck-heavy]="crosscheck --load heavy"
  [identify-exact-light]="identify --experiment exact --load light"
  [identify-exact-heavy]="identify --experiment exact --load heavy"
  [identify-parked-light]="identify --experiment parked --load light"
  [identify-parked-heavy]="identify --experiment parked --load heavy"
  [identify-moving-light]="identify --experiment moving --load light"
  [identify-moving-heavy]="identify --experiment moving --load heavy"
  [trip-passive]="trip --trip $trip --load light --controller passive --seed 1"
  [trip-ga-lqr]="trip --trip $trip --load light --controller ga-lqr --seed 1 --commissioning paper"
  [trip-im-smc]="trip --trip $trip --load light --controller im-smc --seed 1 --commissioning paper"
  [trip-pure-joints]="trip --trip $trip --load light --controller passive --seed 1 --rail joints:length=5,kink_mean=2e-4,kink=0,step=0"
  [trip-heavy-passive]="trip --trip $trip --load heavy --controller passive --seed 1"
  [trip-heavy-ga-lqr]="trip --trip $trip --load heavy --controller ga-lqr --seed 1 --commissioning paper"
  [trip-heavy-im-smc]="trip --trip $trip --load heavy --controller im-smc --seed 1 --commissioning paper"
)
order=(table5 table5-analytic table5-ideal table5-low-cost table5-no-offsets table5-installation
  table5-installation-ideal table5-installation-low-cost parked mismatch population drift drift-adapt drift-none drift-load drift-rollers drift-lag effort effort-fine load-change adaptive-load-change adaptive-lifted-load-change adaptive-drift-load adaptive-drift compare compare-installation experiments-parked
  experiments-moving eq15 rail-map rail-map-seed2 adaptation adaptation-typical online-id passive-light render-compare sweep-speed crosscheck-light crosscheck-heavy
  identify-exact-light identify-exact-heavy identify-parked-light identify-parked-heavy identify-moving-light
  identify-moving-heavy trip-passive trip-pure-joints trip-ga-lqr trip-im-smc trip-heavy-passive trip-heavy-ga-lqr trip-heavy-im-smc)
(($#)) && order=("$@")
for name in "${order[@]}"; do
  [[ -n ${figures[$name]:-} ]] || { echo "readme-figures: no figure '$name' (figures: ${!figures[*]})" >&2; exit 2; }
done
for name in "${order[@]}"; do
  dir=$out/$name
  rm -rf "$dir" && mkdir -p "$dir"
  read -ra args <<< "${figures[$name]}"
  result=$dir/result
  [[ ${args[0]} == render ]] && result=$dir/result.mp4  # a video is a file; its frames go to result_frames/
  echo "elevsim ${args[*]} --out $result" > "$dir/command"
  echo "== $name: $(cat "$dir/command")"
  start=$(date +%s)
  status=0
  "$elevsim" "${args[@]}" --out "$result" > "$dir/log" 2>&1 || status=$?
  echo $(($(date +%s) - start)) > "$dir/seconds"
  echo "   status $status, $(cat "$dir/seconds") s"
done
# each law's loss from ideal to typical to low-cost sensors (docs/control.md 1b)
if [[ -f $out/table5/result/benchmark.json && -f $out/table5-ideal/result/benchmark.json &&
  -f $out/table5-low-cost/result/benchmark.json ]]; then
  python3 scripts/dev/sensor-loss-table.py "$out/table5-ideal/result/benchmark.json" \
    "$out/table5/result/benchmark.json" "$out/table5-low-cost/result/benchmark.json" > "$out/sensor-loss.md"
  echo "== sensor-loss: $out/sensor-loss.md"
fi
if [[ -f $out/table5-installation/result/benchmark.json && -f $out/table5-installation-ideal/result/benchmark.json &&
  -f $out/table5-installation-low-cost/result/benchmark.json ]]; then
  python3 scripts/dev/sensor-loss-table.py "$out/table5-installation-ideal/result/benchmark.json" \
    "$out/table5-installation/result/benchmark.json" "$out/table5-installation-low-cost/result/benchmark.json" \
    > "$out/sensor-loss-installation.md"
  echo "== sensor-loss-installation: $out/sensor-loss-installation.md"
fi
# the figures the docs show, from the runs above, into docs/img (a run not made here leaves its figure as it is)
copy_figure() {
  if [[ -f $out/$1 ]]; then
    cp "$out/$1" "docs/img/$2"
    echo "== docs/img/$2 from $out/$1"
  fi
}
copy_figure table5-installation/result/light_acceleration_reduction.png benchmark_light_acceleration_reduction.png
copy_figure table5-installation/result/light_paired_vs_im-smc.png benchmark_light_paired_vs_im-smc.png
copy_figure compare-installation/result/light_acceleration.png compare_light_acceleration.png
copy_figure rail-map/result/heavy_acceleration.png compare_map_heavy_acceleration.png
copy_figure adaptation/result/adaptation.png adapt_load_change.png
copy_figure population/result/light_population.png benchmark_light_population.png
copy_figure effort/result/light_effort.png benchmark_light_effort.png
copy_figure effort/result/heavy_effort.png benchmark_heavy_effort.png
copy_figure load-change/result/light_load_change.png benchmark_light_load_change.png
copy_figure population/result/heavy_population.png benchmark_heavy_population.png
copy_figure online-id/result/online_identification.png online_identification.png
copy_figure passive-light/result/spectrum.png passive_light_spectrum.png
copy_figure render-compare/result_frames/snapshot_11.000s.png render_compare.png
copy_figure sweep-speed/result/figures/acceleration_rms_m_s2_vs_speed_mps.png sweep_speed.png
copy_figure crosscheck-light/result/crosscheck_amplitude.png crosscheck_amplitude.png
copy_figure trip-passive/result/constant_speed_spectrum.png trip_light_passive_constant_speed_spectrum.png
copy_figure trip-passive/result/floor_vs_height.png trip_light_passive_floor_vs_height.png
copy_figure trip-passive/result/spectrogram.png trip_light_passive_spectrogram.png
copy_figure trip-passive/result/trip_profile.png trip_light_passive_trip_profile.png
copy_figure trip-pure-joints/result/spectrogram.png trip_light_passive_pure_joints_spectrogram.png

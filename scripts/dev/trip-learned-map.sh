#!/usr/bin/env bash
# The trip down on the map learned on the trip up, per seed, beside im-smc
# without a map and im-smc-map on the synthetic map (read 1 ms ahead, 2e-5 m
# RMS error), all on one identified model per seed; then the mean and 95 % CI
# over the seeds (Student t) of each ride figure and of the learned map's
# error per wavelength band. Needs a build (scripts/build.sh).
#   scripts/dev/trip-learned-map.sh [FIRST_SEED LAST_SEED [OUT]]   (default 1 5)
# A seed whose four runs are in OUT already is not run again.
set -euo pipefail
cd "$(dirname "$0")/../.."
first="${1:-1}" last="${2:-5}" out="${3:-$(mktemp -d)}"
trip=height=400,speed=10,acceleration=1,jerk=1.5,dwell=5
bin=build/bin/elevsim
for s in $(seq "$first" "$last"); do
  d="$out/seed$s"
  [ -f "$d/down-im-smc-map/trip.json" ] && continue
  rm -rf "$d"
  mkdir -p "$d"
  # IM-SMC identified on seed + 2000 (its trip up is not used further)
  $bin trip --trip "$trip" --controller im-smc --seed "$s" --out "$d/identify" > /dev/null
  model="$d/identify/identified_model.json"
  # the passive car learns the shaft going up; im-smc-map then rides down on it
  $bin trip --trip "$trip" --controller passive --learn-map --identified "$model" --seed "$s" --out "$d/learn" > /dev/null
  for c in im-smc im-smc-map; do
    $bin trip --trip "$trip,direction=down" --controller "$c" --identified "$model" --seed "$s" --out "$d/down-$c" > /dev/null
  done
  echo "seed $s done" >&2
done
python3 - "$out" "$first" "$last" <<'PY'
import json, math, statistics, sys
out, first, last = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
T = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
     2.120, 2.110, 2.101, 2.093, 2.086]  # Student t, 0.975, df 1..20
def ci(xs, scale=1, digits=5):
    m = scale * statistics.mean(xs)
    if len(xs) < 2: return f"{m:.{digits}f} (one seed)"
    return f"{m:.{digits}f} ± {scale * T[len(xs) - 2] * statistics.stdev(xs) / math.sqrt(len(xs)):.{digits}f}"
seeds = range(first, last + 1)
def load(s, d): return json.load(open(f"{out}/seed{s}/{d}/trip.json"))
def metrics(s, d): return json.load(open(f"{out}/seed{s}/{d}/metrics.json"))
rows = {"im-smc (no map)": [], "im-smc-map, synthetic map": [], "im-smc-map, learned map": []}
for s in seeds:
    for name, d in (("im-smc (no map)", "down-im-smc"), ("im-smc-map, synthetic map", "down-im-smc-map")):
        r = load(s, d)["ride"]
        rows[name].append((r["whole_motion"]["max_pk_pk"], r["whole_motion"]["a95_pk_pk"],
                           r["constant_speed"]["max_pk_pk"], r["constant_speed"]["a95_pk_pk"],
                           metrics(s, d)["acceleration"]["rms"]))
    n = load(s, "learn")["learned_map"]["next_trip"]
    rows["im-smc-map, learned map"].append((n["ride"]["whole_motion"]["max_pk_pk"], n["ride"]["whole_motion"]["a95_pk_pk"],
                                            n["ride"]["constant_speed"]["max_pk_pk"],
                                            n["ride"]["constant_speed"]["a95_pk_pk"], n["acceleration"]["rms"]))
print(f"trip down, light car, seeds {first}-{last}: mean ± 95 % CI (m/s^2)")
print("| controller | whole motion max pk-pk | A95 | constant speed max pk-pk | A95 | a_com RMS from the motion's start |")
print("|---|---|---|---|---|---|")
for name, v in rows.items():
    print(f"| {name} | " + " | ".join(ci([x[k] for x in v]) for k in range(5)) + " |")
print("\npaired differences over the seeds, % of im-smc's (mean ± 95 % CI)")
base = rows["im-smc (no map)"]
for a, b in (("im-smc-map, learned map", "im-smc (no map)"), ("im-smc-map, learned map", "im-smc-map, synthetic map")):
    d = [[(x[k] - y[k]) / z[k] for x, y, z in zip(rows[a], rows[b], base)] for k in range(5)]
    print(f"| {a} - {b} | " + " | ".join(ci(d[k], 100, 1) for k in range(5)) + " |")
print("\nlearned map (passive trip up): relative error per wavelength band, mean ± 95 % CI (%)")
bands = load(first, "learn")["learned_map"]["left"]
print("| rail | " + " | ".join(f"{b['wavelength_m'][0]:g}-{b['wavelength_m'][1]:g} m" for b in bands) + " |")
print("|---|" + "---|" * len(bands))
for side in ("left", "right"):
    cells = []
    for k in range(len(bands)):
        xs = [100 * load(s, "learn")["learned_map"][side][k]["relative_error"] for s in seeds]
        m = statistics.mean(xs)
        h = T[len(xs) - 2] * statistics.stdev(xs) / math.sqrt(len(xs)) if len(xs) > 1 else float("nan")
        cells.append(f"{m:.2f} ± {h:.2f}")
    print(f"| {side} | " + " | ".join(cells) + " |")
PY

#!/usr/bin/env python3
"""The README's form of a benchmark table from a benchmark.json: per controller
the Max and RMS reduction of the centre-of-mass acceleration (mean ± 95 % CI
half width over the seeds) on both cars, and the paired difference of each
against the benchmark's reference (paired_reference, --reference): it − reference.
   scripts/dev/benchmark-table.py BENCHMARK.json"""
import json
import sys

LABELS = {
    "skyhook": "skyhook (hand gains)",
    "ga-skyhook": "ga-skyhook (GA-tuned skyhook)",
    "ga-smc": "ga-smc (GA-tuned im-smc)",
    "im-smc-no-switching": "im-smc-no-switching (η = 0, an ablation)",
    "im-smc-no-reaching": "im-smc-no-reaching (q = 0, an ablation)",
    "lqr-oracle": "lqr-oracle (a bound: reads the true state)",
    "hinf": "hinf (H∞, LQG's weights)",
}


def num(x, fmt, sign=False):
    s = format(x, ("+" if sign else "") + fmt)
    return s.replace("-", "−")


def pm(stat, fmt=".1f", sign=False):
    half = (stat["ci95"][1] - stat["ci95"][0]) / 2
    return f"{num(stat['mean'], fmt, sign)} ± {num(half, fmt)}"


def sig(stat):  # the passive car's values, to three significant digits
    v, half = stat["mean"], (stat["ci95"][1] - stat["ci95"][0]) / 2
    return f"{v:.3g} ± {half:.2g}"


j = json.load(open(sys.argv[1]))
loads = j["loads"]
print("| controller | " + " | ".join(f"{l} Max | {l} RMS" for l in loads) + " | " +
      " | ".join(f"it − {j['paired_reference']}, {l} RMS" for l in loads) + " |")
print("|---" * (1 + 3 * len(loads)) + "|")
base = j["baseline"]
row = [f"{base} (value, m/s²)"]
for l in loads:
    v = j["summary_values"][l][base]["acceleration"]
    row += [sig(v["max"]), sig(v["rms"])]
print("| " + " | ".join(row + [""] * len(loads)) + " |")
for c in j["controllers"]:
    if c == base:
        continue
    row = [LABELS.get(c, c)]
    for l in loads:
        s = j["summary"][l][c]["acceleration"]
        row += [pm(s["max"]), pm(s["rms"])]
    for l in loads:
        d = j["paired_vs_reference"].get(l, {}).get(c)
        row.append("—" if d is None else pm(d["acceleration"]["rms"], sign=True))
    print("| " + " | ".join(row) + " |")

#!/usr/bin/env python3
"""Each law's RMS reduction of the centre-of-mass acceleration with each sensor
set (and commissioning), and its change from the first run, as a markdown table
(docs/control.md 1b, docs/identification.md "Commissioning").
   scripts/dev/sensor-loss-table.py IDEAL.json TYPICAL.json LOW_COST.json
   scripts/dev/sensor-loss-table.py PAPER_TYPICAL.json INSTALLATION_TYPICAL.json ...
Each file a benchmark.json of `elevsim benchmark` on the same seeds. A run is
named by its sensor set, and by `installation` when it was commissioned so."""
import json
import sys

runs = [json.load(open(f)) for f in sys.argv[1:]]
if len(runs) < 2:
    sys.exit("usage: sensor-loss-table.py FIRST.json SECOND.json [MORE.json...]")
def run_name(r):
    c = r["settings"]["control"]
    return c["sensors"]["set"] + (", installation" if c.get("commissioning", "paper") == "installation" else "")


names = [run_name(r) for r in runs]
seeds = runs[0]["seeds"]
for r in runs:
    if r["seeds"] != seeds:
        sys.exit("sensor-loss-table: the runs have different seeds")
controllers = [c for c in runs[0]["controllers"] if c != runs[0]["baseline"]]
print(f"RMS reduction (%), mean ± 95 % CI over {len(seeds)} seeds ({seeds[0]}–{seeds[-1]}), "
      f"light / heavy car; the change in points from `{names[0]}`\n")
head = "| controller | " + " | ".join(f"`{n}`" for n in names) + " | " + \
    " | ".join(f"change to `{n}` (points)" for n in names[1:]) + " |"
print(head)
print("|---" * (1 + len(names) + len(names) - 1) + "|")


def cell(r, load, c):
    s = r["summary"].get(load, {}).get(c)
    return None if s is None else s["acceleration"]["rms"]


for c in controllers:
    row = [c]
    vals = []
    for r in runs:
        pair = [cell(r, load, c) for load in ("light", "heavy")]
        vals.append(pair)
        row.append(" / ".join("—" if v is None else f"{v['mean']:.1f} ± {(v['ci95'][1] - v['ci95'][0]) / 2:.1f}" for v in pair))
    for v in vals[1:]:
        row.append(" / ".join("—" if (a is None or b is None) else f"{b['mean'] - a['mean']:+.1f}".replace("-", "−")
                              for a, b in zip(vals[0], v)))
    print("| " + " | ".join(row) + " |")

#!/usr/bin/env python3
"""The README's Tables 3 and 4 from a comparison.json of `elevsim compare`: per
load, each indicator's value and its reduction against passive, the force,
power and the floor's ride quality.
   scripts/dev/compare-tables.py COMPARISON.json"""
import json
import sys

UNITS = {"acceleration": "m/s²", "displacement": "m", "angle": "rad", "angular_acceleration": "rad/s²"}
j = json.load(open(sys.argv[1]))
loads = []
for r in j["rows"]:
    if r["load"] not in loads:
        loads.append(r["load"])
for n, load in zip((3, 4), loads):
    rows = [r for r in j["rows"] if r["load"] == load]
    names = [r["controller"] for r in rows]
    print(f"**Table {n}: {load} car** (value, and reduction against passive)\n")
    print("| indicator | " + " | ".join(names) + " |")
    print("|---" * (1 + len(names)) + "|")
    for ind, unit in UNITS.items():
        for stat in ("max", "rms", "fp"):
            u = f"({unit})²/Hz" if stat == "fp" else unit
            cells = []
            for r in rows:
                v = r[ind][stat]
                red = j["reduction_percent"][load].get(r["controller"], {}).get(ind, {}).get(stat)
                cells.append(f"{v:.3g}" + ("" if red is None else f" (↓{red:.1f}%)"))
            print(f"| {ind} {stat} ({u}) | " + " | ".join(cells) + " |")
    print("| force max (N) | " + " | ".join(f"{r['force']['max']:.0f}" for r in rows) + " |")
    print("| force RMS (N) | " + " | ".join(f"{r['force']['rms']:.1f}" for r in rows) + " |")
    print("| power (W) | " + " | ".join(f"{r['power_w']:.2f}" for r in rows) + " |")
    print("| floor ride A95 pk-pk (m/s²) | " +
          " | ".join(f"{r['ride_quality']['floor']['a95_pk_pk']:.4f}" for r in rows) + " |\n")

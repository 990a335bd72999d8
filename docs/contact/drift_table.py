#!/usr/bin/env python3
"""Markdown table of run_drift.sh's runs: the wall impulse over m v at 1.5,
2 and 3 L/v after first contact, what arrives from 1.5 to 3 L/v and from
2 to 3 L/v (% of m v), the impulse past m v at the end, and the artificial
viscosity's heat (% of the initial kinetic energy), from each run's
summary.json and history.csv.
  python3 drift_table.py RUNS > drift.md"""
import csv
import json
import sys
from pathlib import Path

VARIANTS = ["shipped", "no_thermal_pressure", "no_tension", "half_av"]


def impulses(run, fractions):
    """The wall impulse over m v at each fraction of L/v after first contact and at the end, and the AV
    heat at the end over the initial total energy (all kinetic: the projectiles start cold)."""
    s = json.loads((run / "summary.json").read_text())
    rows = csv.DictReader(line for line in open(run / "history.csv") if not line.startswith("#"))
    speed = s["momentum_Ns"] / s["mass_kg"]
    times = [s["first_contact_s"] + f * s["bodies"][0]["length_m"] / speed for f in fractions]
    found, impulse, first = [], 0.0, None
    for r in rows:
        while len(found) < len(times) and float(r["time_s"]) >= times[len(found)]:
            found.append(impulse)
        impulse += float(r["force_N"]) * float(r["dt_s"])
        if first is None:
            first = float(r["total_J"])
    found += [impulse] * (len(times) - len(found))
    heat = float(r["viscous_heat_J"]) / first
    return [x / s["momentum_Ns"] for x in found] + [impulse / s["momentum_Ns"]], heat


runs = Path(sys.argv[1])
print("# Impulse after the hit: probes\n")
print("Written by `docs/contact/drift_table.py` from the runs of `run_drift.sh` (impulse over m v at 1.5, 2 and 3 L/v "
      "after first contact; drift in % of m v; AV heat in % of the initial kinetic energy).\n")
print("| run | I(1.5 L/v) | I(2 L/v) | I(3 L/v) | drift 1.5 -> 3 L/v | drift 2 -> 3 L/v | past m v at 3 L/v | AV heat |")
print("|---|---:|---:|---:|---:|---:|---:|---:|")
for s in ["c1_8mm", "c2_2mm"]:
    for v in VARIANTS:
        run = runs / f"{s}_{v}"
        if not (run / "summary.json").exists():
            continue
        (a, b, c, _), heat = impulses(run, [1.5, 2.0, 3.0])
        print(f"| {s}_{v} | {a:.4f} | {b:.4f} | {c:.4f} | {100 * (c - a):+.2f} | {100 * (c - b):+.2f} | "
              f"{100 * (c - 1):+.2f} | {100 * heat:.1f} |")

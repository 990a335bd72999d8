#!/usr/bin/python3
"""C6 at two hail pitches (run_c6_pitch.sh): one table row per run.

usage: pitch_table.py OUT.md PITCH_MM=RUNDIR [PITCH_MM=RUNDIR ...]

Reads each run's summary.json: the rule probe "inlet" (core, bypass and
core fraction of what crossed the plane by the end), the other probes'
core fractions (splitter -10/+10%, plane 0.15/0.35 m), the sum and the
largest of the blade impulses, the eroded blade mass, the energy error and
the cost. The impact height comes from the run folder's name (h020 = 0.2 m).
"""
import json
import sys
from pathlib import Path

HAIL_KG = 0.294  # two 6.8 cm spheres, docs/fragments/README.md


def fraction(p):
    crossed = p["core_kg"] + p["bypass_kg"]
    return 100.0 * p["core_kg"] / crossed if crossed > 0 else float("nan")


def row(pitch, run):
    s = json.loads((run / "summary.json").read_text())
    probes = s["ingestion_probes"]
    inlet = probes["inlet"]
    others = " / ".join(f"{fraction(p):.1f}" for name, p in probes.items() if name != "inlet")
    impulses = [part["impulse_Ns"] for part in s["shells"]]
    eroded = sum(part["eroded_mass_kg"] for part in s["shells"])
    particles = sum(b["particles"] for b in s["bodies"])
    height = int(run.name[1:]) / 100.0
    return (f"| {height:.1f} m | {pitch} mm | {particles:,} | {inlet['core_kg']:.4f} | {inlet['bypass_kg']:.4f} | "
            f"{100.0 * (inlet['core_kg'] + inlet['bypass_kg']) / HAIL_KG:.1f}% | **{fraction(inlet):.1f}%** | {others} | "
            f"{sum(impulses):.2f} | {max(impulses):.2f} | {1000.0 * eroded:.0f} | "
            f"{100.0 * s['energy_error_max']:.2f}% | {s['steps']:,} | {s['wall_s']:.0f} |")


def main():
    out = Path(sys.argv[1])
    rows, others = [], []
    for arg in sys.argv[2:]:
        pitch, run = arg.split("=", 1)
        rows.append((Path(run).name, float(pitch), row(pitch, Path(run))))
        summary = json.loads((Path(run) / "summary.json").read_text())
        others = [name for name in summary["ingestion_probes"] if name != "inlet"]
    rows.sort(key=lambda r: (r[0], -r[1]))
    lines = [
        "# C6 at two hail pitches",
        "",
        "Written by `docs/fragments/pitch_table.py` from the runs of `run_c6_pitch.sh` "
        "(`fan_hail.toml`, 4 ms, 2 threads). Probe `inlet` is the rule's (splitter 0.663 m, "
        f"plane 0.25 m behind the hub centre); the other probes' core fractions in the order "
        f"{' / '.join(others)}. Blade impulses: the normal impulse of each "
        "blade's contact over the run.",
        "",
        "| height | pitch | particles | core kg | bypass kg | crossed / hail mass | core fraction | "
        "other probes' core fractions % | sum of blade impulses N s | largest blade impulse N s | "
        "eroded blade mass g | energy error max | steps | wall s |",
        "|---|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|",
    ]
    lines += [r[2] for r in rows]
    out.write_text("\n".join(lines) + "\n")
    print(out.read_text())


if __name__ == "__main__":
    main()

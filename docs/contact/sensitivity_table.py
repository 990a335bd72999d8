#!/usr/bin/env python3
"""Markdown table of the contact sensitivity runs (run_sensitivity.sh):
raw, 10 us and filtered peaks, wall-disc pressure, impulse at the end and
its drift after the hit, the energy budget (docs/contact/README.md "Energy
budget": the springs' largest stored energy, the damper's loss, the AV
heat, what the time-step springs gained from their k changing, the
contact's unbooked work) and its error, from each run's summary.json and history.csv, then
how far each knob moves the figures from the shipped scene, as a table and
as RUNS/../sensitivity.png."""
import csv
import json
import sys
from pathlib import Path

runs = Path(sys.argv[1])


def impulse_drift(run, summary):
    """The impulse at 1.5 L/v after first contact over m v, and the impulse from then to the end (3 L/v in
    run_sensitivity.sh) over m v (C1: L/v = 1.06 ms, C2: 0.28 ms): what arrives once the projectile is spent."""
    rows = list(csv.DictReader(line for line in open(run / "history.csv") if not line.startswith("#")))
    body = summary["bodies"][0]
    speed = summary["momentum_Ns"] / summary["mass_kg"]
    t_hit = summary["first_contact_s"] + 1.5 * body["length_m"] / speed
    impulse, at_hit = 0.0, None
    for r in rows:
        if at_hit is None and float(r["time_s"]) >= t_hit:
            at_hit = impulse
        impulse += float(r["force_N"]) * float(r["dt_s"])
    at_hit = impulse if at_hit is None else at_hit
    return at_hit / summary["momentum_Ns"], (impulse - at_hit) / summary["momentum_Ns"]


VARIANTS = ["shipped", "damping_0", "damping_0.1", "sf_0.25", "sf_1", "fixed", "fixed_damping_0", "fixed_sf_0.25",
            "fixed_sf_1", "particles"]
SETS = ["c1_8mm", "c1_6mm", "c2_2mm", "c2_1mm"]


def order(run):
    name = run.name
    s = next((k for k, x in enumerate(SETS) if name.startswith(x + "_")), len(SETS))
    v = name[len(SETS[s]) + 1:] if s < len(SETS) else name
    return s, VARIANTS.index(v) if v in VARIANTS else len(VARIANTS), name


print("| run | raw peak kN | 10 us peak kN | filtered peak kN | disc pressure MPa | impulse / m v "
      "| impulse at 1.5 L/v / m v | drift 1.5 -> 3 L/v, % of m v | spring max, % of KE0 | damper, % of KE0 | AV heat, % of KE0 "
      "| time-step spring gain, % of KE0 | contact unbooked, % of KE0 | energy error % |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for run in sorted((p for p in runs.iterdir() if (p / "summary.json").exists()), key=order):
    s = json.load(open(run / "summary.json"))
    filtered = s.get("peak_force_filtered_N")
    filtered_text = f"{filtered / 1e3:.1f}" if filtered is not None else "-"
    e = s["energy_final_J"]
    ke0 = 0.5 * s["momentum_Ns"] ** 2 / s["mass_kg"]  # the projectile's kinetic energy at t = 0
    budget = [100 * s["contact_spring_max_J"] / ke0, 100 * e["contact_damper"] / ke0, 100 * e["viscous_heat"] / ke0,
              100 * e["contact_stiffening"] / ke0, 100 * e["contact_unbooked"] / ke0]
    print(f"| {run.name} | {s['peak_force_N'] / 1e3:.1f} | {s['peak_force_windowed_N'] / 1e3:.1f} | {filtered_text} | "
          f"{s['max_wall_pressure_Pa'] / 1e6:.1f} | {s['impulse_Ns'] / s['momentum_Ns']:.4f} | "
          "{:.4f} | {:.2f} | ".format(*(lambda a, d: (a, 100 * d))(*impulse_drift(run, s))) + " | ".join(f"{b:.2f}" for b in budget) +
          f" | {100 * s['energy_error']:.2f} |")

# How far each knob moves the figures from the shipped scene at the same pitch.
print()
print("Change from the shipped scene at the same pitch, % (10 us / filtered peak / disc pressure):")
print()
print("| variant | " + " | ".join(SETS) + " |")
print("|---|" + "---:|" * len(SETS))
shipped = {}
moved = {}
for run in (p for p in runs.iterdir() if (p / "summary.json").exists()):
    s_index, v_index, _ = order(run)
    if s_index >= len(SETS) or v_index >= len(VARIANTS):
        continue
    s = json.load(open(run / "summary.json"))
    figures = (s["peak_force_windowed_N"], s["peak_force_filtered_N"], s["max_wall_pressure_Pa"])
    (shipped if VARIANTS[v_index] == "shipped" else moved)[(SETS[s_index], VARIANTS[v_index])] = figures
for variant in VARIANTS[1:]:
    cells = []
    for case in SETS:
        base, this = shipped.get((case, "shipped")), moved.get((case, variant))
        cells.append(" / ".join(f"{100 * (b - a) / a:+.0f}" for a, b in zip(base, this)) if base and this else "-")
    print(f"| {variant} | " + " | ".join(cells) + " |")

# The same changes as a plot (sensitivity.png beside the table), when matplotlib is there.
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(0)
labels = ("10 us peak", "filtered peak", "disc pressure")
fig, axes = plt.subplots(1, 3, figsize=(15, 5), sharey=True)
variants = VARIANTS[1:]
width = 0.8 / len(SETS)
for k, (ax, label) in enumerate(zip(axes, labels)):
    for j, case in enumerate(SETS):
        base = shipped.get((case, "shipped"))
        values = [100 * (moved[(case, v)][k] - base[k]) / base[k] if base and (case, v) in moved else 0.0
                  for v in variants]
        ax.barh([i + (j - (len(SETS) - 1) / 2) * width for i in range(len(variants))], values, height=width,
                label=case)
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_title(label)
    ax.set_xlabel("change from the shipped scene, %")
    ax.set_xscale("symlog", linthresh=10)
    ax.grid(axis="x", alpha=0.3)
axes[0].set_yticks(range(len(variants)))
axes[0].set_yticklabels(variants)
axes[0].invert_yaxis()
axes[0].legend(fontsize=8)
fig.suptitle("How far each contact knob moves C1 and C2 (one knob at a time, docs/contact/run_sensitivity.sh)")
fig.tight_layout()
fig.savefig(runs.parent / "sensitivity.png", dpi=110)  # beside RUNS: docs/contact/

"""Table and plot of the C2 ice-peak study (run_ice_peak.sh).

  python3 ice_peak_table.py RUNS OUT
      reads RUNS/<variant>_<pitch>/{summary.json, history.csv} and writes
      OUT.md (one row per run, one line per variant with its observed
      order and GCI21 on the three finest pitches, Celik et al. 2008 as in
      docs/physics.md section 8) and OUT.png (matplotlib, when present).

Per run: the filtered (25.6 kHz) and raw peaks; the spike impulse, the
force integrated over the first 5 us after first contact; and the force
between 5 and 40 us after contact as a fraction of the steady-flow force
rho v^2 A of the cylinder (what the wall sees once the shock has been
released and the ice flows along the plate).
"""
import csv
import json
import math
import os
import sys

DIAMETER, LENGTH = 17.5e-3, 42.2e-3  # m, docs/cases.md C2
AREA = math.pi / 4 * DIAMETER**2
SPIKE_END, FLOW_END = 5e-6, 40e-6  # s after first contact


def read(run):
    s = json.load(open(os.path.join(run, "summary.json")))
    with open(os.path.join(run, "history.csv")) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    t0 = s["first_contact_s"]
    spike = flow = 0.0
    for r in rows:
        t, dt, force = float(r["time_s"]) - t0, float(r["dt_s"]), float(r["force_N"])
        if 0.0 <= t < SPIKE_END:
            spike += force * dt
        elif SPIKE_END <= t < FLOW_END:
            flow += force * dt
    rho = s["mass_kg"] / (AREA * LENGTH)
    speed = s["momentum_Ns"] / s["mass_kg"]
    steady = rho * speed**2 * AREA
    return {
        "pitch_mm": s["pitch_m"] * 1e3, "particles": s["particles"], "steps": s["steps"], "cpu_s": s["cpu_s"],
        "raw_kN": s["peak_force_N"] / 1e3, "filtered_kN": s["peak_force_filtered_N"] / 1e3,
        "spike_mNs": spike * 1e3, "flow_fraction": flow / (steady * (FLOW_END - SPIKE_END)),
        "disc_MPa": s["max_wall_pressure_Pa"] / 1e6, "tension_clips": s.get("tension_clips", 0),
    }


def observed_order(f1, f2, f3, r21, r32):
    """The observed order of Celik et al. 2008 (docs/physics.md §8) by fixed-point iteration; f1 finest."""
    e21, e32 = f2 - f1, f3 - f2
    if e21 == 0 or e32 == 0 or e32 / e21 <= 0:
        return None  # oscillatory or exact: no order
    s = 1.0
    p = abs(math.log(abs(e32 / e21))) / math.log(r21)
    for _ in range(200):
        q = math.log((r21**p - s) / (r32**p - s))
        p = abs(math.log(abs(e32 / e21)) + q) / math.log(r21)
    return p


def main(runs_dir, out):
    by_variant = {}
    for d in sorted(os.listdir(runs_dir)):
        path = os.path.join(runs_dir, d)
        if not os.path.exists(os.path.join(path, "summary.json")):
            continue
        variant = d.rsplit("_", 1)[0]
        by_variant.setdefault(variant, []).append(read(path))
    order = ["shipped", "damping_0", "gap_0.5mm", "av_half", "cfl_0.1", "cutoff_0", "cutoff_50", "particles", "h_1.5"]
    variants = sorted(by_variant, key=lambda v: order.index(v) if v in order else len(order))
    md = ["| variant | pitch mm | particles | steps | CPU s | raw peak kN | filtered peak kN | spike impulse 0-5 us mN s "
          "| force 5-40 us / rho v^2 A | largest disc pressure MPa |",
          "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    summary = ["| variant | filtered peak kN, 2 mm to the finest pitch | change between the two finest | observed order "
               "(three finest) | GCI21 (finest) |", "|---|---|---:|---:|---:|"]
    for v in variants:
        runs = sorted(by_variant[v], key=lambda r: -r["pitch_mm"])
        for r in runs:
            md.append(f"| {v} | {r['pitch_mm']:g} | {r['particles']:,} | {r['steps']:,} | {r['cpu_s']:.1f} | "
                      f"{r['raw_kN']:.1f} | {r['filtered_kN']:.2f} | {r['spike_mNs']:.1f} | {r['flow_fraction']:.2f} | "
                      f"{r['disc_MPa']:.0f} |")
        peaks = [r["filtered_kN"] for r in runs]
        line = f"| {v} | {' / '.join(f'{x:.2f}' for x in peaks)} |"
        if len(runs) >= 3:
            f3, f2, f1 = peaks[-3:]
            h3, h2, h1 = (r["pitch_mm"] for r in runs[-3:])
            p = observed_order(f1, f2, f3, h2 / h1, h3 / h2)
            change = 100 * (f1 - f2) / f2
            if p is None:
                line += f" {change:+.1f}% | not monotone | - |"
            else:
                gci = 1.25 * abs((f1 - f2) / f1) / ((h2 / h1)**p - 1)
                line += f" {change:+.1f}% | {p:.2f} | {100 * gci:.1f}% |"
        else:
            line += " - | - | - |"
        summary.append(line)
    with open(out + ".md", "w") as f:
        f.write("\n".join(summary) + "\n\n" + "\n".join(md) + "\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    for v in variants:
        runs = sorted(by_variant[v], key=lambda r: -r["pitch_mm"])
        h = [r["pitch_mm"] for r in runs]
        ax[0].plot(h, [r["filtered_kN"] for r in runs], "o-", label=v)
        ax[1].plot(h, [r["spike_mNs"] for r in runs], "o-", label=v)
        ax[2].plot(h, [r["flow_fraction"] for r in runs], "o-", label=v)
    for a, label in zip(ax, ["filtered peak (25.6 kHz), kN", "spike impulse, first 5 us, mN s",
                             "force 5-40 us / rho v^2 A"]):
        a.set_xlabel("pitch, mm")
        a.set_ylabel(label)
        a.invert_xaxis()
        a.grid(alpha=0.3)
    ax[0].legend(fontsize=8)
    fig.suptitle("C2, Grueneisen ice at 152.4 m/s on a rigid plate: one knob at a time")
    fig.tight_layout()
    fig.savefig(out + ".png", dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])

#!/usr/bin/env python3
"""Where the momentum past m v is at the end of run_drift.sh's runs (3 L/v
after first contact): the projectile's momentum along the plate's normal
(away from the plate positive, in % of m v) by particle layer above the
plate (in pitches, from each run's last snapshot) and by distance from the
impact axis, with each layer's share of the mass, mean normal velocity and
mean pressure. The wall impulse is m v plus this momentum (the plate is
the only external force), so the table says which material carries the
impulse past m v. The plate is z = 0 and the projectile flies along -z.
  python3 sheet_momentum.py RUNS > sheet.md"""
import json
import sys
from pathlib import Path

import h5py
import numpy as np

RUNS = ["c1_8mm_shipped", "c1_8mm_no_tension", "c1_8mm_half_av", "c2_2mm_shipped", "c2_2mm_no_tension",
        "c2_2mm_half_av"]
LAYERS = [(0, 1), (1, 2), (2, 4), (4, np.inf)]  # pitches above the plate


def last_snapshot(run):
    f = h5py.File(run / "particles.h5", "r")
    g = f[sorted(f.keys())[-1]]
    return g.attrs["time"], g["position"][:], g["velocity"][:], g["mass"][:], g["pressure"][:]


def rows(run):
    s = json.loads((run / "summary.json").read_text())
    pitch = s["bodies"][0]["pitch_m"]
    diameter = s["bodies"][0]["diameter_m"]
    mv = abs(s["momentum_Ns"])
    t, x, v, m, p = last_snapshot(run)
    z, r = x[:, 2], np.hypot(x[:, 0], x[:, 1])
    out = []
    for lo, hi in LAYERS:
        sel = (z >= lo * pitch) & (z < hi * pitch)
        if not sel.any():
            continue
        out.append((f"{lo}-{hi if np.isfinite(hi) else ''} pitch", m[sel].sum() / m.sum(),
                    100 * (m[sel] * v[sel, 2]).sum() / mv, v[sel, 2].mean(), p[sel].mean() / 1e6))
    radial = []
    for lo, hi in [(0, 1), (1, 2), (2, 3), (3, np.inf)]:  # projectile diameters from the axis
        sel = (r >= lo * diameter) & (r < hi * diameter)
        radial.append(100 * (m[sel] * v[sel, 2]).sum() / mv)
    total = 100 * (m * v[:, 2]).sum() / mv
    return t, out, radial, total


def main(root):
    root = Path(root)
    print("# The momentum past m v at 3 L/v: which material carries it\n")
    print("Written by `docs/contact/sheet_momentum.py` from the last snapshots of `run_drift.sh`'s runs "
          "(3 L/v after first contact). Momentum along the plate's normal, away from the plate positive, "
          "in % of m v (the wall impulse is m v plus it); layers in pitches above the plate; mean normal "
          "velocity in m/s and mean pressure in MPa of each layer.\n")
    print("| run | layer | mass share | momentum, % of m v | mean v_n m/s | mean p MPa |")
    print("|---|---|---:|---:|---:|---:|")
    radial_rows = []
    for name in RUNS:
        run = root / name
        if not (run / "particles.h5").exists():
            continue
        t, layers, radial, total = rows(run)
        for label, share, momentum, vz, p in layers:
            print(f"| {name} | {label} | {share:.3f} | {momentum:+.2f} | {vz:+.2f} | {p:+.2f} |")
        print(f"| {name} | all (t = {1e3 * t:.2f} ms) | 1.000 | {total:+.2f} | | |")
        radial_rows.append((name, radial, total))
    print("\nThe same momentum by distance from the impact axis, in projectile diameters D:\n")
    print("| run | 0-1 D | 1-2 D | 2-3 D | beyond 3 D | all |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, radial, total in radial_rows:
        print(f"| {name} | " + " | ".join(f"{x:+.2f}" for x in radial) + f" | {total:+.2f} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "docs/contact/runs_drift")

#!/usr/bin/python3
"""Sum of the C5 blades' normalised impulses against the incidence of the
bird's relative velocity on the turning blade face (docs/fan/README.md,
"Incidence").

usage: plot_incidence.py OUT.png OUT.md LABEL=H:RUNDIR[,H:RUNDIR ...] [LABEL=...]
       H: impact height above the root (m)

The incidence delta is measured, not assumed: the twist of fan_1's
spanwise node row nearest the impact radius r at the start of the run
(shells.h5, the preloaded blade), minus the face-normal twist
atan(V_p / (Omega r)) of Eq. 9. delta > 0: the chord turned towards the
plane of rotation (the slice slides towards the leading edge and leaves
upstream); delta < 0: towards the relative velocity, as a fan blade's chord
(it slides towards the trailing edge). The frictionless ideal is
m v_r cos(delta).
"""
import json
import math
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from plot_twist import R_ROOT, R_TIP, row_twist  # noqa: E402

BIRD_MASS, BIRD_SPEED, OMEGA = 2.5, 92.0, 226.8  # docs/cases.md C5


def measure(height, run):
    r_hit = R_ROOT + height
    with h5py.File(f"{run}/shells.h5") as f:
        x = f["snapshot_000000"]["fan_1"]["position"][:]
    r, twist = row_twist(x, round((R_TIP - R_ROOT) / 0.025) + 1)
    k = int(np.argmin(abs(r - r_hit)))
    delta = twist[k] - math.degrees(math.atan(BIRD_SPEED / (OMEGA * r_hit)))
    s = json.load(open(f"{run}/summary.json"))
    mvr = BIRD_MASS * math.hypot(BIRD_SPEED, OMEGA * r_hit)
    total = sum(p["impulse_Ns"] for p in s["shells"]) / mvr
    return delta, total


def main(png, md, groups):
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    markers = {0.3: "o", 0.5: "s", 0.75: "^"}
    rows = []
    for g in groups:
        label, runs = g.split("=", 1)
        pts = []
        for item in runs.split(","):
            h, run = item.split(":", 1)
            d, total = measure(float(h), run)
            pts.append((float(h), d, total))
            rows.append((label, float(h), d, total))
        line, = ax.plot([p[1] for p in pts], [100 * p[2] for p in pts], "-", lw=0.8, alpha=0.6)
        for h, d, total in pts:
            ax.plot(d, 100 * total, markers[h], color=line.get_color(), ms=7)
        line.set_label(label)
    d = np.linspace(-20, 25, 50)
    ax.plot(d, 100 * np.cos(np.radians(d)), "k:", label=r"$\cos\delta$ (stopped, frictionless)")
    ax.axhspan(90, 110, color="0.9", zorder=0, label="1 within 10%")
    for h, m in markers.items():
        ax.plot([], [], m, color="0.3", label=f"{h} m")
    ax.set_xlabel(r"incidence $\delta$ at the impact radius (deg)")
    ax.set_ylabel(r"sum of blade impulses / $m v_r$ (%)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=130)
    with open(md, "w") as f:
        f.write("| blade | height (m) | incidence delta (deg) | sum of normal impulses / m v_r |\n|---|---|---|---|\n")
        for label, h, d, total in rows:
            f.write(f"| {label} | {h:.2f} | {d:+.1f} | {100 * total:.1f}% |\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3:])

#!/usr/bin/python3
"""Twist of the C5 blade along its span (docs/fan/README.md, "The blade's
running twist"): requested, manufactured and turning, from finished runs.

usage: plot_twist.py OUT.png ROOT TIP LABEL=RUNDIR[:PRELOAD.h5] [LABEL=RUNDIR[:PRELOAD.h5] ...]

ROOT, TIP: the scene's twist_root / twist_tip (degrees). For each run the
turning twist of blade fan_1 at the start (shells.h5, first snapshot) is
drawn; with a preload file written for twist_shape = "running" its
manufactured twist too (ROOT..TIP plus the file's twist_correction).
Twist is the angle from the fan axis of the leading-to-trailing-edge line
of each spanwise node row (as shells::blade_row_twist_deg).
"""
import math
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

R_ROOT, R_TIP = 0.42, 1.42  # m
OMEGA, BIRD_SPEED = 226.8, 92.0  # rad/s, m/s (docs/cases.md C5)


def row_twist(x, rows):
    """Twist (deg) and radius of each node row of the blade grid (rows x per-row)."""
    x = x.reshape(rows, -1, 3)
    le, te = x[:, 0], x[:, -1]
    mid = 0.5 * (le + te)
    radial = mid.copy()
    radial[:, 2] = 0.0
    r = np.linalg.norm(radial, axis=1)
    radial /= r[:, None]
    tangential = np.cross([0.0, 0.0, 1.0], radial)
    chord = te - le
    return r, np.degrees(np.arctan2((chord * tangential).sum(1), chord[:, 2]))


def main(out, root, tip, runs):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    r = np.linspace(R_ROOT, R_TIP, 50)
    ax.plot(r, root + (tip - root) * (r - R_ROOT) / (R_TIP - R_ROOT), "k-", lw=2, label="requested (scene keys)")
    ax.plot(r, np.degrees(np.arctan(BIRD_SPEED / (OMEGA * r))), "k:", label="face normal to $v_r$ (Eq. 9)")
    for spec in runs:
        label, rest = spec.split("=", 1)
        run, _, preload = rest.partition(":")
        with h5py.File(f"{run}/shells.h5") as f:
            s = f["snapshot_000000"]["fan_1"]
            x = s["position"][:]
            n_rows = round((R_TIP - R_ROOT) / 0.025) + 1  # the scene's 25 mm elements
        rr, running = row_twist(x, n_rows)
        line, = ax.plot(rr, running, "o-", ms=3, label=f"{label}: turning")
        if preload:
            with h5py.File(preload) as f:
                correction = f["twist_correction"][:].ravel()
            cold = root + (tip - root) * np.linspace(0, 1, correction.size) + correction
            ax.plot(np.linspace(R_ROOT, R_TIP, correction.size), cold, "--", color=line.get_color(),
                    label=f"{label}: manufactured")
    for h in (0.3, 0.5, 0.75):
        ax.axvline(R_ROOT + h, color="0.8", lw=0.8, zorder=0)
    ax.set_xlabel("radius (m)")
    ax.set_ylabel("twist: chord angle from the axis (deg)")
    ax.set_title("C5 blade at 226.8 rad/s after its centrifugal preload")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=130)


if __name__ == "__main__":
    a = sys.argv
    main(a[1], float(a[2]), float(a[3]), a[4:])

#!/usr/bin/python3
"""The bird seen from the blades: particles of a C5 run unwrapped onto the
cylinder r = r_root + height, in the frame turning with the fan
(circumferential distance r theta, axial position), with the blade chords at
that radius, coloured by the velocity change along the blade normal.

usage: plot_blade_frame.py OUT.png HEIGHT LABEL=RUNDIR:TWIST_ROOT:TWIST_TIP [...]
       one row of snapshots per run, e.g.
       plot_blade_frame.py docs/fan/blade_frame_075.png 0.75 \\
           "setting of the scene=runs/fan/h075:34:5.7" \\
           "turned 10 deg the other way=runs/fan/h075_face:44:15.7"
"""
import math
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

OMEGA, V_P, R_ROOT, R_TIP, BLADES = 226.8, 92.0, 0.42, 1.42, 18  # docs/cases.md C5
CHORD_ROOT, CHORD_TIP = 0.2, 0.3
TIMES_MS = [0.5, 1.5, 2.5, 4.0, 6.0, 9.0]


def main(argv):
    if len(argv) < 4:
        sys.exit(__doc__)
    out, height = argv[1], float(argv[2])
    runs = []
    for arg in argv[3:]:
        label, spec = arg.split("=", 1)
        run, tr, tt = spec.rsplit(":", 2)
        runs.append((label, run, float(tr), float(tt)))
    r0 = R_ROOT + height
    v = height / (R_TIP - R_ROOT)
    chord = CHORD_ROOT + v * (CHORD_TIP - CHORD_ROOT)
    v_r = math.hypot(V_P, OMEGA * r0)
    pitch = 2.0 * math.pi * r0 / BLADES
    fig, axes = plt.subplots(len(TIMES_MS), len(runs), figsize=(5.2 * len(runs), 1.55 * len(TIMES_MS) + 1.0),
                             squeeze=False, sharex=True, sharey=True)
    for col, (label, run, tr, tt) in enumerate(runs):
        phi = math.radians(tr + v * (tt - tr))
        n_t, n_z = math.cos(phi), -math.sin(phi)  # pressure-face normal in (circumferential, axial)
        with h5py.File(f"{run}/particles.h5", "r") as f:
            snaps = sorted(k for k in f if k.startswith("snapshot"))
            times = np.array([f[k].attrs["time"] for k in snaps])
            for row, t_ms in enumerate(TIMES_MS):
                ax = axes[row][col]
                s = f[snaps[int(np.argmin(abs(times - 1e-3 * t_ms)))]]
                x, vel, t = s["position"][()], s["velocity"][()], s.attrs["time"]
                theta = np.arctan2(x[:, 1], x[:, 0])
                e_t = np.stack([-np.sin(theta), np.cos(theta)], axis=1)
                dv_t = (vel[:, :2] * e_t).sum(axis=1)  # the bird starts with no circumferential velocity
                dv_n = (dv_t * n_t + (vel[:, 2] - V_P) * n_z) / v_r
                # blade frame: blade 1 was at theta = 0 at t = 0
                turned = (theta - OMEGA * t + math.pi) % (2.0 * math.pi) - math.pi
                sc = ax.scatter(turned * r0, x[:, 2], c=dv_n, s=1.5, cmap="viridis", vmin=0.0, vmax=1.0)
                for k in range(-8, 2):
                    c = k * pitch
                    ax.plot([c - 0.5 * chord * math.sin(phi), c + 0.5 * chord * math.sin(phi)],
                            [-0.5 * chord * math.cos(phi), 0.5 * chord * math.cos(phi)], "k-", lw=1.5)
                ax.set_xlim(-1.9, 0.35)
                ax.set_ylim(-0.45, 0.25)
                ax.set_aspect("equal")
                ax.text(0.01, 0.95, f"{1e3 * t:.1f} ms", transform=ax.transAxes, fontsize=7, va="top")
                ax.tick_params(labelsize=6)
                if row == 0:
                    ax.set_title(label, fontsize=8)
                if col == 0:
                    ax.set_ylabel("axial (m)", fontsize=7)
                if row == len(TIMES_MS) - 1:
                    ax.set_xlabel("r theta in the fan frame (m)", fontsize=7)
    fig.colorbar(sc, ax=axes, shrink=0.5, label="velocity change along the blade normal / v_r")
    fig.suptitle(f"C5 bird at {height:.2f} m above the root, seen from the turning fan: it moves up and to the\n"
                 "left at v_r; black: blade chords at that radius, leading edges below", fontsize=8)
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv)

#!/usr/bin/env python3
"""Force-time plot of a foisph run directory: RUNDIR/history.csv -> RUNDIR/force.png.

Plots the total wall force (raw) and, when the run wrote one, the
zero-phase low-pass filtered force (force_filtered.csv, the series the
summary's filtered peak is read from).
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def read_history(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}


def main(run_dir):
    run = Path(run_dir)
    h = read_history(run / "history.csv")
    summary = json.loads((run / "summary.json").read_text()) if (run / "summary.json").exists() else {}
    t_ms = h["time_s"] * 1e3
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t_ms, h["force_N"] / 1e3, lw=0.6, color="0.6", label="raw")
    cutoff = summary.get("filter_cutoff_Hz", 0.0)
    if (run / "force_filtered.csv").exists():
        f = read_history(run / "force_filtered.csv")
        ax.plot(f["time_s"] * 1e3, f["force_filtered_N"] / 1e3, lw=1.5, color="C0",
                label=f"filtered {cutoff / 1e3:g} kHz")
    ax.set_xlabel("time (ms)")
    ax.set_ylabel("wall force (kN)")
    title = summary.get("name", run.name)
    if "impulse_Ns" in summary:
        title += f"  impulse {summary['impulse_Ns']:.1f} N s, {summary.get('particles', 0)} particles"
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(run / "force.png", dpi=120)


if __name__ == "__main__":
    main(sys.argv[1])

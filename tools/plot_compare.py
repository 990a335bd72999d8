#!/usr/bin/env python3
"""Profiles against an exact solution: reads DIR/compare.csv (bin means,
written by `foisph compare`) and DIR/compare_exact.csv (the exact curve on a
fine grid) and writes DIR/compare.png: density, velocity and pressure, the
SPH bin means as markers, the exact solution as a line. The '#' lines of
compare.csv (snapshot, exact solution, L1 errors) become the caption.
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        lines = f.read().splitlines()
    comments = [line[1:].strip() for line in lines if line.startswith("#")]
    rows = list(csv.DictReader(line for line in lines if line.strip() and not line.startswith("#")))
    return comments, rows


def column(rows, name):
    return [float(r[name]) for r in rows]


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_compare.py DIR  (DIR/compare.csv from `foisph compare`)")
    directory = Path(sys.argv[1])
    comments, bins = read(directory / "compare.csv")
    _, exact = read(directory / "compare_exact.csv")
    if not bins:
        sys.exit(f"{directory / 'compare.csv'}: no bins")
    coordinate = "r" if "r" in bins[0] else "x"
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.8))
    for ax, field, label in zip(axes, ("rho", "u", "p"), ("density", "velocity", "pressure")):
        ax.plot(column(exact, coordinate), column(exact, field), "k-", lw=1.2, label="exact")
        ax.plot(column(bins, coordinate), column(bins, field + "_sph"), "o", ms=3, color="tab:red",
                label="SPH (mass-weighted bin mean)")
        ax.set_xlabel(coordinate)
        ax.set_ylabel(field)
        ax.set_title(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    caption = "\n".join(c for c in comments if not c.startswith("exact:"))
    fig.text(0.01, 0.01, caption, fontsize=7, family="monospace", va="bottom")
    fig.tight_layout(rect=(0, 0.04 + 0.025 * len(comments), 1, 1))
    fig.savefig(directory / "compare.png", dpi=120)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Error against cost for a pitch sweep: reads DIR/convergence.csv (written
by `foisph converge`) and writes DIR/convergence.png.

Left: L2 norm (Eq. 58) between each run and the next finer one, against the
coarser run's wall time. Right: GCI21 and GCI32 (Celik et al. 2008) of the
peak force for each consecutive triple, against the wall time of the run
each estimates (GCI21: the finest of the triple, GCI32: the middle one).
Both log-log; the production pitch (column `production` = 1) is marked.
"""
import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        lines = (line for line in f if line.strip() and not line.lstrip().startswith("#"))
        return [{k: float(v) if v not in ("", "nan") else math.nan for k, v in row.items()}
                for row in csv.DictReader(lines)]


def positive(x):
    return x is not None and math.isfinite(x) and x > 0


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_convergence.py DIR  (DIR/convergence.csv from `foisph converge`)")
    directory = Path(sys.argv[1])
    rows = read_rows(directory / "convergence.csv")
    if not rows:
        sys.exit(f"{directory / 'convergence.csv'}: no runs")

    fig, (ax_l2, ax_gci) = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)

    pts = [(r["wall_s"], r["l2_to_finer_N"], r["pitch_m"]) for r in rows
           if positive(r["wall_s"]) and positive(r["l2_to_finer_N"])]
    if pts:
        ax_l2.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", color="tab:blue")
        for w, e, h in pts:
            ax_l2.annotate(f"{h * 1e3:g} mm", (w, e), textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax_l2.set_xlabel("wall time of the coarser run [s]")
    ax_l2.set_ylabel("L2 to the next finer run [N]")
    ax_l2.set_title("L2 norm between successive pitches (Eq. 58)")

    # Each GCI is the error estimate of one run: GCI21 of the triple's finest
    # run, GCI32 of its middle run (the row before, rows run coarse → fine).
    for key, offset, style, label in (("gci21_pct", 0, "o-", "GCI21 (finest run of the triple)"),
                                      ("gci32_pct", 1, "s--", "GCI32 (middle run of the triple)")):
        pts = []
        for i, r in enumerate(rows):
            if i - offset >= 0 and positive(r[key]) and positive(rows[i - offset]["wall_s"]):
                pts.append((rows[i - offset]["wall_s"], r[key], rows[i - offset]["pitch_m"]))
        if pts:
            ax_gci.loglog([p[0] for p in pts], [p[1] for p in pts], style, label=label)
            for w, e, h in pts:
                ax_gci.annotate(f"{h * 1e3:g} mm", (w, e), textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax_gci.set_xlabel("wall time of the run the estimate belongs to [s]")
    ax_gci.set_ylabel("GCI of the peak force [%]")
    ax_gci.set_title("Grid convergence index (Celik et al. 2008)")
    if ax_gci.get_legend_handles_labels()[0]:
        ax_gci.legend()

    for r in rows:
        if r.get("production") == 1 and positive(r["wall_s"]):
            for ax in (ax_l2, ax_gci):
                ax.axvline(r["wall_s"], color="tab:red", linestyle=":", linewidth=1.5)
                ax.text(r["wall_s"], 0.02, f" production {r['pitch_m'] * 1e3:g} mm", color="tab:red",
                        transform=ax.get_xaxis_transform(), rotation=90, va="bottom", fontsize=8)
    for ax in (ax_l2, ax_gci):
        ax.grid(True, which="both", alpha=0.3)
    out = directory / "convergence.png"
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()

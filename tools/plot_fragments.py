#!/usr/bin/env python3
"""Fragment trajectories of a run: RUNDIR/fragments.csv -> RUNDIR/fragments.png.

Each trajectory (track_id) is drawn in three projections, coloured by the
fragment mass (log scale), with a dot where it ends; a split child's line
starts at its parent's centroid. Written by
`foisph fragments RUNDIR`; usable on its own: python3 plot_fragments.py RUNDIR
"""
import csv
import os
import sys


def read_tracks(path):
    """Points (time, x, y, z, mass) per track; a track that starts at a split
    or merge begins at its primary parent's centroid, so lines branch."""
    rows = []
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    by_fragment = {}  # fragment id -> [(snapshot, point)]
    tracks = {}
    for row in rows:
        point = (float(row["time_s"]), float(row["centroid_x_m"]), float(row["centroid_y_m"]),
                 float(row["centroid_z_m"]), float(row["mass_kg"]))
        by_fragment.setdefault(int(row["fragment_id"]), []).append((int(row["snapshot"]), point))
        track = tracks.setdefault(int(row["track_id"]), [])
        if not track and row["parent_ids"]:
            parent = int(row["parent_ids"].split(";")[0])
            earlier = [p for s, p in by_fragment.get(parent, []) if s < int(row["snapshot"])]
            if earlier:
                track.append(earlier[-1])
        track.append(point)
    return tracks


def main(argv):
    if len(argv) != 2:
        print("usage: plot_fragments.py RUNDIR", file=sys.stderr)
        return 2
    run_dir = argv[1]
    csv_path = os.path.join(run_dir, "fragments.csv")
    if not os.path.isfile(csv_path):
        print(f"plot_fragments.py: {csv_path} not found", file=sys.stderr)
        return 2
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm
    from matplotlib.cm import ScalarMappable
    from matplotlib.collections import LineCollection

    tracks = read_tracks(csv_path)
    masses = [p[4] for t in tracks.values() for p in t if p[4] > 0]
    if not masses:
        masses = [1.0]
    norm = LogNorm(vmin=min(masses), vmax=max(max(masses), min(masses) * 1.0001))
    cmap = plt.get_cmap("viridis")
    fig, axes = plt.subplots(1, 3, figsize=(15, 5), constrained_layout=True)
    views = [(1, 2, "x [m]", "y [m]"), (1, 3, "x [m]", "z [m]"), (2, 3, "y [m]", "z [m]")]
    # Each segment takes the mass of the fragment at its end; lightest
    # tracks first, so the heavy fragments are drawn on top.
    order = sorted(tracks.values(), key=lambda pts: max(p[4] for p in pts))
    for ax, (a, b, la, lb) in zip(axes, views):
        segments, colours, ends, end_colours = [], [], [], []
        for pts in order:
            for p, q in zip(pts[:-1], pts[1:]):
                segments.append([(p[a], p[b]), (q[a], q[b])])
                colours.append(cmap(norm(max(q[4], norm.vmin))))
            ends.append((pts[-1][a], pts[-1][b]))
            end_colours.append(cmap(norm(max(pts[-1][4], norm.vmin))))
        ax.add_collection(LineCollection(segments, colors=colours, linewidths=1.2))
        ax.scatter([e[0] for e in ends], [e[1] for e in ends], c=end_colours, s=8, zorder=3)
        ax.autoscale()
        ax.set_xlabel(la)
        ax.set_ylabel(lb)
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, lw=0.3)
    fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=axes, label="fragment mass [kg]", shrink=0.8)
    fig.suptitle(f"Fragment trajectories: {os.path.basename(os.path.abspath(run_dir))} ({len(tracks)} tracks)")
    out = os.path.join(run_dir, "fragments.png")
    fig.savefig(out, dpi=150)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

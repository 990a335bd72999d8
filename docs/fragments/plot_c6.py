#!/usr/bin/python3
"""C6 hail on the fan (docs/cases.md C6): core / bypass ingestion against impact
height and the fragment trajectories, from finished runs of
cases/scenes/fan_hail.toml that `foisph fragments` has post-processed.

usage: plot_c6.py OUTDIR HEIGHT=RUNDIR [HEIGHT=RUNDIR ...]

Writes OUTDIR/c6_ingestion.png (core fraction against height, with the
source's figures), OUTDIR/c6_trajectories.png (fragment centroid paths in
the meridional plane, radius against axial position, with the probe plane
and the splitter radius) and OUTDIR/c6_results.md (the table).
"""
import csv
import json
import math
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SOURCE_CORE = {0.2: 77.4, 0.3: 62.2, 0.4: 12.3}  # % of the hail mass, docs/cases.md C6
R_ROOT = 0.42  # m
MIN_TRACK_MASS = 2e-3  # kg: fragment tracks drawn


def load(height, run):
    summary = json.loads((run / "summary.json").read_text())
    probe_name = next(iter(summary["ingestion_probes"]))
    tracks = defaultdict(list)
    with open(run / "fragments.csv") as f:
        for row in csv.DictReader(f):
            m = float(row["mass_kg"])
            x, y, z = (float(row[f"centroid_{c}_m"]) for c in "xyz")
            tracks[row["track_id"]].append((float(row["time_s"]), math.hypot(x, y), z, m))
    with open(run / "fragments_snapshots.csv") as f:
        last = list(csv.DictReader(f))[-1]
    return {"height": height, "run": run, "summary": summary, "probe": probe_name, "tracks": tracks,
            "last": last}


def splitter_and_plane(scene_path):
    """Probe plane z and splitter radius from the scene the run used."""
    import tomllib

    scene = tomllib.loads(Path(scene_path).read_text())
    p = scene["probe"][0]
    r = float(str(p["splitter_radius"]).split()[0])
    return float(p["point"][2]), r


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out = Path(argv[1])
    runs = [load(float(a.split("=", 1)[0]), Path(a.split("=", 1)[1])) for a in argv[2:]]
    z_probe, r_split = splitter_and_plane(runs[0]["summary"]["scene"])

    # The rule's probe is the scene's first; each other probe's core share
    # of what crossed it is listed beside it (the sensitivity to the
    # splitter radius and the plane's distance).
    others = [name for name in runs[0]["summary"]["ingestion_probes"] if name != runs[0]["probe"]]
    rows = [f"| impact height (m) | r (m) | core kg | bypass kg | core % of hail | core % of what crossed | "
            f"source core % | core % of what crossed at {', '.join(others)} | fragments, spray kg "
            "at the end | removed kg | energy error | particles left, steps | wall s (threads) |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    heights, core_pct = [], []

    def crossed_share(p):
        crossed = p["core_kg"] + p["bypass_kg"]
        return f"{100 * p['core_kg'] / crossed:.1f}" if crossed > 0 else "—"

    for r in runs:
        s = r["summary"]
        mass = s["mass_kg"]
        probes = s["ingestion_probes"]
        core, bypass = probes[r["probe"]]["core_kg"], probes[r["probe"]]["bypass_kg"]
        heights.append(r["height"])
        core_pct.append(100.0 * core / mass)
        src = SOURCE_CORE.get(r["height"])
        rows.append(
            f"| {r['height']:.1f} | {R_ROOT + r['height']:.2f} | {core:.4f} | {bypass:.4f} | {100 * core / mass:.1f} | "
            f"{crossed_share(probes[r['probe']])} | {'%.1f' % src if src is not None else 'negligible'} | "
            f"{' / '.join(crossed_share(probes[o]) for o in others)} | {r['last']['n_fragments']}, "
            f"{float(r['last']['spray_mass_kg']):.4f} | {s['removed_mass_kg']:.4f} | "
            f"{100 * s['energy_error_max']:.2f}% | {s['particles']}, {s['steps']} | {s['wall_s']:.0f} ({s['threads']}) |")
    (out / "c6_results.md").write_text("\n".join(rows) + "\n")
    print("\n".join(rows))

    fig, ax = plt.subplots(figsize=(4.8, 3.6))
    ax.plot(heights, core_pct, "o-", label="foisph")
    sh = sorted(SOURCE_CORE)
    ax.plot(sh + [0.6], [SOURCE_CORE[h] for h in sh] + [0.0], "s--", color="0.5", label="source (0.6 m: negligible)")
    ax.set_xlabel("impact height above the blade root (m)")
    ax.set_ylabel("hail mass into the core (%)")
    ax.set_ylim(-5, 105)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "c6_ingestion.png", dpi=130)
    plt.close(fig)

    fig, axes = plt.subplots(1, len(runs), figsize=(3.3 * len(runs), 4.0), sharey=True, squeeze=False)
    for ax, r in zip(axes[0], runs):
        for pts in r["tracks"].values():
            pts.sort()
            if max(p[3] for p in pts) < MIN_TRACK_MASS:
                continue
            ax.plot([p[2] for p in pts], [p[1] for p in pts], lw=0.8)
            ax.plot(pts[-1][2], pts[-1][1], "k.", ms=2)
        ax.axvline(z_probe, color="k", lw=0.8, ls=":")
        ax.axhline(r_split, color="r", lw=0.8, ls="--")
        ax.set_title(f"{r['height']:.1f} m above root", fontsize=9)
        ax.set_xlabel("axial position z (m)")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("radius (m); red: splitter, dotted: probe plane")
    fig.tight_layout()
    fig.savefig(out / "c6_trajectories.png", dpi=130)
    plt.close(fig)


if __name__ == "__main__":
    main(sys.argv)

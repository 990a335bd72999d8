#!/usr/bin/python3
"""C5 pitch convergence table (docs/fan/converge.sh): per impact height, the
pitches' sum of blade impulses (the normal forces' impulses, over m v_r),
its pressure-face and leading-edge parts (face_and_edge.py), the largest
blade force and the eroded mass, with the observed order and GCI21 of
each quantity on the three finest pitches from `foisph gci` (Celik et al.
2008; 1 = fine).

usage: converge_table.py OUT.md HEIGHT=CONVERGE_DIR [HEIGHT=CONVERGE_DIR ...]
       (CONVERGE_DIR holds the run_PITCH folders of `foisph converge`, at
       least three finished)
"""
import json
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import face_and_edge  # noqa: E402

FOISPH = "build/tools/foisph"


def figures(height, run):
    summary, rows = face_and_edge.decompose(height, run)
    return {
        "sum": sum(r[1] for r in rows),
        "face": sum(r[2] for r in rows),
        "edge": sum(r[3] for r in rows),
        "peak_kN": 1e-3 * max(p["peak_force_N"] for p in summary["shells"]),
        "eroded_g": 1e3 * sum(p["eroded_mass_kg"] for p in summary["shells"]),
        "particles": summary["particles"],
        "wall_s": summary["wall_s"],
        "energy_error": summary["energy_error_max"],
        "leakage": summary["max_far_side_particles"],
    }


def gci(pitches, fine, medium, coarse):
    """Observed order and GCI21 (%) of foisph gci on three pitches (coarse
    to fine), or the reason there is none."""
    r21 = float(pitches[1]) / float(pitches[2])
    r32 = float(pitches[0]) / float(pitches[1])
    out = subprocess.run([FOISPH, "gci", "--phi", f"{fine},{medium},{coarse}", "--r", f"{r21},{r32}"],
                         capture_output=True, text=True)
    if out.returncode != 0:
        return "—", out.stderr.strip().splitlines()[-1] if out.stderr.strip() else "no GCI"
    cols = out.stdout.splitlines()[1].split()
    p, s, gci21 = cols[7], cols[8], cols[13]
    note = "oscillatory" if s == "-1" else ""
    return f"{float(p):.2f}", f"{float(gci21):.1f}%" + (f" ({note})" if note else "")


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    out = Path(argv[0])
    lines = ["# C5: pitch convergence", "",
             "Written by `docs/fan/converge_table.py` from `docs/fan/converge.sh` (bird pitch 14, 10, 7 mm, "
             "and 5 mm where run; impulses over m v_r, Eq. 9; faces and leading edges split as in "
             "`face_and_edge.py`; observed order and GCI21 of the finest pitch from the three finest, "
             "`foisph gci`, safety factor 1.25).", ""]
    for arg in argv[1:]:
        height, directory = arg.split("=", 1)
        runs = sorted((r for r in Path(directory).glob("run_*") if (r / "summary.json").exists()),
                      key=lambda r: -float(r.name[4:]))
        if len(runs) < 3:
            continue
        pitches = [r.name[4:] for r in runs]  # coarse to fine
        f = [figures(float(height), r) for r in runs]
        lines += [f"## {float(height):.2f} m above the root", "",
                  "| pitch [mm] | particles | sum of blade impulses | pressure faces | leading edges | "
                  "largest blade force [kN] | eroded mass [g] | energy error | particles behind a blade | wall s |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for p, x in zip(pitches, f):
            lines.append(f"| {1e3 * float(p):.0f} | {x['particles']} | {x['sum']:.1%} | {x['face']:.1%} | "
                         f"{x['edge']:.1%} | {x['peak_kN']:.0f} | {x['eroded_g']:.0f} | {x['energy_error']:.2%} | "
                         f"{x['leakage']} | {x['wall_s']:.0f} |")
        mm = [f"{1e3 * float(p):.0f}" for p in pitches]
        steps = ", ".join(f"{a}→{b}" for a, b in zip(mm, mm[1:]))
        lines += ["", f"| quantity | changes {steps} mm | trend of the finest three | observed order | GCI21 |",
                  "|---|---|---|---|---|"]
        for key, label in [("sum", "sum of blade impulses"), ("face", "pressure faces"),
                           ("edge", "leading edges"), ("peak_kN", "largest blade force"),
                           ("eroded_g", "eroded mass")]:
            order, g = gci(pitches[-3:], f[-1][key], f[-2][key], f[-3][key])
            changes = [b[key] - a[key] for a, b in zip(f, f[1:])]
            coarse, fine = changes[-2], changes[-1]
            # Celik's p takes |ln|eps32/eps21||: a change that grows with
            # refinement still gives a p, but no asymptotic range.
            trend = ("oscillating" if coarse * fine < 0 else
                     "converging" if abs(fine) < abs(coarse) else "not converging (the change grows)")
            unit = "" if key in ("peak_kN", "eroded_g") else " points of m v_r (%)"
            scale = 1.0 if unit == "" else 100.0
            listed = ", ".join(f"{scale * c:+.3g}" for c in changes)
            lines.append(f"| {label} | {listed}{unit} | {trend} | "
                         f"{order if trend == 'converging' else '—'} | {g if trend == 'converging' else '—'} |")
        lines.append("")
    out.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

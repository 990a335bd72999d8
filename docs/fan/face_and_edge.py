#!/usr/bin/python3
"""Where a C5 run's blade impulse goes: the blade faces or the leading edges.

usage: face_and_edge.py HEIGHT=RUNDIR [HEIGHT=RUNDIR ...]

A frictionless contact pushes along the local contact normal. On a blade
there are two families of them at the impact radius r: the pressure face,
normal n = (cos phi, sin phi) in (tangential, axial) of the blade's turning
frame, and the leading edge, met edge-on, which pushes back along the chord
t = (-sin phi, cos phi) (phi: the chord's angle to the axis, blade_rule.py).
Each blade's impulse in its turning frame (summary.json,
spinning_frame_impulse_Ns) is then I = -A n + B t with A the face's and B
the edge's share, two equations for the two unknowns:
    A = -(I_t cos phi + I_a sin phi),   B = -I_t sin phi + I_a cos phi
(with the sign of phi folded in: I_t < 0 for a blade pushed against its
rotation). A + B is what the sum of the normal forces (impulse_Ns) counts
when no other surface is loaded; the difference shows loads elsewhere
(suction face, tip, spread along a twisted span). Prints a markdown table,
A and B over m v_r (Eq. 9).
"""
import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import blade_rule  # noqa: E402

BIRD_MASS = 2.5  # kg (docs/cases.md C5)
BIRD_SPEED = 92.0  # m/s


def decompose(height, run):
    summary = json.loads((Path(run) / "summary.json").read_text())
    r = blade_rule.R_HUB + height
    phi = abs(math.radians(blade_rule.twist_deg(r)))
    mvr = BIRD_MASS * math.hypot(BIRD_SPEED, blade_rule.OMEGA * r)
    rows = []
    for part in summary["shells"]:
        frame = part.get("spinning_frame_impulse_Ns")
        if frame is None or part["impulse_Ns"] < 0.01 * mvr:
            continue
        i_t, i_a = frame["tangential"], frame["axial"]
        face = -(i_t * math.cos(phi) + i_a * math.sin(phi))
        edge = -i_t * math.sin(phi) + i_a * math.cos(phi)
        rows.append((part["name"], part["impulse_Ns"] / mvr, face / mvr, edge / mvr))
    return summary, rows


def main(argv):
    if not argv:
        print(__doc__)
        return 2
    print("| run | blade | sum of normal forces / m v_r | face A / m v_r | leading edge B / m v_r |")
    print("|---|---|---|---|---|")
    for arg in argv:
        height, run = arg.split("=", 1)
        summary, rows = decompose(float(height), run)
        label = f"{float(height):.2f} m, {Path(run).name}"
        for name, normal, face, edge in rows:
            print(f"| {label} | {name} | {normal:.1%} | {face:.1%} | {edge:.1%} |")
        print(f"| {label} | all | {sum(r[1] for r in rows):.1%} | {sum(r[2] for r in rows):.1%} | "
              f"{sum(r[3] for r in rows):.1%} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

"""A C5 fan blade meshed in Gmsh itself and run through the C5 set-up.

  python3 docs/import/gmsh_blade.py [OUT]      (FOISPH, GMSH override the binaries)

1. The C5 fan of cases/scenes/fan_bird.toml made coarse and short (50 mm
   elements, 8 plies of the same 18 mm, the bird at 20 mm, 1.5 ms; the twist
   as built), as in tests/import/test_import_runs.cpp.
2. Its generated blade fan_1 written by `foisph export --part fan_1 --msh`;
   its node rows (one per span station) are the blade's sections.
3. A Gmsh geometry (built-in kernel): splines along the root and tip
   sections and along the leading and trailing edges, the surface they
   bound, meshed by Gmsh as a transfinite quad grid with the generator's
   counts (chordwise and spanwise), physical curves "root" and "tip" and the
   surface "fan_1".
4. The same scene with its row read from Gmsh's mesh (`mesh`, the hub keys,
   count 18), run beside the generated row; docs/import/gmsh_blade.md
   compares the per-blade records of the loaded blades. Runs go to OUT
   (default docs/import/runs/gmsh_blade/, not committed). Needs Gmsh
   (Debian: apt-get install gmsh).
"""
import json
import os
import re
import subprocess
import sys

root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
out = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "docs", "import", "runs", "gmsh_blade"))
foisph = os.environ.get("FOISPH", os.path.join(root, "build", "tools", "foisph"))
gmsh = os.environ.get("GMSH", "gmsh")
os.makedirs(out, exist_ok=True)


def set_key(text, key, value):
    """Replace `key = ...` (the first, in the [[shell]] or [[body]] table it is unique to) by `key = value`."""
    new, n = re.subn(rf"(?m)^{key}[ \t]*=[^\n]*(\n[ \t]+[^\n]*\])?$", f"{key} = {value}", text, count=1)
    if n != 1:
        raise SystemExit(f"gmsh_blade.py: no key {key} in the scene")
    return new


def read_msh(path):
    """Nodes (tag -> x, y, z) and quadrangles (node tags) of an ASCII MSH 4.1 file."""
    text = open(path).read()
    lines = text.split("$Nodes\n")[1].split("$EndNodes")[0].split("\n")
    coords, k = {}, 1
    for _ in range(int(lines[0].split()[0])):
        n_block = int(lines[k].split()[3])
        for i in range(n_block):
            coords[int(lines[k + 1 + i])] = tuple(float(v) for v in lines[k + 1 + n_block + i].split()[:3])
        k += 1 + 2 * n_block
    lines, quads, k = text.split("$Elements\n")[1].split("$EndElements")[0].split("\n"), [], 1
    for _ in range(int(lines[0].split()[0])):
        _, _, kind, n_block = map(int, lines[k].split())
        if kind == 3:
            quads += [list(map(int, lines[k + 1 + i].split()))[1:] for i in range(n_block)]
        k += 1 + n_block
    return coords, quads


def first_edge(path):
    """The unit vector along edge 1-2 of the file's first quadrangle."""
    coords, quads = read_msh(path)
    d = [b - a for a, b in zip(coords[quads[0][0]], coords[quads[0][1]])]
    return [c / sum(x * x for x in d) ** 0.5 for c in d]


scene = open(os.path.join(root, "cases", "scenes", "fan_bird.toml")).read()
for key, value in [("end_time", '"1.5 ms"'), ("plots", "false"), ("snapshot_interval", "0.0"), ("pitch", "0.02"),
                   ("element_size", "0.05"), ("layup", "[0, 90, 90, 0, 0, 90, 90, 0]"), ("ply_thickness", "0.00225"),
                   ("twist_shape", '"manufactured"')]:
    scene = set_key(scene, key, value)
generated = os.path.join(out, "generated.toml")
open(generated, "w").write(scene)
subprocess.run([foisph, "export", generated, "--part", "fan_1", "--msh", os.path.join(out, "fan_1.msh")], check=True)

# The generator's nodes: row j of the blade (span station j) holds n_chord + 1 nodes, leading edge first.
generated_nodes = read_msh(os.path.join(out, "fan_1.msh"))[0]
xyz = [generated_nodes[t] for t in sorted(generated_nodes)]
count = len(xyz)
per_row = sum(1 for p in xyz if abs(p[0] - xyz[0][0]) < 1e-12)  # the root row lies in the plane x = r_root
rows = [xyz[k:k + per_row] for k in range(0, count, per_row)]

# Gmsh's built-in kernel: splines along the root and tip sections and along
# the leading and trailing edges (through every section's end points), the
# surface they bound (transfinite interpolation of its four edges, so the
# sections' twist in between follows the edges), meshed as a transfinite
# quad grid with the generator's counts.
geo = ["Mesh.MshFileVersion = 4.1;", ""]
for j, row in enumerate(rows):
    for i, p in enumerate(row):
        geo.append(f"Point({j * per_row + i + 1}) = {{{p[0]:.17g}, {p[1]:.17g}, {p[2]:.17g}}};")
n = len(rows)
geo += [f"Spline(1) = {{1:{per_row}}};",  # root, leading edge to trailing edge
        f"Spline(2) = {{{per_row}:{n * per_row}:{per_row}}};",  # trailing edge, root to tip
        f"Spline(3) = {{{(n - 1) * per_row + 1}:{n * per_row}}};",  # tip
        f"Spline(4) = {{1:{(n - 1) * per_row + 1}:{per_row}}};",  # leading edge
        "Curve Loop(1) = {1, 2, -3, -4};",
        "Surface(1) = {1};",
        f"Transfinite Curve{{1, 3}} = {per_row};",
        f"Transfinite Curve{{2, 4}} = {n};",
        "Transfinite Surface{1};",
        "Recombine Surface{1};",
        'Physical Curve("root") = {1};',
        'Physical Curve("tip") = {3};',
        'Physical Surface("fan_1") = {1};']
open(os.path.join(out, "blade.geo"), "w").write("\n".join(geo) + "\n")
subprocess.run([gmsh, os.path.join(out, "blade.geo"), "-2", "-format", "msh41", "-o",
                os.path.join(out, "blade_gmsh.msh")], check=True, stdout=subprocess.DEVNULL)

# The ply angles are measured from each element's edge 1-2: Gmsh's grid must
# run it along the chord as the generator's does (compare the first element).
alignment = sum(a * b for a, b in zip(first_edge(os.path.join(out, "fan_1.msh")),
                                      first_edge(os.path.join(out, "blade_gmsh.msh"))))
if alignment < 0.99:
    raise SystemExit(f"gmsh_blade.py: Gmsh's edge 1-2 is not along the generator's (cosine {alignment:.3f})")

meshed = scene
for key in ["generator", "element_size", "r_root", "r_tip", "chord_root", "chord_tip", "twist_rule",
            "design_axial_speed", "incidence", "radial", "twist_shape"]:
    meshed = re.sub(rf"(?m)^{key}\s*=.*$", "", meshed, count=1)
meshed = meshed.replace('name = "fan"\n', 'name = "fan"\nmesh = "blade_gmsh.msh"\nmesh_units = "m"\n', 1)
open(os.path.join(out, "meshed.toml"), "w").write(meshed)
for name in ["generated", "meshed"]:
    subprocess.run([foisph, "run", os.path.join(out, name + ".toml"), "--threads", "2", "--quiet", "--force-new",
                    "--out", os.path.join(out, "run_" + name)], check=True, stdout=subprocess.DEVNULL)

g = json.load(open(os.path.join(out, "run_generated", "summary.json")))
s = json.load(open(os.path.join(out, "run_meshed", "summary.json")))
md = ["| part | elements gen / Gmsh | impulse N s gen / Gmsh | peak force kN gen / Gmsh | eroded gen / Gmsh |",
      "|---|---:|---:|---:|---:|"]
for a, b in zip(g["shells"], s["shells"]):
    if a["impulse_Ns"] < 1.0 and b["impulse_Ns"] < 1.0:
        continue
    md.append(f"| {a['name']} | {a['elements']} / {b['elements']} | {a['impulse_Ns']:.2f} / {b['impulse_Ns']:.2f} | "
              f"{a['peak_force_N'] / 1e3:.1f} / {b['peak_force_N'] / 1e3:.1f} | "
              f"{a['eroded_elements']} / {b['eroded_elements']} |")
total = [sum(p["impulse_Ns"] for p in x["shells"]) for x in (g, s)]
md.append("")
# How far Gmsh's nodes lie from the generator's (each to its nearest).
gmsh_xyz = list(read_msh(os.path.join(out, "blade_gmsh.msh"))[0].values())
gap = max(min(sum((a - b) ** 2 for a, b in zip(p, q)) ** 0.5 for q in xyz) for p in gmsh_xyz)
md.append(f"Sum of blade impulses: {total[0]:.2f} N s generated, {total[1]:.2f} N s Gmsh "
          f"({100 * (total[1] - total[0]) / total[0]:+.2f}%); energy error {100 * g['energy_error']:.2f}% / "
          f"{100 * s['energy_error']:.2f}%. Gmsh's mesh: {len(gmsh_xyz)} nodes, each within {1e3 * gap:.2f} mm of a "
          f"generator node (the sections between root and tip follow the edges' interpolation); the first element's "
          f"edge 1-2 along the generator's to a cosine of {alignment:.6f}.")
open(os.path.join(root, "docs", "import", "gmsh_blade.md"), "w").write("\n".join(md) + "\n")
print("\n".join(md))

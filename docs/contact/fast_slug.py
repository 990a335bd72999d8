"""The 5 km/s water slug of run_fast_slug.sh: scene variants and the table.

  python3 fast_slug.py mirror SCENE OUT
      writes OUT: SCENE without its [[wall]] and [[contact]], with a second
      body "mirror", the slug turned about the wall plane z = 0 (position
      z -> -z, direction +z). Two equal slugs meeting head-on load the
      plane between them as a rigid frictionless wall would, with no
      contact algorithm: what crosses z = 0 is the wall's impulse.
  python3 fast_slug.py slab SCENE OUT SPEED
      writes OUT: SCENE (cases/scenes/verification/slab_2000.toml) with the
      slug's water (rho0 1000 kg/m^3, C 1480 m/s, S1 1.92) and the slabs
      at +-SPEED, i.e. each slab striking the symmetry plane at SPEED, the
      1D reference whose plateau is the Hugoniot pressure at SPEED.
  python3 fast_slug.py table RUNS OUT SPEED
      reads RUNS/<variant>_<pitch>/{summary.json, particles.h5} and writes
      the Markdown table OUT.
"""
import json
import os
import re
import sys

RHO0, C0, S1 = 1000.0, 1480.0, 1.92  # the slug's water (water_wall_3000.toml)


def tables(text):
    """(header, lines) of each top-level table of a TOML file; the preamble first."""
    out, current = [], ("", [])
    for line in text.splitlines():
        m = re.match(r"\s*\[\[?([A-Za-z_.]+)\]\]?\s*(#.*)?$", line)
        if m and "." not in m.group(1):
            out.append(current)
            current = (m.group(1), [line])
        else:
            current[1].append(line)
    out.append(current)
    return out


def mirror(scene, out):
    kept, body = [], []
    for name, lines in tables(open(scene).read()):
        if name in ("wall", "contact"):
            continue
        kept += lines
        if name == "body":
            body = lines
    turned = []
    for line in body:
        line = re.sub(r'^name = "water"', 'name = "mirror"', line)
        m = re.match(r"position = \[([^,]+), ([^,]+), ([^\]]+)\](.*)", line)
        if m:
            line = f"position = [{m.group(1)}, {m.group(2)}, {-float(m.group(3))}]"
        if line.startswith("direction"):
            line = "direction = [0.0, 0.0, 1.0]"
        turned.append(line)
    with open(out, "w") as f:
        f.write("\n".join(kept + [""] + turned) + "\n")


def slab(scene, out, speed):
    text = open(scene).read()
    text = text.replace('density = "900 kg/m^3"', f'density = "{RHO0:g} kg/m^3"')
    text = re.sub(r"mass = 0.018432", f"mass = {RHO0 * 0.08 * 0.016 * 0.016:.6g}", text)
    text = text.replace("velocity = [1000, 0, 0]", f"velocity = [{speed:g}, 0, 0]")
    text = text.replace("velocity = [-1000, 0, 0]", f"velocity = [{-speed:g}, 0, 0]")
    with open(out, "w") as f:
        f.write(text)


def compression_at(pressure, speed, gamma0=0.28):
    """rho/rho0 at which the water's Mie-Grueneisen EOS (docs/physics.md
    Eq. 36, S2 = S3 = a = 0) gives `pressure`, with the energy of the
    Hugoniot state, E = rho0 v^2 / 2 (J/m^3): the compression a particle
    must reach to show that pressure. Bisection below the fit's singular
    compression 1 + 1/(S1 - 1)."""
    energy = RHO0 * speed**2 / 2

    def p(mu):
        return RHO0 * C0**2 * mu * (1 + (1 - gamma0 / 2) * mu) / (1 - (S1 - 1) * mu)**2 + gamma0 * energy

    lo, hi = 0.0, 1.0 / (S1 - 1) * (1 - 1e-12)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if p(mid) < pressure else (lo, mid)
    return 1.0 + lo


def last_snapshot(run):
    import h5py
    import numpy as np
    with h5py.File(os.path.join(run, "particles.h5"), "r") as f:
        name = sorted(k for k in f if k.startswith("snapshot_"))[-1]
        g = f[name]
        return {k: np.asarray(g[k]) for k in ("position", "velocity", "mass", "pressure")}


def table(runs_dir, out, speed):
    import numpy as np
    hugoniot = RHO0 * (C0 + S1 * speed) * speed
    shock_speed = C0 + S1 * speed
    exact_compression = shock_speed / (shock_speed - speed)
    rows = ["| run | particles | peak particle pressure GPa | / P_H | rho/rho0 for that pressure | impulse / m v | momentum away from the wall "
            "at the end / m v | of it in particles within 2 pitches of the wall |", "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for d in sorted(os.listdir(runs_dir), key=lambda d: (d.split("_")[0], -float(d.rsplit("_", 1)[-1]))
                    if os.path.isdir(os.path.join(runs_dir, d)) else ("", 0)):
        run = os.path.join(runs_dir, d)
        if not os.path.exists(os.path.join(run, "summary.json")):
            continue
        s = json.load(open(os.path.join(run, "summary.json")))
        snap = last_snapshot(run)
        z, vz, m = snap["position"][:, 2], snap["velocity"][:, 2], snap["mass"]
        pitch = s["pitch_m"]
        if d.startswith("slab"):
            rows.append(f"| {d} | {s['particles']:,} | {s['max_particle_pressure_Pa'] / 1e9:.1f} | "
                        f"{s['max_particle_pressure_Pa'] / hugoniot:.2f} | "
                        f"{compression_at(s['max_particle_pressure_Pa'], speed):.3f} | - | - | - |")
            continue
        # The slug: every particle against a wall; above the plane in the
        # mirror run (the mirror slug is the half below it).
        slug = z > 0.0 if d.startswith("mirror") else np.ones(len(z), bool)
        mv = m[slug].sum() * speed
        away = (m[slug] * vz[slug]).sum()  # +z: away from the wall
        near = (m[slug & (z < 2 * pitch)] * vz[slug & (z < 2 * pitch)]).sum()
        # the wall's impulse: what the wall recorded, or (mirror) what crossed the plane
        impulse = 1.0 + away / mv if d.startswith("mirror") else s["impulse_Ns"] / mv
        rows.append(f"| {d} | {s['particles']:,} | {s['max_particle_pressure_Pa'] / 1e9:.1f} | "
                    f"{s['max_particle_pressure_Pa'] / hugoniot:.2f} | "
                    f"{compression_at(s['max_particle_pressure_Pa'], speed):.3f} | {impulse:.3f} | {away / mv:+.3f} | "
                    f"{near / mv:+.3f} |")
    with open(out, "w") as f:
        f.write(f"P_H = rho0 (C + S1 v) v = {hugoniot / 1e9:.1f} GPa at v = {speed:g} m/s "
                f"(docs/physics.md Eq. 32, the slab-impact plateau), at rho/rho0 = {exact_compression:.3f}; "
                f"the EOS is singular at {1 + 1 / (S1 - 1):.3f}.\n\n" + "\n".join(rows) + "\n")


if __name__ == "__main__":
    cmd = sys.argv[1]
    if cmd == "mirror":
        mirror(sys.argv[2], sys.argv[3])
    elif cmd == "slab":
        slab(sys.argv[2], sys.argv[3], float(sys.argv[4]))
    elif cmd == "table":
        table(sys.argv[2], sys.argv[3], float(sys.argv[4]))

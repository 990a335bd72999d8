"""Tables and profile plots of the shock study (run_study.sh).

Reads RUNS/<case>_<pitch>/{compare.csv, compare_exact.csv, summary.json}
(foisph compare, foisph run) for case in sod, noh, sedov and writes
OUT/study.md and OUT/<case>_profiles.png. A case without runs in RUNS
keeps its section and cost rows from the existing OUT/study.md, so that
one case can be rerun alone (run_study.sh with CASES).
  python3 study.py RUNS OUT
"""
import csv
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# h0 / pitch of each scene: Sod's rule h = 2 pitch (sod.toml), the
# [run] default 1.2 for Noh and Sedov.
H_FACTOR = {"sod": 2.0, "noh": 1.2, "sedov": 1.2}

# Exact figures (tools/verify): Sod (Toro ch. 4), Noh (1987), Sedov (xi0).
SOD_P, SOD_U, SOD_S = 0.30313, 0.927453, 1.752156  # p*, u*, right shock speed
SOD_RHO_L, SOD_RHO_R = 0.426319, 0.265574  # rho*L, rho*R
SEDOV_XI0, GAMMA_SEDOV = 1.032776, 1.4


def read_compare(run):
    """Bins (dicts of floats), the snapshot time and the L1 errors."""
    path = os.path.join(run, "compare.csv")
    with open(path) as f:
        lines = f.readlines()
    head = "".join(line for line in lines if line.startswith("#"))
    t = float(re.search(r"t = ([0-9.eE+-]+)", head).group(1))
    l1 = [float(x) for x in re.search(r"\|SPH - exact\|\): rho (\S+), u (\S+), p (\S+)", head).groups()]
    body = [line for line in lines if not line.startswith("#")]
    rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(body)]
    return rows, t, l1


def read_exact(run):
    with open(os.path.join(run, "compare_exact.csv")) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def mass_mean(rows, coord, a, b, key):
    sel = [r for r in rows if a <= r[coord] < b]
    m = sum(r["mass"] for r in sel)
    return sum(r["mass"] * r[key] for r in sel) / m if m > 0 else float("nan")


def outermost_crossing(rows, coord, key, level, behind_above):
    """Outermost coordinate where key passes level coming from outside,
    linear between bin centres (behind the front key is above level when
    behind_above)."""
    s = 1.0 if behind_above else -1.0
    for k in range(len(rows) - 1, 0, -1):
        inner, outer = s * (rows[k - 1][key] - level), s * (rows[k][key] - level)
        if inner > 0 >= outer:
            x0, x1 = rows[k - 1][coord], rows[k][coord]
            return x0 + (x1 - x0) * inner / (inner - outer)
    return float("nan")


def sod_figures(rows, t, h):
    contact, shock = 0.5 + SOD_U * t, 0.5 + SOD_S * t
    tail = 0.5 - 0.0703 * t  # the fan's tail, 0.5 + (u* - c*L) t
    left = (tail + 2 * h, contact - 3 * h)
    right = (contact + 3 * h, shock - 3 * h)
    f = {
        "p_left": mass_mean(rows, "x", *left, "p_sph"),
        "p_right": mass_mean(rows, "x", *right, "p_sph"),
        "u_left": mass_mean(rows, "x", *left, "u_sph"),
        "u_right": mass_mean(rows, "x", *right, "u_sph"),
    }
    # Shock: the outermost x where p passes (p* + p_R)/2; contact: where rho
    # passes (rho*L + rho*R)/2 between the fan's tail and the shock.
    f["shock"] = outermost_crossing(rows, "x", "p_sph", 0.5 * (SOD_P + 0.1), True)
    star = [r for r in rows if tail < r["x"] < f["shock"] - 2 * h]
    f["contact"] = outermost_crossing(star, "x", "rho_sph", 0.5 * (SOD_RHO_L + SOD_RHO_R), True)
    f["shock_lag_h"] = (shock - f["shock"]) / h
    f["contact_lag_h"] = (contact - f["contact"]) / h
    return f


def noh_figures(rows, t):
    R = t / 3.0
    f = {"R": R, "shock": outermost_crossing(rows, "r", "u_sph", -0.5, True)}
    f["rho_post"] = mass_mean(rows, "r", 0.5 * R, 0.85 * R, "rho_sph")
    return f


def sedov_figures(rows, t):
    R = SEDOV_XI0 * t ** 0.4
    u_shock = 2.0 / (GAMMA_SEDOV + 1.0) * 0.4 * R / t
    f = {"R": R, "shock": outermost_crossing([r for r in rows if r["r"] > 0.5 * R], "r", "u_sph", 0.5 * u_shock, True)}
    peak = max(rows, key=lambda r: r["rho_sph"])
    f["rho_peak"], f["r_peak"] = peak["rho_sph"], peak["r"]
    return f


def order(e_coarse, e_fine, h_coarse, h_fine):
    if e_coarse > 0 and e_fine > 0:
        return math.log(e_coarse / e_fine) / math.log(h_coarse / h_fine)
    return float("nan")


def plot(case, runs, coord, out):
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    exact = read_exact(runs[-1][1])
    for ax, key, label in zip(axes, ["rho", "u", "p"], ["density [kg/m^3]", "velocity [m/s]", "pressure [Pa]"]):
        ax.plot([r[coord] for r in exact], [r[key] for r in exact], "k-", lw=1.2, label="exact")
        for pitch, run in runs:
            rows, _, _ = read_compare(run)
            ax.plot([r[coord] for r in rows], [r[key + "_sph"] for r in rows], ".-", ms=3, lw=0.7,
                    label=f"pitch {pitch} m")
        # The hot, evacuated core of a coarse blast holds pressures far above
        # the exact curve: keep the axes on the exact range.
        top = max(r[key] for r in exact)
        ax.set_ylim(min(0.0, 1.2 * min(r[key] for r in exact)), 1.5 * top if top > 0 else 0.1)
        ax.set_xlabel(f"{coord} [m]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend()
    fig.suptitle(f"{case}: SPH (mass-weighted bin means) against the exact solution")
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"{case}_profiles.png"), dpi=110)
    plt.close(fig)


def kept_sections(path):
    """The case sections ("## case" up to the next "## ") and cost rows of
    an existing study.md, by case."""
    sections, cost = {}, {}
    if not os.path.exists(path):
        return sections, cost
    name = None
    for line in open(path).read().splitlines():
        if line.startswith("## "):
            name = line[3:].strip()
            sections[name] = []
        if name and name != "Cost":
            sections[name].append(line)
        elif name == "Cost" and line.startswith("| ") and not line.startswith("| case"):
            cost.setdefault(line.split("|")[1].strip(), []).append(line)
    return sections, cost


def fmt(value, exact):
    return "—" if math.isnan(value) else f"{value:.4f} ({value / exact - 1:+.1%})"


def main(runs_dir, out):
    old_sections, old_cost = kept_sections(os.path.join(out, "study.md"))
    cases = {"sod": ("x", ["0.02", "0.014", "0.01", "0.007", "0.005", "0.0035", "0.0025"]), "noh": ("r", ["0.05", "0.04", "0.03"]),
             "sedov": ("r", ["0.06", "0.04", "0.03"])}
    md = ["# Shock study: tables", "",
          "Written by `docs/verification/study.py` from the runs of `run_study.sh` "
          "(h = 2 pitch for Sod, 1.2 pitch for Noh and Sedov; L1 = mean over the non-empty bins of |bin mean - exact|, "
          "`foisph compare`; observed order between consecutive pitches).", ""]
    cost = ["| case | pitch [m] | particles | steps | CPU [s] | ns per particle-step (CPU) | wall [s] | "
            "ns per particle-step (wall) | threads |", "|---|---|---|---|---|---|---|---|---|"]
    for case, (coord, pitches) in cases.items():
        runs = [(p, os.path.join(runs_dir, f"{case}_{p}")) for p in pitches if
                os.path.exists(os.path.join(runs_dir, f"{case}_{p}", "compare.csv"))]
        if not runs:
            md += old_sections.get(case, [])
            cost += old_cost.get(case, [])
            continue
        plot(case, runs, coord, out)
        md += [f"## {case}", "", f"![{case}]({case}_profiles.png)", "",
               "| pitch [m] | h [m] | L1 rho | L1 u | L1 p | order rho | order u | order p |",
               "|---|---|---|---|---|---|---|---|"]
        prev = None
        figures = []
        for pitch, run in runs:
            rows, t, l1 = read_compare(run)
            h = H_FACTOR[case] * float(pitch)
            orders = ["" for _ in l1] if prev is None else [
                f"{order(prev[1][k], l1[k], prev[0], h):.2f}" for k in range(3)]
            md.append(f"| {pitch} | {h:.4g} | {l1[0]:.4g} | {l1[1]:.4g} | {l1[2]:.4g} | " + " | ".join(orders) + " |")
            prev = (h, l1)
            with open(os.path.join(run, "summary.json")) as f:
                s = json.load(f)
            cpu_ns = s["cpu_s"] * 1e9 / (s["particles"] * s["steps"])
            cost.append(f"| {case} | {pitch} | {s['particles']} | {s['steps']} | {s['cpu_s']:.1f} | {cpu_ns:.0f} | "
                        f"{s['wall_s']:.1f} | {s['ns_per_particle_step']:.0f} | {s['threads']} |")
            if case == "sod":
                f_ = sod_figures(rows, t, h)
                figures.append(
                    f"| {pitch} | {t:.4f} | {fmt(f_['p_left'], SOD_P)} | {fmt(f_['p_right'], SOD_P)} | "
                    f"{fmt(f_['u_left'], SOD_U)} | {fmt(f_['u_right'], SOD_U)} | "
                    f"{f_['shock_lag_h']:.2f} | {f_['contact_lag_h']:.2f} |")
            elif case == "noh":
                f_ = noh_figures(rows, t)
                figures.append(f"| {pitch} | {t:.4f} | {f_['shock']:.4f} ({f_['shock'] / f_['R'] - 1:+.1%}) | "
                               f"{f_['rho_post']:.2f} ({f_['rho_post'] / 64 - 1:+.1%}) |")
            else:
                f_ = sedov_figures(rows, t)
                figures.append(f"| {pitch} | {t:.4f} | {f_['R']:.4f} | {f_['shock']:.4f} "
                               f"({f_['shock'] / f_['R'] - 1:+.1%}) | {f_['r_peak']:.3f} | {f_['rho_peak']:.3f} |")
        md.append("")
        if case == "sod":
            md += ["Star states (mass-weighted means: left between the fan's tail + 2 h and the contact - 3 h, "
                   f"right between the contact + 3 h and the shock - 3 h; exact p* = {SOD_P}, u* = {SOD_U}); "
                   "shock: where p passes (p* + p_R)/2, contact: where rho passes (rho*L + rho*R)/2; "
                   "lag behind the exact position in h:", "",
                   "| pitch [m] | t [s] | p left of contact | p right of contact | u left of contact | "
                   "u right of contact | shock lag [h] | contact lag [h] |",
                   "|---|---|---|---|---|---|---|---|"]
        elif case == "noh":
            md += ["Shock: the outermost r where u_r passes -0.5 m/s (half the inflow speed); exact t/3. "
                   "Post-shock density: mass-weighted over 0.5-0.85 R (outside the wall-heating zone and "
                   "the shock's width); exact 64.", "",
                   "| pitch [m] | t [s] | shock radius [m] | post-shock rho |", "|---|---|---|---|"]
        else:
            md += ["Shock: the outermost r where u_r passes half the exact post-shock velocity "
                   "2/(gamma+1) R'; density peak (exact 6 at R):", "",
                   "| pitch [m] | t [s] | exact R [m] | shock radius [m] | r of the density peak [m] | density peak |",
                   "|---|---|---|---|---|---|"]
        md += figures + [""]
    md += ["## Cost", "", "From each run's summary.json. CPU: the run's process time over all its threads; "
           "wall: elapsed, on a 2-core machine shared with other jobs (inflated by their load).", ""] + cost + [""]
    with open(os.path.join(out, "study.md"), "w") as f:
        f.write("\n".join(md))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])

#!/usr/bin/env python3
"""Energy budget of a foisph run directory: RUNDIR/history.csv -> RUNDIR/energy_budget.png.

Stacks the budget's lines (docs/contact/README.md "Energy budget") over
time: kinetic, internal less the artificial viscosity's heat, that heat,
the contact springs' stored energy, what the contact dampers and friction
took out, the energy removed with particles and, with shells, the shells'
energies; the budget's total and the initial energy as lines over them,
and, where a time-step spring gained energy from its k rising with a
falling dt (contact_stiffening_J), the initial energy plus that gain, to
which the stacked lines then add up.
"""
import json
import sys
from pathlib import Path

import numpy as np

from plot_force import plt, read_history  # the same history reader, Agg backend set


def main(run_dir):
    run = Path(run_dir)
    h = read_history(run / "history.csv")
    summary = json.loads((run / "summary.json").read_text()) if (run / "summary.json").exists() else {}
    if "contact_spring_J" not in h:
        print(f"{run / 'history.csv'}: no energy budget columns (written by an older foisph)", file=sys.stderr)
        return 1
    t_ms = h["time_s"] * 1e3
    zero = np.zeros_like(t_ms)
    lines = [
        ("kinetic", h["kinetic_J"]),
        ("internal (compression)", h["internal_J"] - h["viscous_heat_J"]),
        ("artificial viscosity heat", h["viscous_heat_J"]),
        ("contact spring (stored)", h["contact_spring_J"]),
        ("contact damper (dissipated)", h["contact_damper_J"]),
        ("contact friction (dissipated)", h["contact_friction_J"]),
        ("removed with particles", h["removed_J"]),
        ("shell kinetic", h.get("shell_kinetic_J", zero)),
        ("shell internal", h.get("shell_internal_J", zero)),
    ]
    lines = [(name, y) for name, y in lines if np.any(y != 0.0)]
    scale = 1e-3
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.stackplot(t_ms, *[y * scale for _, y in lines], labels=[name for name, _ in lines], alpha=0.8)
    ax.plot(t_ms, h["total_J"] * scale, color="k", lw=1.2, label="budget total")
    e0 = summary.get("energy_initial_J")
    if e0:
        ax.axhline(e0 * scale, color="k", lw=0.8, ls="--", label="initial")
        # A time-step spring gains energy when its k = SF m / dt^2 rises
        # with a falling dt while loaded: the lines above then stack to the
        # initial energy plus that gain (total_J subtracts it).
        gain = h.get("contact_stiffening_J", zero)
        if np.any(gain != 0.0):
            ax.plot(t_ms, (e0 + gain) * scale, color="tab:red", lw=0.8, ls=":",
                    label="initial + gained by time-step springs")
    ax.set_xlabel("time (ms)")
    ax.set_ylabel("energy (kJ)")
    title = summary.get("name", run.name)
    if "energy_error" in summary:
        title += f"  energy error {100 * summary['energy_error']:.2f}% (max {100 * summary['energy_error_max']:.2f}%)"
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    fig.savefig(run / "energy_budget.png", dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))

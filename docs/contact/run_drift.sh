#!/usr/bin/env bash
# Where the impulse past m v comes from after the hit: C1 (bird_plate.toml,
# 8 mm) and C2 (ice_plate_gruneisen_152.toml, 2 mm) as shipped and with one
# material term removed at a time (the contact unchanged): no thermal
# pressure (Grueneisen gamma0 = 0, and a = 0 for the ice), no tension (pressure
# cutoff 0), half the artificial viscosity (a 0.5, b 1). These are probes,
# not settings: each removes a mechanism the drift could come from.
# Each run goes to 3 L/v after first contact (C1 3.3 ms, C2 0.9 ms), the
# nose one pitch above the plate; drift_table.py writes docs/contact/drift.md.
# Runs go to docs/contact/runs_drift/ (not committed).
#   docs/contact/run_drift.sh [THREADS]
set -euo pipefail
cd "$(dirname "$0")/../.."
threads=${1:-2}
foisph=${FOISPH:-build/tools/foisph}
python=${PYTHON:-python3}
out=docs/contact/runs_drift
. docs/contact/run_impact.sh
mkdir -p "$out"
for set in c1_8mm c2_2mm; do
  case $set in
    c1_*) scene=cases/scenes/bird_plate.toml; mat=bird; body=bird; end="3.3 ms"; pitch=0.008 ;;
    c2_*) scene=cases/scenes/ice_plate_gruneisen_152.toml; mat=ice; body=ice; end="0.9 ms"; pitch=0.002 ;;
  esac
  for variant in shipped no_thermal_pressure no_tension half_av; do
    case $variant in
      shipped) args=() ;;
      no_thermal_pressure) args=(--set material.$mat.eos.gamma0=0.0 --set material.$mat.eos.a=0.0) ;;
      no_tension) args=(--set "material.$mat.pressure_cutoff=\"0 MPa\"") ;;
      half_av) args=(--set material.$mat.artificial_viscosity.a=0.5 --set material.$mat.artificial_viscosity.b=1.0) ;;
    esac
    run_impact "$scene" "$out/${set}_$variant" $body $pitch "$end" "${args[@]}"
  done
done
"$python" docs/contact/drift_table.py "$out" > docs/contact/drift.md

#!/usr/bin/env bash
# Contact sensitivity: C1 (cases/scenes/bird_plate.toml at 8 and 6 mm) and
# C2 (cases/scenes/ice_plate_gruneisen_152.toml at 2 and 1 mm), one knob
# at a time from the shipped scene (time-step spring, SF 0.1, damping 0.25):
#   shipped, damping_0, damping_0.1, sf_0.25, sf_1 (time-step spring),
#   fixed, fixed_damping_0, fixed_sf_0.25, fixed_sf_1 (fixed spring),
#   particles (the plate as free-slip boundary particles, no penalty
#   contact).
# Every run names its stiffness, so the rows do not depend on the default.
# Each runs to 3 L/v after first contact (C1 3.3 ms, C2 0.9 ms), so the
# drift column covers the "honest contact" criterion. The nose starts one
# pitch above the plate. Runs go to docs/contact/runs/ (not committed);
# sensitivity_table.py writes docs/contact/sensitivity.md.
#   docs/contact/run_sensitivity.sh [THREADS] [SET...]    SET: c1_8mm c1_6mm c2_2mm c2_1mm
# A run whose summary.json says "ok" is kept (delete runs/ after a change).
set -euo pipefail
cd "$(dirname "$0")/../.."
threads=${1:-2}
shift || true
sets=("$@")
[ ${#sets[@]} -eq 0 ] && sets=(c1_8mm c1_6mm c2_2mm c2_1mm)
foisph=${FOISPH:-build/tools/foisph}
python=${PYTHON:-python3}
out=docs/contact/runs
. docs/contact/run_impact.sh
mkdir -p "$out"
for set in "${sets[@]}"; do
  case $set in
    c1_*) scene=cases/scenes/bird_plate.toml; body=bird; contact=contact.bird-plate; end="3.3 ms"; extent=0.5 ;;
    c2_*) scene=cases/scenes/ice_plate_gruneisen_152.toml; body=ice; contact=contact.ice-plate; end="0.9 ms"; extent=0.12 ;;
    *) echo "run_sensitivity.sh: unknown set $set" >&2; exit 2 ;;
  esac
  pitch=$("$python" -c "print(float('${set#*_}'.removesuffix('mm')) / 1000)")
  "$python" docs/verification/walls.py variant "$scene" "$out/${set%%_*}_particles.toml" $extent free_slip
  for variant in shipped damping_0 damping_0.1 sf_0.25 sf_1 fixed fixed_damping_0 fixed_sf_0.25 fixed_sf_1 particles; do
    file=$scene
    args=(--set "$contact.stiffness=\"time_step\"")
    case $variant in
      damping_*) args+=(--set "$contact.damping=${variant#damping_}") ;;
      sf_*) args+=(--set "$contact.penalty_scale=${variant#sf_}") ;;
      fixed) args=(--set "$contact.stiffness=\"fixed\"") ;;
      fixed_damping_0) args=(--set "$contact.stiffness=\"fixed\"" --set "$contact.damping=0") ;;
      fixed_sf_*) args=(--set "$contact.stiffness=\"fixed\"" --set "$contact.penalty_scale=${variant#fixed_sf_}") ;;
      particles) file=$out/${set%%_*}_particles.toml; args=() ;;
    esac
    dir=$out/${set}_$variant
    [ -f "$dir/summary.json" ] && grep -q '"status": "ok"' "$dir/summary.json" && continue
    run_impact "$file" "$dir" $body $pitch "$end" "${args[@]}"
  done
done
"$python" docs/contact/sensitivity_table.py "$out" > docs/contact/sensitivity.md

#!/usr/bin/env bash
# Why does C2's filtered peak fall with the pitch? The shipped C2 scene
# (cases/scenes/ice_plate_gruneisen_152.toml) at pitches 2 / 1.5 / 1 /
# 0.75 mm (boundary particles also 0.5 mm), once as shipped and once per candidate cause of issue "honest
# contact" item 5, one knob at a time:
#   damping_0     contact damping 0 (shipped 0.25)
#   gap_0.5mm     penalty layer 0.5 mm at every pitch (shipped: half a pitch)
#   av_half       artificial viscosity a = 0.5, b = 1 (shipped 1, 2)
#   cfl_0.1       a third of the time step (shipped CFL 0.3): the spike in
#                 three times as many steps
#   cutoff_0      no tension (shipped: p >= -4.93 MPa)
#   cutoff_50     p >= -50 MPa
#   particles     the plate as boundary particles, free-slip (no contact)
#   h_1.5         smoothing length 1.5 pitch (shipped 1.2): whether the
#                 spike's length follows h at a fixed pitch
# Every run ends at 0.15 ms: the filtered peak comes 3 us after contact and
# the 1 mm run to 0.35 ms gives it within 5 N of 11.78 kN. The nose starts
# one pitch above the plate. Runs go to docs/contact/runs/ice_peak/ (not
# committed); ice_peak_table.py writes docs/contact/ice_peak.md and .png.
#   docs/contact/run_ice_peak.sh [THREADS] [VARIANT...]
set -euo pipefail
cd "$(dirname "$0")/../.."
threads=${1:-1}
shift || true
variants=("$@")
[ ${#variants[@]} -eq 0 ] && variants=(shipped damping_0 gap_0.5mm av_half cfl_0.1 cutoff_0 cutoff_50 particles h_1.5)
foisph=${FOISPH:-build/tools/foisph}
python=${PYTHON:-python3}
scene=cases/scenes/ice_plate_gruneisen_152.toml
out=docs/contact/runs/ice_peak
mkdir -p "$out"
"$python" docs/verification/walls.py variant "$scene" "$out/particles.toml" 0.12 free_slip
for variant in "${variants[@]}"; do
  pitches=(2e-3 1.5e-3 1e-3 0.75e-3)
  [ "$variant" = particles ] && pitches+=(0.5e-3)  # the treatment whose peak levels off: one pitch further
  for pitch in "${pitches[@]}"; do
    file=$scene
    args=()
    case $variant in
      shipped) ;;
      damping_0) args=(--set contact.ice-plate.damping=0) ;;
      gap_0.5mm) args=(--set "contact.ice-plate.offset_factor=$("$python" -c "print(0.5e-3 / $pitch)")") ;;
      av_half) args=(--set material.ice.artificial_viscosity.a=0.5 --set material.ice.artificial_viscosity.b=1.0) ;;
      cfl_0.1) args=(--set run.cfl=0.1) ;;
      cutoff_0) args=(--set 'material.ice.pressure_cutoff="0 MPa"') ;;
      cutoff_50) args=(--set 'material.ice.pressure_cutoff="50 MPa"') ;;
      particles) file=$out/particles.toml ;;
      h_1.5) args=(--set run.h_factor=1.5) ;;
      *) echo "run_ice_peak.sh: unknown variant $variant" >&2; exit 2 ;;
    esac
    dir=$out/${variant}_$pitch
    [ -f "$dir/summary.json" ] && grep -q '"status": "ok"' "$dir/summary.json" && continue
    nice "$foisph" run "$file" --out "$dir" --threads "$threads" --quiet --force-new \
      --set body.ice.pitch=$pitch --set "body.ice.position=[0.0, 0.0, $pitch]" --set 'run.end_time="0.15 ms"' \
      --set output.snapshot_interval=0 --set output.plots=false "${args[@]}" >/dev/null
  done
done
"$python" docs/contact/ice_peak_table.py "$out" docs/contact/ice_peak

#!/usr/bin/env bash
# The 5 km/s water slug: how much of its impulse over m v and of its peak
# pressure is physics and how much is the contact. The slug of
# cases/scenes/stability/water_wall_3000.toml (water cylinder D 20 x L 40 mm,
# Mie-Grueneisen water) at 5000 m/s, to 20 us (the impulse is complete by
# 15 us), at 2 and 1 mm:
#   penalty       the shipped penalty plane (SF 0.1, damping 0.25)
#   penalty_d0    the same, damping 0
#   particles     the plane as free-slip boundary particles (no contact)
#   mirror        no wall: a second slug meets it head-on, the plane between
#                 them loaded as a frictionless rigid wall with no contact
#                 algorithm (fast_slug.py mirror)
#   slab          the 1D reference: two water slabs at +-5000 m/s
#                 (cases/scenes/verification/slab_2000.toml with this water),
#                 whose plateau is P_H = rho0 (C + S1 v) v, to 5 us
# Runs go to docs/contact/runs/fast_slug/ (not committed); fast_slug.py
# writes docs/contact/fast_slug.md.
#   docs/contact/run_fast_slug.sh [THREADS]
set -euo pipefail
cd "$(dirname "$0")/../.."
threads=${1:-2}
foisph=${FOISPH:-build/tools/foisph}
python=${PYTHON:-python3}
scene=cases/scenes/stability/water_wall_3000.toml
out=docs/contact/runs/fast_slug
speed=5000
mkdir -p "$out"
"$python" docs/verification/walls.py variant "$scene" "$out/particles.toml" 0.4 free_slip  # the splash stays on the square to 20 us
"$python" docs/contact/fast_slug.py mirror "$scene" "$out/mirror.toml"
"$python" docs/contact/fast_slug.py slab cases/scenes/verification/slab_2000.toml "$out/slab.toml" $speed
common=(--quiet --force-new --threads "$threads" --set output.plots=false --set 'run.end_time="20 us"' --set 'output.fields=["velocity", "density", "pressure"]')
for pitch in 2e-3 1e-3; do
  slug=(--set body.water.pitch=$pitch --set "body.water.position=[0.0, 0.0, $pitch]" --set "body.water.speed=\"$speed m/s\"")
  nice "$foisph" run "$scene" --out "$out/penalty_$pitch" "${common[@]}" "${slug[@]}" >/dev/null
  nice "$foisph" run "$scene" --out "$out/penalty-d0_$pitch" "${common[@]}" "${slug[@]}" --set contact.water-wall.damping=0 >/dev/null
  nice "$foisph" run "$out/particles.toml" --out "$out/particles_$pitch" "${common[@]}" "${slug[@]}" >/dev/null
  half=$("$python" -c "print($pitch / 2)")
  nice "$foisph" run "$out/mirror.toml" --out "$out/mirror_$pitch" "${common[@]}" \
    --set body.water.pitch=$pitch --set "body.water.position=[0.0, 0.0, $half]" --set "body.water.speed=\"$speed m/s\"" \
    --set body.mirror.pitch=$pitch --set "body.mirror.position=[0.0, 0.0, -$half]" --set "body.mirror.speed=\"$speed m/s\"" >/dev/null
  nice "$foisph" run "$out/slab.toml" --out "$out/slab_$pitch" "${common[@]}" --set 'run.end_time="5 us"' \
    --set body.left.pitch=$pitch --set body.right.pitch=$pitch >/dev/null
done
"$python" docs/contact/fast_slug.py table "$out" docs/contact/fast_slug.md $speed

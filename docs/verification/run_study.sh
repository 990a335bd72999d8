#!/usr/bin/env bash
# Resolution study of the shock verification cases (Sod, Noh, Sedov)
# of cases/scenes/verification/: each scene at three or more pitches through
# `foisph run`, binned against its exact solution by `foisph compare`, then
# study.py draws the profiles (PNG) and writes the L1 errors against h with
# the observed order, the case figures and the cost to study.md.
# Runs go to docs/verification/runs/ (not committed); study.md and the PNG
# files are committed.
#   docs/verification/run_study.sh [THREADS]     (FOISPH, PYTHON override the binaries;
#   CASES="sod" runs only those cases, SOD_PITCHES those pitches of Sod)
set -euo pipefail
cd "$(dirname "$0")/../.."
threads=${1:-2}
foisph=${FOISPH:-build/tools/foisph}
python=${PYTHON:-python3}
out=docs/verification/runs
scenes=cases/scenes/verification
mkdir -p "$out"
# One run of the study and its comparison: study NAME SCENE EXACT COMPARE_ARGS -- SET_ARGS
study() {
  local name=$1 scene=$2 exact=$3 compare_args=$4
  shift 5
  nice "$foisph" run "$scenes/$scene" --out "$out/$name" --threads "$threads" --quiet --force-new "$@" >/dev/null
  # shellcheck disable=SC2086  # compare_args is a list of words
  "$foisph" compare "$out/$name" --exact "$exact" $compare_args --no-plot >/dev/null
}

# Sod: the cross-section stays 15 pitches wide (periodic in y and z), the
# tube [0, 1] m with its two end walls, both states and h = 2 pitch as in
# sod.toml.
cases=${CASES:-sod noh sedov}
for pitch in ${SOD_PITCHES:-0.02 0.014 0.01 0.007 0.005 0.0035 0.0025}; do
  [[ " $cases " == *" sod "* ]] || break
  w=$("$python" -c "print(15 * $pitch)")
  half=$("$python" -c "print(7.5 * $pitch)")
  sets=(--set "run.domain_max=[2.0, $w, $w]")
  for b in left right; do
    sets+=(--set "body.$b.pitch=$pitch" --set "body.$b.position=[0.5, $half, $half]" --set "body.$b.box_size=[0.5, $w, $w]")
  done
  sets+=(--set "body.left.mass=$("$python" -c "print(0.5 * $w * $w)")")
  sets+=(--set "body.right.mass=$("$python" -c "print(0.125 * 0.5 * $w * $w)")")
  sets+=(--set "wall.left_end.point=[0.0, $half, $half]" --set "wall.left_end.extent=[$w, $w, 0.0]")
  sets+=(--set "wall.right_end.point=[1.0, $half, $half]" --set "wall.right_end.extent=[$w, $w, 0.0]")
  study "sod_$pitch" sod.toml sod "--range 0,1 --bins 100" -- "${sets[@]}"
done

# Noh: one sphere body.
for pitch in 0.05 0.04 0.03; do
  [[ " $cases " == *" noh "* ]] || break
  study "noh_$pitch" noh.toml noh "--centre 0,0,0 --range 0,0.5 --bins 50" -- --set "body.sphere.pitch=$pitch"
done

# Sedov: the blast cube and the six boxes around it share one lattice.
for pitch in 0.06 0.04 0.03; do
  [[ " $cases " == *" sedov "* ]] || break
  sets=()
  for b in blast top bottom north south east west; do sets+=(--set "body.$b.pitch=$pitch"); done
  study "sedov_$pitch" sedov.toml sedov "--centre 0,0,0 --range 0,0.54 --bins 54" -- "${sets[@]}"
done

"$python" docs/verification/study.py "$out" docs/verification

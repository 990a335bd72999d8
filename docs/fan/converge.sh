#!/bin/sh
# C5 pitch convergence at the three impact heights (docs/cases.md C5): the
# bird at 14, 10, 7 and 5 mm through `foisph converge` (resumable: finished
# runs are kept), one shared preload file, then converge_table.py writes
# converge.md: the impulse sum, its face and leading-edge parts, the peak
# blade force and the eroded mass, each with its GCI (foisph gci).
# Run from the repository root after ./scripts/build.sh; RUNS (default
# runs/fan) receives the run folders; HEIGHTS (default "030 050 075")
# picks heights, SWEEP (default 0.014,0.01,0.007,0.005) the bird pitches in m.
set -e
RUNS=${RUNS:-runs/fan}
FOISPH=${FOISPH:-build/tools/foisph}
SCENE=cases/scenes/fan_bird.toml
. docs/fan/positions.sh
mkdir -p "$RUNS"
PRE="shell.fan.preload_file=\"$(cd "$RUNS" && pwd)/preload.h5\""
args=""
for h in ${HEIGHTS:-030 050 075}; do
  eval pos=\$POS_$h
  nice "$FOISPH" converge "$SCENE" --set-sweep "body.bird.pitch=${SWEEP:-0.014,0.01,0.007,0.005}" --set "$pos" --set "$PRE" \
    --set output.plots=false --out "$RUNS/converge_h$h" --threads 2 >/dev/null
  args="$args 0.${h#0}=$RUNS/converge_h$h"
done
# shellcheck disable=SC2086  # args is a list of words
/usr/bin/python3 docs/fan/converge_table.py docs/fan/converge.md $args

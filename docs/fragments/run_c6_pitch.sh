#!/bin/sh
# C6 at two hail pitches: the scene's 5 mm (run_c6.sh's runs in runs/c6)
# and 3.5 mm (runs/c6_p035), at 0.2 and 0.6 m above the root, the heights
# of the end-to-end tests; then c6_pitch.md (pitch_table.py). Run from the
# repository root after run_c6.sh (it shares that script's preload file).
set -e
RUNS=runs/c6_p035 HEIGHTS="020 060" PLOT="" PRELOAD=runs/c6/preload.h5 \
  EXTRA="--set body.hail_a.pitch=0.0035 --set body.hail_b.pitch=0.0035" docs/fragments/run_c6.sh
/usr/bin/python3 docs/fragments/pitch_table.py docs/fragments/c6_pitch.md \
  5=runs/c6/h020 5=runs/c6/h060 3.5=runs/c6_p035/h020 3.5=runs/c6_p035/h060

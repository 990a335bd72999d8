#!/bin/sh
# C6 hail on the reduced fan at the four impact heights of docs/cases.md C6,
# then the fragments of each run and the table/figure of
# docs/fragments/README.md. Run from the repository root after
# ./scripts/build.sh; RUNS (default runs/c6) receives the run folders;
# HEIGHTS (default "020 030 040 060", in cm) picks the heights, PLOT
# (default docs/fragments; empty: none) where plot_c6.py writes, EXTRA
# adds --set options to every run (the pitch study: run_c6_pitch.sh),
# PRELOAD (default RUNS/preload.h5) names the fan's preload file.
set -e
RUNS=${RUNS:-runs/c6}
HEIGHTS=${HEIGHTS:-020 030 040 060}
PLOT=${PLOT-docs/fragments}
FOISPH=${FOISPH:-build/tools/foisph}
SCENE=cases/scenes/fan_hail.toml
# Sphere noses at r = 0.42 m + height, at 10 and 195 deg from blade 1,
# 10 mm upstream of the most upstream leading edge within each sphere's
# radial footprint (docs/fan/blade_rule.py). The fan's relaxed preload is
# kept in one file for all four runs (the blade is C5's: see fan_bird.toml).
PRELOAD=${PRELOAD:-$RUNS/preload.h5}
mkdir -p "$RUNS" "$(dirname "$PRELOAD")"
PRE="shell.fan.preload_file=\"$(cd "$(dirname "$PRELOAD")" && pwd)/$(basename "$PRELOAD")\""
run() {
  case " $HEIGHTS " in *" ${1#h} "*) ;; *) return 0 ;; esac
  "$FOISPH" run "$SCENE" --out "$RUNS/$1" --set "body.hail_a.position=$2" --set "body.hail_b.position=$3" \
    --set "$PRE" $EXTRA
  "$FOISPH" fragments "$RUNS/$1"
  PLOTTED="$PLOTTED 0.${1#h0}=$RUNS/$1"
}
PLOTTED=""
run h020 '[0.61058, 0.10766, -0.10146]' '[-0.59887, -0.16047, -0.10146]'
run h030 '[0.70906, 0.12503, -0.1008]' '[-0.69547, -0.18635, -0.1008]'
run h040 '[0.80754, 0.14239, -0.09982]' '[-0.79206, -0.21223, -0.09982]'
run h060 '[1.0045, 0.17712, -0.09738]' '[-0.98524, -0.264, -0.09738]'
if [ -n "$PLOT" ]; then
  # shellcheck disable=SC2086 # one HEIGHT=RUNDIR argument per run
  /usr/bin/python3 docs/fragments/plot_c6.py "$PLOT" $PLOTTED
fi

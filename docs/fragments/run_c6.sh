#!/bin/sh
# C6 hail on the reduced fan at the four impact heights of docs/cases.md C6,
# then the fragments of each run and the table/figure of
# docs/fragments/README.md. Run from the repository root after
# ./scripts/build.sh; RUNS (default runs/c6) receives the run folders.
set -e
RUNS=${RUNS:-runs/c6}
FOISPH=${FOISPH:-build/tools/foisph}
SCENE=cases/scenes/fan_hail.toml
# Sphere noses at r = 0.42 m + height, at 10 and 195 deg from blade 1,
# 10 mm upstream of the leading edges at r + D/2 (see the scene's header).
run() {
  "$FOISPH" run "$SCENE" --out "$RUNS/$1" --set "body.hail_a.position=$2" --set "body.hail_b.position=$3" $EXTRA
  "$FOISPH" fragments "$RUNS/$1"
}
run h020 '[0.61058, 0.10766, -0.1007]' '[-0.59887, -0.16047, -0.1007]'
run h030 '[0.70906, 0.12503, -0.1007]' '[-0.69547, -0.18635, -0.1007]'
run h040 '[0.80754, 0.14239, -0.1000]' '[-0.79206, -0.21223, -0.1000]'
run h060 '[1.00450, 0.17712, -0.0965]' '[-0.98524, -0.26400, -0.0965]'
/usr/bin/python3 docs/fragments/plot_c6.py docs/fragments 0.2="$RUNS/h020" 0.3="$RUNS/h030" 0.4="$RUNS/h040" 0.6="$RUNS/h060"

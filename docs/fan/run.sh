#!/bin/sh
# C5 reduced fan at the three impact heights of docs/cases.md C5, with the
# composite blades and with the titanium leading-edge option, then the
# figures and tables of docs/fan/README.md (docs/fan and docs/fan/ti_le).
# Run from the repository root after ./scripts/build.sh; RUNS (default
# runs/fan) receives the run folders; extra arguments go to every run;
# PARTS (default "composite titanium") picks the blade designs to run.
set -e
PARTS=${PARTS:-composite titanium}
RUNS=${RUNS:-runs/fan}
FOISPH=${FOISPH:-build/tools/foisph}
SCENE=cases/scenes/fan_bird.toml
. docs/fan/positions.sh
TI='shell.fan.leading_edge_width="25 mm"'
TI_T='shell.fan.leading_edge_thickness="8 mm"'
# One relaxation per blade design: the first run writes the preload file,
# the others read it.
mkdir -p "$RUNS"
PRE="shell.fan.preload_file=\"$(cd "$RUNS" && pwd)/preload.h5\""
PRE_TI="shell.fan.preload_file=\"$(cd "$RUNS" && pwd)/preload_ti.h5\""
# The composite blades at the three heights first, then the titanium
# leading-edge option.
case " $PARTS " in *" composite "*)
  for h in 030 050 075; do
    eval pos=\$POS_$h
    "$FOISPH" run "$SCENE" --out "$RUNS/h$h" --set "$pos" --set "$PRE" "$@"
  done
  /usr/bin/python3 docs/fan/plot_fan.py docs/fan 0.3="$RUNS/h030" 0.5="$RUNS/h050" 0.75="$RUNS/h075" ;;
esac
case " $PARTS " in *" titanium "*)
  for h in 030 050 075; do
    eval pos=\$POS_$h
    "$FOISPH" run "$SCENE" --out "$RUNS/ti_h$h" --set "$pos" --set "$TI" --set "$TI_T" --set "$PRE_TI" "$@"
  done
  /usr/bin/python3 docs/fan/plot_fan.py docs/fan/ti_le 0.3="$RUNS/ti_h030" 0.5="$RUNS/ti_h050" 0.75="$RUNS/ti_h075" ;;
esac

#!/bin/sh
# How the C5 blade impulse depends on the blade setting (docs/fan/README.md):
# the scene's fan (face normal to v_r at the impact heights) turned so that
# the face is 3.7-6.1 deg off normal towards the leading edge (44 -> 15.7
# deg, face-normal at root and tip) and 3.9-6.3 deg towards the trailing
# edge (34 -> 5.7 deg), at the three heights; then their tables and the
# bird seen from the blades at 0.75 m for all three settings. Needs the runs
# of run.sh in RUNS (default runs/fan); run from the repository root.
set -e
RUNS=${RUNS:-runs/fan}
FOISPH=${FOISPH:-build/tools/foisph}
SCENE=cases/scenes/fan_bird.toml
. docs/fan/positions.sh
mkdir -p "$RUNS"
for setting in 44:15.7:le 34:5.7:te; do
  root=${setting%%:*}; rest=${setting#*:}; tip=${rest%%:*}; tag=${rest#*:}
  PRE="shell.fan.preload_file=\"$(cd "$RUNS" && pwd)/preload_$tag.h5\""
  for h in 030 050 075; do
    eval pos=\$POS_$h
    "$FOISPH" run "$SCENE" --out "$RUNS/${tag}_h$h" --set "$pos" --set shell.fan.twist_root=$root \
      --set shell.fan.twist_tip=$tip --set "$PRE" "$@"
  done
  /usr/bin/python3 docs/fan/plot_fan.py --no-damage --twist $root $tip docs/fan/setting_$tag 0.3="$RUNS/${tag}_h030" 0.5="$RUNS/${tag}_h050" \
    0.75="$RUNS/${tag}_h075"
done
/usr/bin/python3 docs/fan/plot_blade_frame.py docs/fan/blade_frame_075.png 0.75 \
  "towards the leading edge: 44 -> 15.7 deg=$RUNS/le_h075:44:15.7" \
  "the scene, face-normal: 35.8 -> 13.1 deg=$RUNS/h075:35.8:13.1" \
  "towards the trailing edge: 34 -> 5.7 deg=$RUNS/te_h075:34:5.7"

#!/bin/sh
# C5 reduced fan at the three impact heights of cases.md C5, then the
# figures and table of docs/fan/README.md. Run from the repository root
# after ./scripts/build.sh; RUNS (default runs/fan) receives the run folders.
set -e
RUNS=${RUNS:-runs/fan}
FOISPH=${FOISPH:-build/tools/foisph}
SCENE=cases/scenes/fan_bird.toml
# Bird axis at r = 0.42 m + height, 10 deg ahead of blade 1; nose 10 mm
# upstream of the leading edges at r + D/2 (see the scene's header).
"$FOISPH" run "$SCENE" --out "$RUNS/h030" "$@"
"$FOISPH" run "$SCENE" --out "$RUNS/h050" --set 'body.bird.position=[0.90602, 0.15976, -0.1232]' "$@"
"$FOISPH" run "$SCENE" --out "$RUNS/h075" --set 'body.bird.position=[1.15223, 0.20317, -0.1414]' "$@"
/usr/bin/python3 docs/fan/plot_fan.py docs/fan 0.3="$RUNS/h030" 0.5="$RUNS/h050" 0.75="$RUNS/h075"

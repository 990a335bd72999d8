#!/usr/bin/env bash
# Whole-run cost of C1 (bird on a rigid plate) for the README's performance
# table: particles, steps, wall time and ns per particle-step at 1 and 2
# threads.  usage: bench/c1_cost.sh [PITCH_M=4e-3] [END_TIME_S=2e-3]
set -euo pipefail
cd "$(dirname "$0")/.."
pitch=${1:-4e-3}
end=${2:-2e-3}
exe=build/tools/foisph
echo "| pitch (m) | threads | particles | steps | wall s | ns/particle-step | impulse N s | machine |"
echo "|---|---|---|---|---|---|---|---|"
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')
for threads in 1 2; do
  out=runs/bench_c1_${pitch}_${threads}
  "$exe" run cases/scenes/bird_plate.toml --set body.bird.pitch="$pitch" --set run.end_time="$end" \
    --set output.snapshot_interval=0 --threads "$threads" --out "$out" --quiet >/dev/null 2>&1
  python3 - "$out/summary.json" "$pitch" "$threads" "$cpu ($(nproc) cores)" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"| {sys.argv[2]} | {sys.argv[3]} | {s['particles']} | {s['steps']} | {s['wall_s']:.1f} | "
      f"{s['ns_per_particle_step']:.0f} | {s['impulse_Ns']:.1f} | {sys.argv[4]} |")
PY
done

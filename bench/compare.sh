#!/usr/bin/env bash
# The README's performance table: whole C1 runs (bird on a rigid plate,
# docs/cases.md C1) at the given pitches, each to END_TIME_S on THREADS
# threads, one row per run: case, particles, steps, wall s,
# ns/particle-step, peak RSS per particle, machine.
#   usage: bench/compare.sh [THREADS=2] [END_TIME_S=1.5e-3] [PITCH_M ...]
#   default pitches: 4e-3 3e-3 2e-3 (add 1.5e-3 for the source's largest bird,
#   about 800k particles: hours on two cores)
# FOISPH=path runs another executable (so that build/ can be rebuilt while
# the runs go on). Runs go to runs/compare/; a run whose summary.json
# already exists for the same pitch, end time and threads is read, not
# rerun (delete it to rerun).
set -euo pipefail
cd "$(dirname "$0")/.."
threads=${1:-2}
end=${2:-1.5e-3}
shift $(($# < 2 ? $# : 2))
pitches=("$@")
[ ${#pitches[@]} -eq 0 ] && pitches=(4e-3 3e-3 2e-3)
exe=${FOISPH:-build/tools/foisph}
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')
machine="$cpu, $(nproc) cores"
echo "| case | particles | steps | wall s | ns/particle-step | peak RSS / particle | threads | machine |"
echo "|---|---|---|---|---|---|---|---|"
for pitch in "${pitches[@]}"; do
  out=runs/compare/c1_${pitch}_${end}_${threads}
  if [ ! -f "$out/summary.json" ]; then
    "$exe" run cases/scenes/bird_plate.toml --set body.bird.pitch="$pitch" --set run.end_time="$end" \
      --set output.snapshot_interval=0 --threads "$threads" --out "$out" --force-new --quiet >/dev/null
  fi
  python3 - "$out/summary.json" "$pitch" "$end" "$machine" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
rss = s.get("peak_rss_bytes", 0) / s["particles"]
print(f"| C1 {float(sys.argv[2]) * 1e3:g} mm to {float(sys.argv[3]) * 1e3:g} ms | {s['particles']} | {s['steps']} | "
      f"{s['wall_s']:.1f} | {s['ns_per_particle_step']:.0f} | {rss:.0f} B | {s['threads']} | {sys.argv[4]} |")
PY
done

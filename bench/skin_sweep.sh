#!/usr/bin/env bash
# The Verlet skin against cost and memory: C1 (bird on a rigid plate,
# docs/cases.md C1) at one pitch to END_TIME_S on THREADS threads, once per
# skin (run.neighbour_skin, a fraction of h0). A larger skin lists more
# pairs (memory, and candidates the pair loop drops) and rebuilds less
# often; one row per skin: neighbour builds, listed pairs per particle at
# the end, wall s, ns/particle-step, the search and rate stages' seconds,
# peak RSS per particle.
#   usage: bench/skin_sweep.sh [PITCH_M=4e-3] [THREADS=2] [END_TIME_S=1.5e-3] [SKIN ...]
#   default skins: 0.1 0.15 0.2 0.3 0.4 0.6
# Runs go to runs/skin/; a finished run is read, not rerun (delete it to rerun).
set -euo pipefail
cd "$(dirname "$0")/.."
pitch=${1:-4e-3}
threads=${2:-2}
end=${3:-1.5e-3}
shift $(($# < 3 ? $# : 3))
skins=("$@")
[ ${#skins[@]} -eq 0 ] && skins=(0.1 0.15 0.2 0.3 0.4 0.6)
exe=build/tools/foisph
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')
echo "C1 ${pitch} m to ${end} s, ${threads} threads, $cpu, $(nproc) cores"
echo
echo "| skin / h0 | builds | steps | listed pairs / particle | wall s | ns/particle-step | neighbour search s | rates s | peak RSS / particle |"
echo "|---|---|---|---|---|---|---|---|---|"
for skin in "${skins[@]}"; do
  out=runs/skin/c1_${pitch}_${end}_${threads}_skin${skin}
  if [ ! -f "$out/summary.json" ]; then
    "$exe" run cases/scenes/bird_plate.toml --set body.bird.pitch="$pitch" --set run.end_time="$end" \
      --set run.neighbour_skin="$skin" --set output.snapshot_interval=0 --threads "$threads" --out "$out" \
      --force-new --quiet >/dev/null
  fi
  python3 - "$out/summary.json" "$skin" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
st = s["stage_seconds"]
print(f"| {sys.argv[2]} | {s['neighbour_builds']} | {s['steps']} | {s['neighbour_pairs'] / s['particles']:.1f} | "
      f"{s['wall_s']:.1f} | {s['ns_per_particle_step']:.0f} | {st['neighbour_search']:.1f} | {st['sph_rates']:.1f} | "
      f"{s['peak_rss_bytes'] / s['particles']:.0f} B |")
PY
done

# Sourced by run_sensitivity.sh and run_drift.sh: one impact run of the
# contact studies, the projectile BODY at PITCH m with its nose one pitch
# above the plate, to END (3 L/v after first contact), no snapshots or plots.
#   run_impact SCENE OUT_DIR BODY PITCH END [--set ...]
# Needs foisph and threads set by the caller.
run_impact() {
  local scene=$1 dir=$2 body=$3 pitch=$4 end=$5
  shift 5
  nice "$foisph" run "$scene" --out "$dir" --threads "$threads" --quiet --force-new \
    --set body.$body.pitch=$pitch --set "body.$body.position=[0.0, 0.0, $pitch]" --set "run.end_time=\"$end\"" \
    --set output.snapshot_interval=0 --set output.plots=false "$@" >/dev/null
}

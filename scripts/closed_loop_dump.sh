#!/usr/bin/env bash
# One closed-loop run of experiments/configs/paper.toml (600 s, warm-up 100 s) that dumps every
# N-th problem the backend solves, for the instance sets of data/dense/ (make_dense_sets.sh,
# make_hard_closed_loop_sets.sh); skipped when WORK/runs/GROUP already holds a finished run.
# usage: scripts/closed_loop_dump.sh BIN_DIR WORK GROUP SEED N [--set key=value ...]
#   run in WORK/runs/GROUP, dumps in WORK/inst/GROUP
set -euo pipefail
bin=$1 work=$2 group=$3 seed=$4 every=$5
shift 5
[ -f "$work/runs/$group/metrics.json" ] && exit 0
rm -rf "$work/inst/$group"
"$bin/overtake" simulate --quiet --config experiments/configs/paper.toml --set sim.duration=600 \
  --set sim.warmup=100 --set sim.seed="$seed" --set sim.trajectory_interval=0 "$@" \
  --out "$work/runs/$group" --dump-instances "$work/inst/$group" --dump-every "$every" > /dev/null

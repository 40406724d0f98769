#!/usr/bin/env bash
# make reproduce: the paper's result figures at full size. (1) the flow sweep
# (experiments/sweeps/reproduce-flow.toml: 7 flows x 5 modes x 5 seeds, 1 h each), (2) the
# penetration sweep (reproduce-penetration.toml: 10 penetrations x 5 modes x 5 seeds), each with
# its report (success ratio and attempts per CAV over flow or penetration, solve-time
# distributions against the 500 ms budget, report.md with the claims checked on the data), and
# (3) the space-time trajectory figure of one cooperative run. Resumable: a rerun keeps every
# finished run and runs the rest. Everything lands in OUT (default out/reproduce); the wall
# time of each stage is printed and kept in OUT/wall_times.txt.
#   scripts/reproduce.sh [BUILD_DIR [OUT]]
#   REPRODUCE_FLOW=file.toml REPRODUCE_PENETRATION=file.toml: other sweeps for parts (1) and (2),
#   e.g. the CI smoke's experiments/sweeps/reproduce-smoke-{flow,penetration}.toml; part (3)
#   draws the point seed=1_flow=6_mode=cooperative of the flow sweep, which must have it.
set -euo pipefail
build_dir=${1:-build}
out=${2:-out/reproduce}
jobs=${JOBS:-$(nproc)}
flow_sweep=${REPRODUCE_FLOW:-experiments/sweeps/reproduce-flow.toml}
penetration_sweep=${REPRODUCE_PENETRATION:-experiments/sweeps/reproduce-penetration.toml}
overtake="$build_dir/bin/overtake"
mkdir -p "$out"
start=$(date +%s)
stage() {  # name, then the command
  local name=$1; shift
  local t0; t0=$(date +%s)
  "$@"
  local t1; t1=$(date +%s)
  echo "$name: $((t1 - t0)) s" | tee -a "$out/wall_times.txt"
}
echo "reproduce: $(date -u +%FT%TZ), commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown), $jobs jobs," \
  "$flow_sweep, $penetration_sweep" >> "$out/wall_times.txt"
stage "sweep flow" "$overtake" sweep --config "$flow_sweep" --out "$out/flow" --jobs "$jobs"
stage "report flow" "$overtake" report "$out/flow"
stage "sweep penetration" "$overtake" sweep --config "$penetration_sweep" --out "$out/penetration" --jobs "$jobs"
stage "report penetration" "$overtake" report "$out/penetration"
# The space-time figure of the paper's trajectory plot: cooperative mode at the paper's flow.
run="$out/flow/runs/seed=1_flow=6_mode=cooperative"
stage "space-time figure" bash experiments/figures/space_time.sh "$run"
echo "total: $(($(date +%s) - start)) s" | tee -a "$out/wall_times.txt"
echo "reports: $out/flow/report/report.md, $out/penetration/report/report.md; trajectories: $run/space_time.png"

#!/usr/bin/env bash
# make run: the demo. (1) every backend on the public instance set, a latency table;
# (2) the short mixed-traffic demo in SUMO in the three information modes, a metrics table
# and figures (space-time trajectories, overtaking by mode). Everything lands in out/demo/.
set -euo pipefail
build_dir=${1:-build}
overtake="$build_dir/bin/overtake"
out=out/demo
mkdir -p "$out"

echo "== solvers on data/instances (130 paper-sized MI-MPC instances) =="
for backend in bnb enum ipopt-round nlopt-round; do
  "$overtake" solve --backend "$backend" data/instances/*.json > "$out/solutions-$backend.jsonl" || true
done
python3 scripts/summarize_solutions.py "$out"/solutions-*.jsonl

if "$overtake" simulate --help >/dev/null 2>&1; then
  echo
  echo "== closed loop in SUMO: experiments/configs/demo.toml in three modes =="
  for mode in single cooperative global; do
    "$overtake" simulate --config experiments/configs/demo.toml --set cav.mode="$mode" \
      --out "$out/sim-$mode" > /dev/null 2> "$out/sim-$mode.log"
    bash experiments/figures/space_time.sh "$out/sim-$mode" > /dev/null
  done
  python3 scripts/summarize_runs.py "$out"/sim-single "$out"/sim-cooperative "$out"/sim-global \
    --figure "$out/overtakes_by_mode.png"
  echo "figures: $out/sim-*/space_time.png, $out/overtakes_by_mode.png"
fi

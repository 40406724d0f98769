#!/usr/bin/env bash
# make run: the demo. (1) every backend on the public instance set, a latency table;
# (2) the short mixed-traffic demo in SUMO in the three information modes, a metrics table
# and figures (space-time trajectories, overtaking by mode); (3) the quick flow sweep and its
# report: the paper's success-ratio and attempts-per-CAV figures over flow rate, and solve
# times against the control budget. Everything lands in out/demo/.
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
  echo "== closed loop in SUMO: experiments/configs/demo.toml in three modes, safe and paper controllers =="
  runs=()
  for profile in safe paper; do
    for mode in single cooperative global; do
      run="sim-$mode"; [ "$profile" = paper ] && run="sim-$mode-paper"
      "$overtake" simulate --config experiments/configs/demo.toml --set cav.mode="$mode" \
        --set control.profile="$profile" --out "$out/$run" > /dev/null 2> "$out/$run.log"
      bash experiments/figures/space_time.sh "$out/$run" > /dev/null
      runs+=("$out/$run")
    done
  done
  python3 scripts/summarize_runs.py "${runs[@]}" --figure "$out/overtakes_by_mode.png"
  echo "figures: $out/sim-*/space_time.png, $out/overtakes_by_mode.png"
fi

if "$overtake" sweep --help >/dev/null 2>&1; then
  echo
  echo "== the quick flow sweep (experiments/sweeps/quick.toml: 3 flows x 3 modes x 2 seeds) =="
  "$overtake" sweep --config experiments/sweeps/quick.toml --out "$out/sweep-quick" > "$out/sweep-quick.log" 2>&1
  "$overtake" report "$out/sweep-quick" > "$out/report-quick.log" 2>&1
  # The report's first table, narrowed to the paper's metrics (report.md has every column, and
  # then the "Why no pass" table).
  awk -F'|' '/^\| flow/ {t++} t == 1 && (/^\| flow/ || /^\| [0-9]/) {printf "%-6s %-12s %-20s %-20s %-16s %-10s\n", $2, $3, $5, $6, $8, $18}' \
    "$out/sweep-quick/report/report.md"
  echo "figures: $out/sweep-quick/report/*.png"
fi

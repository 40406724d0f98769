#!/usr/bin/env bash
# Regenerates the dense and hard instance sets of data/dense/ (data/dense/README.md):
#   random/  60 random scenes with 7 vehicles in platoons (generate_instances --kind dense_platoons)
#   sim/     25 instances from each of 12 closed-loop runs (paper.toml, flows 8-14, every mode),
#            a uniform sample of every problem the backend solves there (stay, pass, committed, ...)
#   hard/    the 40 sim instances and the 20 random ones (of 400 drawn) with the most bnb nodes
#            (solved without a time limit, so that the node counts do not depend on the machine)
# usage: scripts/make_dense_sets.sh [BUILD_DIR] [WORK_DIR]   (about 15 min on 2 cores)
set -euo pipefail
build=${1:-build}
work=${2:-out/dense-sets}
bin="$build/bin"
mkdir -p "$work/solved"
rm -rf data/dense/random data/dense/sim data/dense/hard

"$bin/generate_instances" --kind dense_platoons --count 60 --seed 30000 --out data/dense/random
"$bin/generate_instances" --kind dense_platoons --count 400 --seed 30000 --out "$work/random"
ls "$work"/random/*.json | xargs "$bin/overtake" solve --backend bnb --set solver.bnb.time_limit_ms=60000 > "$work/solved/random.jsonl"

sim=()
for flow in 8 10 12 14; do
  for mode in single cooperative global; do
    group="$mode-$flow"
    scripts/closed_loop_dump.sh "$bin" "$work" "$group" 7 7 --set traffic.flow="$flow" --set cav.mode="$mode"
    find "$work/inst/$group" -name '*.json' | sort | xargs "$bin/overtake" solve --backend bnb --set solver.bnb.time_limit_ms=60000 \
      > "$work/solved/$group.jsonl"
    sim+=("$work/solved/$group.jsonl")
  done
done

python3 scripts/select_hard_instances.py "${sim[@]}" --sample-per-group 25 --sample-out data/dense/sim \
  --hard 40 --hard-out data/dense/hard
python3 scripts/select_hard_instances.py "$work/solved/random.jsonl" --hard 20 --hard-out data/dense/hard

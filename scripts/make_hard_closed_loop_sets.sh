#!/usr/bin/env bash
# Regenerates data/dense/hard-safe/ and data/dense/hard-paper/ (data/dense/README.md): the
# closed-loop problems with the most bnb search nodes, from 24 short runs of
# experiments/configs/paper.toml (600 s, warm-up 100 s, seed 11) at flows 8, 10, 12 and 14
# veh/min per direction in the single, cooperative and global modes, with the safe profile
# (hard-safe/) and the paper's profile (hard-paper/). Every third problem of each run is
# dumped and solved by bnb with a node limit of 10^7 and no practical time limit, so that the
# node counts, and the choice, do not depend on the machine; then the 40 with the most nodes
# per profile, at most 6 from one run, are copied as <mode>-<flow>-<name>.
# usage: scripts/make_hard_closed_loop_sets.sh [BUILD_DIR] [WORK_DIR]   (about 12 min on 2 cores)
set -euo pipefail
build=${1:-build}
work=${2:-out/hard-sets}
bin="$(cd "$build/bin" && pwd)"
mkdir -p "$work/solved"

for profile in safe paper; do
  solved=()
  for flow in 8 10 12 14; do
    for mode in single cooperative global; do
      group="$profile/$mode-$flow"
      nice -n 10 scripts/closed_loop_dump.sh "$bin" "$work" "$group" 11 3 --set traffic.flow="$flow" \
        --set cav.mode="$mode" --set control.profile="$profile"
      mkdir -p "$work/solved/$profile"
      out="$work/solved/$profile/$mode-$flow.jsonl"
      if [ ! -s "$out" ]; then
        find "$work/inst/$group" -name '*.json' | sort |
          parallel -j2 --keep-order -N200 nice -n 10 "$bin/overtake" solve --backend bnb \
            --set solver.bnb.node_limit=10000000 --set solver.bnb.time_limit_ms=600000 {} > "$out.part"
        mv "$out.part" "$out"
      fi
      solved+=("$out")
    done
  done
  rm -rf "data/dense/hard-$profile"
  python3 scripts/select_hard_instances.py "${solved[@]}" --hard 40 --hard-max-per-group 6 \
    --hard-out "data/dense/hard-$profile"
done

#!/usr/bin/env bash
# Copies the small files of a sweep's finished runs (what `overtake report` and a resumed
# `overtake sweep` read: point.json, config.toml, metrics.json, timing.json, events.csv) and
# the sweep's own files to a folder that can be committed; the large per-step outputs
# (trajectories.csv, solves.csv, network/) stay behind.
# usage: scripts/keep_sweep_results.sh SWEEP_DIR DEST_DIR
set -euo pipefail
src=${1:?usage: keep_sweep_results.sh SWEEP_DIR DEST_DIR}
dst=${2:?usage: keep_sweep_results.sh SWEEP_DIR DEST_DIR}
[ -d "$src/runs" ] || { echo "keep_sweep_results: $src/runs: no such folder (not a sweep?)" >&2; exit 2; }
mkdir -p "$dst/runs"
for f in sweep.json summary.csv; do [ -f "$src/$f" ] && cp "$src/$f" "$dst/$f"; done
kept=0
for run in "$src"/runs/*/; do
  id=$(basename "$run")
  [ -f "$run/metrics.json" ] || continue  # unfinished or failed: nothing to keep
  mkdir -p "$dst/runs/$id"
  for f in point.json config.toml metrics.json timing.json events.csv; do
    [ -f "$run/$f" ] && cp "$run/$f" "$dst/runs/$id/$f"
  done
  kept=$((kept + 1))
done
echo "keep_sweep_results: $kept finished runs of $src in $dst"

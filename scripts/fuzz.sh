#!/usr/bin/env bash
# Runs every libFuzzer target of fuzz/ for a bounded time each (`make fuzz`, CI).
# Usage: scripts/fuzz.sh BUILD_DIR SECONDS [TARGET...]   (default: every target)
# Each target starts from its committed seeds (fuzz/corpus/<target>/, read only) and from what
# earlier runs found (BUILD_DIR/fuzz-corpus/<target>/, where new inputs go). A crash, a
# sanitizer report, a leak or an input slower than 10 s fails the run; libFuzzer leaves the
# input in BUILD_DIR/fuzz-artifacts/ (rerun: BUILD_DIR/bin/fuzz_<target> FILE).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: scripts/fuzz.sh BUILD_DIR SECONDS [TARGET...]}
seconds=${2:?usage: scripts/fuzz.sh BUILD_DIR SECONDS [TARGET...]}
shift 2
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(instance_json run_config sweep_spec exact_agreement)

mkdir -p "$build/fuzz-artifacts"
for t in "${targets[@]}"; do
  corpus="$build/fuzz-corpus/$t"
  mkdir -p "$corpus"
  log="$build/fuzz-artifacts/$t.log"
  # -close_fd_mask=1: solver libraries' stdout is noise; the reports are on stderr.
  if ! "$build/bin/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -close_fd_mask=1 \
       -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$t-" "$corpus" "fuzz/corpus/$t" >"$log" 2>&1; then
    tail -n 60 "$log" >&2
    echo "fuzz: $t FAILED (log $log)" >&2
    exit 1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  echo "fuzz: $t ok: ${seconds} s, $runs executions ($rate/s), corpus $(ls "$corpus" | wc -l) + $(ls "fuzz/corpus/$t" | wc -l) seeds"
done

#!/usr/bin/env bash
# make bench: the latency suites. Medians and tails, ratios measured in the same run.
set -euo pipefail
build_dir=${1:-build}
bin="$build_dir/bin"
mkdir -p out/bench
# Extra instance folders (e.g. a fresh --dump-instances folder) can be passed as arguments.
extra=()
for dir in "${@:2}"; do extra+=(--instances="$dir"); done
echo "== backend latency (data/instances, data/sim-instances/h20 ${extra[*]}) =="
"$bin/backend_latency_benchmark" "${extra[@]}" --benchmark_min_time=0.05 \
  --benchmark_out=out/bench/backends.json --benchmark_out_format=json | tee out/bench/backends.txt | sed -n '/Per-instance median/,$p'
echo "== QP solver =="
"$bin/qp_benchmark" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_out=out/bench/qp.json --benchmark_out_format=json | tee out/bench/qp.txt | grep -E "median|Benchmark"
echo "== start-up of whole processes (fork to exit) =="
"$bin/startup_benchmark" --benchmark_repetitions=10 --benchmark_report_aggregates_only=true \
  --benchmark_out=out/bench/startup.json --benchmark_out_format=json | tee out/bench/startup.txt | grep -E "median|Benchmark"
echo "== bnb on the dense and the sparse node-QP path, H = 10..160 (every fourth scene) =="
"$bin/sparse_qp_benchmark" --instances=32 --benchmark_out=out/bench/sparse_qp.json --benchmark_out_format=json \
  | tee out/bench/sparse_qp.txt | sed -n '/bnb solve time/,$p'
if [ -x "$bin/rounding_benchmark" ]; then
  echo "== rounding backends against bnb =="
  "$bin/rounding_benchmark" | tee out/bench/rounding.txt | tail -n 20
fi

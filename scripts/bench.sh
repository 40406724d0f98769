#!/usr/bin/env bash
# make bench: the latency suites. Medians and tails, ratios measured in the same run.
# BENCH_SUITES picks suites (default: all), e.g. `make bench BENCH_SUITES=scaling`.
# BENCH_FILTER=REGEX runs only the benchmarks whose name matches (Google Benchmark's
# --benchmark_filter, given to every Google Benchmark suite; the Python suite takes none), e.g. the
# CI smoke (.ci/run). A filtered run is not a measurement: it writes to out/bench-filtered/ and
# its report there, never to out/bench/, docs/benchmarks.md or docs/figures/.
set -euo pipefail
build_dir=${1:-build}
bin="$build_dir/bin"
suites=" ${BENCH_SUITES:-backends qp startup sparse rounding scaling python} "
want() { [[ "$suites" == *" $1 "* ]]; }
out=out/bench report=docs/benchmarks.md figures=docs/figures/benchmarks
filter=()
if [ -n "${BENCH_FILTER:-}" ]; then
  out=out/bench-filtered report=out/bench-filtered/benchmarks.md figures=out/bench-filtered/figures
  filter=(--benchmark_filter="$BENCH_FILTER")
fi
mkdir -p "$out"
{
  echo "date: $(date -u +%FT%TZ), commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "cpu: $(lscpu 2>/dev/null | sed -n 's/^Model name: *//p'), $(nproc) cores"
  echo "memory: $(awk '/MemTotal/ {printf "%.1f GiB", $2 / 1048576}' /proc/meminfo)"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$out"/machine.txt
# Extra instance folders (e.g. a fresh --dump-instances folder) can be passed as arguments.
extra=()
for dir in "${@:2}"; do extra+=(--instances="$dir"); done
if want backends; then
  echo "== backend latency (data/instances, data/sim-instances/h20, data/dense/{sim,random,hard,hard-safe,hard-paper} ${extra[*]}) =="
  "$bin/backend_latency_benchmark" "${extra[@]}" "${filter[@]}" --benchmark_min_time=0.05 \
    --benchmark_out="$out"/backends.json --benchmark_out_format=json | tee "$out"/backends.txt | sed -n '/Per-instance median/,$p'
fi
if want qp; then
  echo "== QP solver =="
  "$bin/qp_benchmark" "${filter[@]}" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_out="$out"/qp.json --benchmark_out_format=json | tee "$out"/qp.txt | grep -E "median|Benchmark"
fi
if want startup; then
  echo "== start-up of whole processes (fork to exit) =="
  "$bin/startup_benchmark" "${filter[@]}" --benchmark_repetitions=10 --benchmark_report_aggregates_only=true \
    --benchmark_out="$out"/startup.json --benchmark_out_format=json | tee "$out"/startup.txt | grep -E "median|Benchmark"
fi
if want sparse; then
  echo "== bnb on the dense and the sparse node-QP path, H = 10..160 (every fourth scene) =="
  "$bin/sparse_qp_benchmark" "${filter[@]}" --instances=32 --benchmark_out="$out"/sparse_qp.json --benchmark_out_format=json \
    | tee "$out"/sparse_qp.txt | sed -n '/bnb solve time/,$p'
fi
if want rounding && [ -x "$bin/rounding_benchmark" ]; then
  echo "== rounding backends against bnb =="
  "$bin/rounding_benchmark" "${filter[@]}" | tee "$out"/rounding.txt | tail -n 20
fi
if want scaling && [ -x "$bin/scaling_benchmark" ]; then
  # Every backend over H (Ts scaled, Ts fixed) and over the number of vehicles: 10 seeded scenes
  # per point, each solved until 0.05 s of solving (at least once), 2 s limit per solve; about
  # 4-5 minutes on the 2-core machine. Tables, exponents.csv and one figure per axis in
  # out/bench/scaling/, the figures also in docs/figures/benchmarks/.
  echo "== scaling over H and the number of vehicles =="
  start=$SECONDS
  mkdir -p "$out"/scaling "$figures"
  "$bin/scaling_benchmark" "${filter[@]}" --benchmark_min_time=0.05 --out="$out"/scaling \
    --benchmark_out="$out"/scaling/benchmark.json --benchmark_out_format=json \
    > "$out"/scaling/benchmark.txt
  sed -n '/^== /,$p' "$out"/scaling/benchmark.txt
  python3 benchmarks/scaling/plot_scaling.py "$out"/scaling | xargs -I{} cp {} "$figures"/
  echo "(scaling part: $((SECONDS - start)) s)"
fi
if want python && [ -d "$build_dir/python/overtake" ]; then
  # Two Python threads solving at once against one (overtake.solve releases the GIL).
  echo "== Python: two threads solving at once =="
  python=$(sed -n 's/^PYTHON = "\(.*\)"$/\1/p' "$build_dir/python/overtake/_build.py")
  PYTHONPATH="$build_dir/python" "$python" benchmarks/python/gil_release.py | tee "$out"/python_gil.txt
fi
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out"/machine.txt
python3 scripts/bench_report.py "$out" "$report"

#!/usr/bin/env bash
# make run: solve the public instance set with the default backend and print a table.
set -euo pipefail
build_dir=${1:-build}
overtake="$build_dir/bin/overtake"
shopt -s nullglob
instances=(data/instances/*.json)
if [ ${#instances[@]} -eq 0 ]; then echo "no instances in data/instances" >&2; exit 1; fi
mkdir -p out
"$overtake" solve "${instances[@]}" > out/solutions.jsonl
python3 - out/solutions.jsonl <<'PY'
import json, sys, statistics
rows = [json.loads(l) for l in open(sys.argv[1])]
print(f"{'instance':<28} {'status':<12} {'objective':>12} {'ms':>9} {'nodes':>7}")
for r in rows:
    obj = f"{r['objective']:.4f}" if 'objective' in r else '-'
    print(f"{r['instance'].split('/')[-1]:<28} {r['status']:<12} {obj:>12} {r['solve_time_ms']:>9.3f} {r['nodes']:>7}")
t = sorted(r['solve_time_ms'] for r in rows)
print(f"\n{len(rows)} instances, backend {rows[0]['backend']}: median {statistics.median(t):.3f} ms, max {t[-1]:.3f} ms")
PY

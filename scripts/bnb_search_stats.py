#!/usr/bin/env python3
"""Search statistics of an exact backend per instance set, and agreement with a reference.

    scripts/bnb_search_stats.py DIR [--ref REFDIR] [--time-ref OLDDIR]

DIR (and REFDIR, OLDDIR) hold one `overtake solve` JSON Lines file per set (SET.jsonl). Per
set it prints the statuses, the root gap (objective minus stats.root_bound over the
instances solved to optimality: median, p90, max, and the summed gap), nodes and QPs (median,
p90, p99, max, sum), solve_time_ms (median, p90, p99, max) and the summed cpu_time_ms. With --ref it compares every
instance's status and objective with REFDIR's (objective to 1e-6 absolute + 1e-6 relative,
the default gap tolerance) and exits 1 on any difference; with --time-ref it adds the ratio of
median and summed solve times and of summed CPU times to OLDDIR's (measured in the same run, so the load is shared).
Node and QP counts are deterministic; times are not.
"""
import argparse
import json
import pathlib
import sys

from summarize_solutions import percentile  # linear interpolation between ranks


def read(path):
    out = {}
    for line in open(path, encoding="utf-8"):
        if line.strip():
            r = json.loads(line)
            out[r["instance"]] = r
    return out


def quantiles(values):
    return [percentile(values, q) for q in (0.5, 0.9, 0.99)] + [max(values) if values else float("nan")]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir")
    parser.add_argument("--ref")
    parser.add_argument("--time-ref")
    args = parser.parse_args()
    files = sorted(pathlib.Path(args.dir).glob("*.jsonl"))
    differences = 0
    print(f"{'set':<13} {'n':>4} {'statuses':<24} {'gap p50':>8} {'gap p90':>8} {'gap max':>8} {'gap sum':>9}"
          f" {'nodes p50/p90/p99/max':>26} {'nodes sum':>10} {'QPs sum':>9}"
          f" {'ms p50/p90/p99/max':>30} {'cpu ms sum':>10}"
          + (" {:>9} {:>9} {:>9}".format("t/old p50", "t/old sum", "cpu/old") if args.time_ref else ""))
    for path in files:
        rows = read(path)
        rs = list(rows.values())
        statuses = {}
        for r in rs:
            statuses[r["status"]] = statuses.get(r["status"], 0) + 1
        gaps = [r["objective"] - r["stats"]["root_bound"] for r in rs if r["status"] == "optimal"]
        nodes = [r["stats"]["nodes_explored"] for r in rs]
        qps = [r["stats"]["qps_solved"] for r in rs]
        times = [r["solve_time_ms"] for r in rs]
        cpu = [r.get("cpu_time_ms", r["solve_time_ms"]) for r in rs]
        status_text = " ".join(f"{k}:{v}" for k, v in sorted(statuses.items()))
        nq = quantiles(nodes)
        tq = quantiles(times)
        line = (f"{path.stem:<13} {len(rs):>4} {status_text:<24} {percentile(gaps, .5):>8.3f} {percentile(gaps, .9):>8.2f}"
                f" {max(gaps) if gaps else float('nan'):>8.2f} {sum(gaps):>9.1f}"
                f" {'/'.join(f'{v:.0f}' for v in nq):>26} {sum(nodes):>10} {sum(qps):>9}"
                f" {'/'.join(f'{v:.3g}' for v in tq):>30} {sum(cpu):>10.1f}")
        if args.time_ref:
            old = read(pathlib.Path(args.time_ref) / path.name)
            old_times = [r["solve_time_ms"] for r in old.values()]
            old_cpu = [r.get("cpu_time_ms", r["solve_time_ms"]) for r in old.values()]
            line += (f" {percentile(times, .5) / percentile(old_times, .5):>9.2f} {sum(times) / sum(old_times):>9.2f}"
                     f" {sum(cpu) / sum(old_cpu):>9.2f}")
        print(line)
        if args.ref:
            ref = read(pathlib.Path(args.ref) / path.name)
            for name, r in rows.items():
                other = ref.get(name)
                if other is None:
                    print(f"  {name}: missing in the reference")
                    differences += 1
                    continue
                if r["status"] != other["status"]:
                    print(f"  {name}: status {r['status']} vs {other['status']}")
                    differences += 1
                elif "objective" in r and abs(r["objective"] - other["objective"]) > 1e-6 + 1e-6 * abs(other["objective"]):
                    print(f"  {name}: objective {r['objective']!r} vs {other['objective']!r}")
                    differences += 1
    if args.ref:
        print(f"agreement with {args.ref}: {differences} differences")
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main())

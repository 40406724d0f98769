"""Latency and outcome table of `overtake solve` JSON Lines files, one row per backend."""
import json
import sys


def percentile(values, q):
    values = sorted(values)
    if not values:
        return float("nan")
    pos = q * (len(values) - 1)
    lo = int(pos)
    hi = min(lo + 1, len(values) - 1)
    return values[lo] + (pos - lo) * (values[hi] - values[lo])


def main(paths):
    rows = {}
    for path in paths:
        for line in open(path):
            r = json.loads(line)
            rows.setdefault(r["backend"], []).append(r)
    best = {}
    for r in rows.get("bnb", []):
        if r["status"] == "optimal":
            best[r["instance"]] = r["objective"]
    print(f"{'backend':<12} {'n':>4} {'optimal':>8} {'feasible':>9} {'infeas.':>8} {'no plan':>8}"
          f" {'median ms':>10} {'p99 ms':>9} {'max ms':>9} {'gap p50':>8} {'gap max':>8}")
    for backend, rs in rows.items():
        times = [r["solve_time_ms"] for r in rs]
        count = lambda *s: sum(1 for r in rs if r["status"] in s)
        gaps = [r["objective"] - best[r["instance"]] for r in rs if "objective" in r and r["instance"] in best]
        print(f"{backend:<12} {len(rs):>4} {count('optimal'):>8} {count('feasible'):>9} {count('infeasible'):>8}"
              f" {count('no_solution', 'time_limit', 'error'):>8} {percentile(times, .5):>10.3f}"
              f" {percentile(times, .99):>9.3f} {max(times):>9.3f}"
              f" {percentile(gaps, .5):>8.3f} {max(gaps) if gaps else float('nan'):>8.3f}")
    print("(gap: objective minus bnb's proven optimum on the same instance)")


if __name__ == "__main__":
    main(sys.argv[1:])

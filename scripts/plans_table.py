#!/usr/bin/env python3
"""The plan-sharing tables (docs/plan_sharing.md) from the run folders of plans sweeps.

usage: plans_table.py SWEEP_DIR [SWEEP_DIR ...]   (e.g. out/plans out/plans-penetration)

Reads SWEEP_DIR/runs/*/metrics.json, timing.json and config.toml and groups the runs by
(axis value, mode, v2v.share_plans), the axis being traffic.flow, or traffic.penetration
when the flow does not vary. Prints, per mode, a Markdown table per axis value: each measure
without and with plans (mean over seeds +- the 95 % t-interval half-width) and the gain,
plans minus no plans paired by seed, with its 95 % t-interval.
"""
import math
import pathlib
import statistics
import sys
import tomllib

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from safety_table import COLUMNS, T95, cell, value  # noqa: E402  (the same measures and cells)

import json  # noqa: E402

EXTRA = [  # further safety measures
    ("conflicts head-on", "conflicts_head_on", "{:.1f}"),
    ("conflicts own lane", "conflicts_own_lane", "{:.1f}"),
    ("HDV hard brakes", "hdv_hard_brakes", "{:.1f}"),
    ("min TTC s", "min_ttc_s", "{:.2f}"),
]
MEASURES = COLUMNS + EXTRA


def load(dirs):
    runs = []
    for d in dirs:
        for folder in sorted(pathlib.Path(d, "runs").glob("*")):
            try:
                metrics = json.loads((folder / "metrics.json").read_text())
                timing = json.loads((folder / "timing.json").read_text())
                config = tomllib.loads((folder / "config.toml").read_text())
            except (OSError, ValueError):
                continue  # a run that has not finished
            runs.append({
                "flow": config["traffic"]["flow"],
                "penetration": config["traffic"]["penetration"],
                "seed": config["sim"]["seed"],
                "mode": metrics.get("mode"),
                "plans": bool(config.get("v2v", {}).get("share_plans", False)),
                "run": (metrics, timing),
            })
    return runs


def paired_gain(pairs, fmt):
    """Mean of (with - without) over seeds, with a 95 % t half-width (n >= 2)."""
    d = [b - a for a, b in pairs if a is not None and b is not None and not (math.isnan(a) or math.isnan(b))]
    if not d:
        return "–"
    mean = statistics.fmean(d)
    sign = "+" if mean >= 0 else ""
    if len(d) < 2:
        return sign + fmt.format(mean)
    half = T95.get(len(d), 1.96) * statistics.stdev(d) / math.sqrt(len(d))
    return sign + fmt.format(mean) + " ± " + fmt.format(half)


def wilson(k, n, z=1.96):
    """Wilson score interval of k successes in n trials."""
    if n == 0:
        return (math.nan, math.nan)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (centre - half, centre + half)


def pooled_success(runs):
    """Successes / attempts over the seeds' runs, with its Wilson interval."""
    k = sum(r[0]["successes"] for r in runs)
    n = sum(r[0]["attempts"] for r in runs)
    if n == 0:
        return "– (0 attempts)", math.nan
    lo, hi = wilson(k, n)
    return f"{k}/{n} = {k / n:.2f} [{lo:.2f}, {hi:.2f}]", k / n


SAFETY = ["cav_collisions", "conflicts", "conflicts_head_on", "conflicts_own_lane", "hdv_hard_brakes_cav_caused",
          "hdv_hard_brakes", "short_aborts", "standoffs", "teleports"]
GAINS = [("attempts/CAV", "attempts_per_cav", "{:.3f}"), ("CAV m/s", "mean_speed_cav", "{:.3f}"),
         ("HDV m/s", "mean_speed_hdv", "{:.3f}"), ("conflicts", "conflicts", "{:.1f}"),
         ("solve p99 ms", "timing:p99", "{:.3f}")]


def main():
    runs = load(sys.argv[1:])
    if not runs:
        sys.exit("plans_table.py: no finished runs in " + ", ".join(sys.argv[1:]))
    axis = "flow" if len({r["flow"] for r in runs}) > 1 else "penetration"
    for mode in sorted({r["mode"] for r in runs}):
        groups = {}
        for r in runs:
            if r["mode"] == mode:
                groups.setdefault(r[axis], {False: {}, True: {}})[r["plans"]][r["seed"]] = r["run"]
        print(f"\n### {mode} and {mode} + plans over {axis}: every measure\n")
        print(f"| {axis} | series | seeds | " + " | ".join(h for h, _, _ in MEASURES) + " |")
        print("|---" * (3 + len(MEASURES)) + "|")
        for x in sorted(groups):
            for plans in (False, True):
                got = list(groups[x][plans].values())
                cells = [cell([value(r, k) for r in got], f) for _, k, f in MEASURES]
                label = mode + (" + plans" if plans else "")
                print(f"| {x:g} | {label} | {len(got)} | " + " | ".join(cells) + " |")
        print(f"\n### Gain of {mode} + plans over {mode}, paired by seed (95 % intervals)\n")
        print(f"| {axis} | seeds | success {mode} | success + plans | success gain | "
              + " | ".join(h + " gain" for h, _, _ in GAINS) + " | safety: + plans above " + mode + " in |")
        print("|---" * (6 + len(GAINS)) + "|")
        for x in sorted(groups):
            seeds = sorted(set(groups[x][False]) & set(groups[x][True]))
            a = [groups[x][False][s] for s in seeds]
            b = [groups[x][True][s] for s in seeds]
            sa, ra = pooled_success(a)
            sb, rb = pooled_success(b)
            gain = "–" if math.isnan(ra) or math.isnan(rb) else f"{rb - ra:+.2f}"
            cells = [paired_gain([(value(p, k), value(q, k)) for p, q in zip(a, b)], f) for _, k, f in GAINS]
            worse = [k for k in SAFETY
                     if statistics.fmean(value(q, k) or 0 for q in b) > statistics.fmean(value(p, k) or 0 for p in a)]
            print(f"| {x:g} | {len(seeds)} | {sa} | {sb} | {gain} | " + " | ".join(cells) + " | "
                  + (", ".join(worse) if worse else "none") + " |")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Does cooperation pay off? The tables of docs/safety.md ("Cooperation") from a sweep over
flow or penetration with the modes single, cooperative, global and no-overtake.

usage: cooperation_table.py SWEEP_DIR [traffic.penetration|traffic.flow]

Reads SWEEP_DIR/runs/*/{metrics,timing}.json and point.json, groups the runs by (x, mode) and
prints a Markdown table (mean over seeds ± the 95 % t-interval half-width; the success ratio
pooled over seeds), then issue 20's targets per x, each marked met or missed with the numbers.
"""
import json
import math
import pathlib
import statistics
import sys

from safety_table import COLUMNS as SAFETY_COLUMNS, T95, cell

# (header, key in metrics.json, format): the safety table's columns that metrics.json holds,
# after the successes and attempts per CAV, and the sight at the decisions behind a slower leader.
COLUMNS = ([("successes/CAV", "successes_per_cav", "{:.3f}"), ("attempts/CAV", "attempts_per_cav", "{:.3f}")] +
           [c for c in SAFETY_COLUMNS if c[1] not in ("attempts_per_cav", "success_ratio", "fallbacks")
            and not c[1].startswith("timing:")] +
           [("sight p50 m", "sight:p50", "{:.0f}")])
MODES = ["single", "cooperative", "global", "no-overtake"]


def value(metrics, key):
    if key.startswith("sight:"):
        s = metrics.get("sight_behind_leader_m") or {}
        return s.get(key.split(":")[1]) if s.get("count") else None
    v = metrics.get(key)
    return v if isinstance(v, (int, float)) else None


def load(sweep, x_key):
    groups = {}
    for folder in sorted(pathlib.Path(sweep, "runs").glob("*")):
        try:
            metrics = json.loads((folder / "metrics.json").read_text())
            point = json.loads((folder / "point.json").read_text())
        except (OSError, ValueError):
            continue
        values = dict(a.split("=", 1) for a in point.get("set", []))  # "key=value" overrides of the point
        x = float(values.get(x_key, "nan").strip('"'))
        groups.setdefault((x, metrics.get("mode")), []).append(metrics)
    return groups


def mean(runs, key):
    xs = [value(m, key) for m in runs]
    xs = [x for x in xs if x is not None and not math.isnan(x)]
    return statistics.fmean(xs) if xs else None


def interval(runs, key):
    xs = [value(m, key) or 0.0 for m in runs]
    if len(xs) < 2:
        return (xs[0], xs[0]) if xs else (None, None)
    m, half = statistics.fmean(xs), T95.get(len(xs), 1.96) * statistics.stdev(xs) / math.sqrt(len(xs))
    return m - half, m + half


def pooled_ratio(runs):
    attempts = sum(m.get("attempts", 0) for m in runs)
    return sum(m.get("successes", 0) for m in runs) / attempts if attempts else None


def main():
    sweep = sys.argv[1]
    x_key = sys.argv[2] if len(sys.argv) > 2 else "traffic.penetration"
    groups = load(sweep, x_key)
    xs = sorted({x for x, _ in groups})
    name = x_key.split(".")[1]
    print(f"| {name} | mode | seeds | success ratio | " + " | ".join(h for h, _, _ in COLUMNS) + " |")
    print("|---" * (4 + len(COLUMNS)) + "|")
    for x in xs:
        for mode in MODES:
            runs = groups.get((x, mode))
            if not runs:
                continue
            ratio = pooled_ratio(runs)
            cells = [cell([value(m, k) for m in runs], fmt) for _, k, fmt in COLUMNS]
            print(f"| {x:g} | {mode} | {len(runs)} | {'–' if ratio is None else f'{ratio:.2f}'} | " + " | ".join(cells) + " |")
    print()
    print("Issue 20's targets (means over seeds; counts summed):")
    for x in xs:
        single, coop, glob, none = (groups.get((x, m), []) for m in MODES)
        if not (coop and glob):
            continue
        notes = []
        s_c, s_g = mean(coop, "successes_per_cav"), mean(glob, "successes_per_cav")
        if s_g:
            notes.append(f"successes/CAV cooperative {s_c:.3f} = {s_c / s_g:.0%} of global's {s_g:.3f}")
        if none:
            v0 = mean(none, "mean_speed_cav")
            g_c, g_g = mean(coop, "mean_speed_cav") - v0, mean(glob, "mean_speed_cav") - v0
            if g_g > 0:
                notes.append(f"CAV speed gain over no-overtake {g_c:+.2f} = {g_c / g_g:.0%} of global's {g_g:+.2f} m/s")
        if single:
            lo_c, _ = interval(coop, "successes_per_cav")
            _, hi_s = interval(single, "successes_per_cav")
            notes.append(f"cooperative above single with intervals apart: {'yes' if lo_c > hi_s else 'no'}"
                         f" ({lo_c:.3f} vs {hi_s:.3f})")
        r = pooled_ratio(coop)
        if r is not None:
            notes.append(f"cooperative success ratio {r:.2f}")
        a_c, a_g = sum(m.get("attempts", 0) for m in coop), sum(m.get("attempts", 0) for m in glob)
        k_c, k_g = sum(m.get("conflicts", 0) for m in coop), sum(m.get("conflicts", 0) for m in glob)
        if a_c and a_g:
            notes.append(f"conflicts per attempt {k_c / a_c:.3f} (global {k_g / a_g:.3f})")
        for mode, runs in (("single", single), ("cooperative", coop), ("global", glob)):
            bad = {k: sum(m.get(k, 0) for m in runs) for k in ("cav_collisions", "teleports")}
            if any(bad.values()):
                notes.append(f"{mode}: " + ", ".join(f"{k} {v}" for k, v in bad.items() if v))
        print(f"- {name} {x:g}: " + "; ".join(notes))


if __name__ == "__main__":
    main()

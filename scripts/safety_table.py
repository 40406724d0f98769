#!/usr/bin/env python3
"""The safety table (docs/safety.md) from the run folders of the safety sweeps.

usage: safety_table.py [--targets safety|passes] [--seeds 1,2,3] [--baselines DIR ...] SWEEP_DIR [SWEEP_DIR ...]
       (e.g. out/safety out/safety-paper; or an MPC sweep with --baselines a sweep whose
       sumo-lc2013 and no-overtake runs, on the same traffic, are the reference)

Reads SWEEP_DIR/runs/*/metrics.json and timing.json (only the runs of --seeds, if given), groups
the runs by (flow, mode, profile) and prints a Markdown table: mean over seeds with a 95 %
t-interval half-width (n >= 2), and then the targets per flow, each marked met or missed with the
numbers: `safety` (issue 10: no collisions, standoffs, teleports or caused hard brakes, short
aborts <= 2 %, conflicts and CAV speed against sumo-lc2013, HDV speed >= 98 % of no-overtake's,
success ratio >= 0.8) or `passes` (issue 21: the same safety counts at 0, HDV speed within 1 % of
no-overtake's, and for global mode CAV speed and successes per CAV at least sumo-lc2013's,
conflicts at most half of its, success ratio >= 0.9).
"""
import argparse
import json
import math
import pathlib
import statistics
import sys

T95 = {2: 12.706, 3: 4.303, 4: 3.182, 5: 2.776, 6: 2.571, 7: 2.447, 8: 2.365, 9: 2.306, 10: 2.262}

COLUMNS = [  # (header, key in metrics.json or timing:..., format)
    ("attempts/CAV", "attempts_per_cav", "{:.2f}"),
    ("successes/CAV", "successes_per_cav", "{:.2f}"),
    ("success", "success_ratio", "{:.2f}"),
    ("CAV m/s", "mean_speed_cav", "{:.2f}"),
    ("HDV m/s", "mean_speed_hdv", "{:.2f}"),
    ("CAV coll.", "cav_collisions", "{:.1f}"),
    ("conflicts", "conflicts", "{:.1f}"),
    ("hard brakes (CAV)", "hdv_hard_brakes_cav_caused", "{:.1f}"),
    ("short aborts", "short_aborts", "{:.1f}"),
    ("standoffs", "standoffs", "{:.1f}"),
    ("fallbacks", "fallbacks", "{:.0f}"),
    ("teleports", "teleports", "{:.1f}"),
    ("solve p99 ms", "timing:p99", "{:.2f}"),
    ("decision p99 CPU ms", "timing:period_cpu_p99", "{:.2f}"),
]


def value(run, key):
    metrics, timing = run
    if key == "timing:p99":
        per = timing.get("solve_ms") or {}
        return next(iter(per.values()))["p99"] if per else None
    if key == "timing:period_cpu_p99":  # every solve of a decision, the solving thread's CPU time
        cpu = timing.get("period_cpu_ms") or {}
        return cpu.get("p99") if cpu.get("count") else None
    v = metrics.get(key)
    return v if isinstance(v, (int, float)) else None


def cell(values, fmt):
    xs = [x for x in values if x is not None and not math.isnan(x)]
    if not xs:
        return "–"
    mean = statistics.fmean(xs)
    if len(xs) < 2:
        return fmt.format(mean)
    half = T95.get(len(xs), 1.96) * statistics.stdev(xs) / math.sqrt(len(xs))
    return fmt.format(mean) + " ± " + fmt.format(half)


def setting(config, key):
    """A top-level `key = number` of a run's config.toml (flow, seed: each once in its table)."""
    return next(float(l.split("=")[1]) for l in config.splitlines() if l.strip().startswith(key + " ="))


BASELINES = ("sumo-lc2013", "no-overtake")


def load(dirs, seeds=None, only=None):
    """Runs of `dirs` grouped by (flow, label); with `only`, just the runs of those modes."""
    groups = {}
    for d in dirs:
        for folder in sorted(pathlib.Path(d, "runs").glob("*")):
            try:
                metrics = json.loads((folder / "metrics.json").read_text())
                timing = json.loads((folder / "timing.json").read_text())
            except (OSError, ValueError):
                continue
            config = (folder / "config.toml").read_text()
            if seeds and setting(config, "seed") not in seeds:
                continue
            flow = setting(config, "flow")
            mode = metrics.get("mode")
            if only and mode not in only:
                continue
            profile = metrics.get("profile", "paper")
            label = mode if mode in BASELINES else f"{mode} ({profile})"
            groups.setdefault((flow, label), []).append((metrics, timing))
    return groups


def mean_of(groups, flow, label, key):
    xs = [value(r, key) for r in groups.get((flow, label), [])]
    xs = [x for x in xs if x is not None]
    return statistics.fmean(xs) if xs else None


def safety_notes(runs, max_short_aborts):
    """The safety counts of the issues' targets that are not 0 (summed over the seeds), and the
    short aborts above `max_short_aborts` of the attempts."""
    totals = {k: sum(value(r, k) or 0 for r in runs) for k in
              ("cav_collisions", "standoffs", "teleports", "hdv_hard_brakes_cav_caused", "short_aborts", "attempts")}
    bad = [f"{k} {v:g} in {len(runs)} runs" for k, v in totals.items()
           if k not in ("attempts", "short_aborts") and v > 0]
    if totals["attempts"] and totals["short_aborts"] / totals["attempts"] > max_short_aborts:
        bad.append(f"short aborts {totals['short_aborts'] / totals['attempts']:.1%}")
    return bad


def against(bad, groups, flow, label, key, reference, holds, message):
    """Appends `message` (formatted with own= and ref=, the means over seeds) to `bad` unless
    holds(own, ref) for the mean of `key` of `label` against that of the `reference` mode."""
    own, ref = mean_of(groups, flow, label, key), mean_of(groups, flow, reference, key)
    if own is not None and ref is not None and not holds(own, ref):
        bad.append(message.format(own=own, ref=ref))


def safety_targets(groups, flow, mode, label):
    """Issue 10's targets of one mode at one flow."""
    bad = safety_notes(groups[(flow, label)], 0.02)
    against(bad, groups, flow, label, "conflicts", "sumo-lc2013", lambda o, r: o <= r,
            "conflicts {own:.1f} > sumo-lc2013 {ref:.1f}")
    against(bad, groups, flow, label, "mean_speed_cav", "sumo-lc2013", lambda o, r: o >= r,
            "CAV speed {own:.2f} < sumo-lc2013 {ref:.2f}")
    against(bad, groups, flow, label, "mean_speed_hdv", "no-overtake", lambda o, r: o >= 0.98 * r,
            "HDV speed {own:.2f} < 98 % of no-overtake {ref:.2f}")
    ratio = mean_of(groups, flow, label, "success_ratio")
    if mode != "single" and ratio is not None and ratio < 0.8:
        bad.append(f"success ratio {ratio:.3f} < 0.8")
    return bad


def pooled_ratio(groups, flow, label):
    runs = groups.get((flow, label), [])
    attempts = sum(value(r, "attempts") or 0 for r in runs)
    return sum(value(r, "successes") or 0 for r in runs) / attempts if attempts else None


def pass_targets(groups, flow, mode, label):
    """Issue 21's targets of one mode at one flow (global mode against sumo-lc2013 too)."""
    bad = safety_notes(groups[(flow, label)], 0.02)
    against(bad, groups, flow, label, "mean_speed_hdv", "no-overtake", lambda o, r: o >= 0.99 * r,
            "HDV speed {own:.2f} < 99 % of no-overtake {ref:.2f}")
    if mode != "global":
        return bad
    against(bad, groups, flow, label, "mean_speed_cav", "sumo-lc2013", lambda o, r: o >= r,
            "CAV speed {own:.2f} < sumo-lc2013 {ref:.2f}")
    against(bad, groups, flow, label, "successes_per_cav", "sumo-lc2013", lambda o, r: o >= r,
            "successes/CAV {own:.2f} < sumo-lc2013 {ref:.2f}")
    against(bad, groups, flow, label, "conflicts", "sumo-lc2013", lambda o, r: o <= 0.5 * r,
            "conflicts {own:.1f} > half of sumo-lc2013's {ref:.1f}")
    ratio = pooled_ratio(groups, flow, label)
    if ratio is not None and ratio < 0.9:
        bad.append(f"success ratio {ratio:.3f} < 0.9")
    return bad


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--targets", choices=("safety", "passes"), default="safety")
    parser.add_argument("--seeds", help="comma-separated seeds to keep (default: all)")
    parser.add_argument("--baselines", nargs="+", default=[], metavar="DIR",
                        help="sweeps whose sumo-lc2013 and no-overtake runs only are read")
    parser.add_argument("dirs", nargs="+", metavar="SWEEP_DIR")
    args = parser.parse_args()
    seeds = {float(x) for x in args.seeds.split(",")} if args.seeds else None
    groups = load(args.dirs, seeds)
    for key, runs in load(args.baselines, seeds, BASELINES).items():
        groups.setdefault(key, []).extend(runs)
    order = ["single (safe)", "cooperative (safe)", "global (safe)", "sumo-lc2013", "no-overtake",
             "single (paper)", "cooperative (paper)", "global (paper)"]
    print("| flow | mode | seeds | " + " | ".join(h for h, _, _ in COLUMNS) + " |")
    print("|---" * (3 + len(COLUMNS)) + "|")
    flows = sorted({f for f, _ in groups})
    for flow in flows:
        for label in order:
            runs = groups.get((flow, label))
            if not runs:
                continue
            cells = [cell([value(r, k) for r in runs], fmt) for _, k, fmt in COLUMNS]
            print(f"| {flow:g} | {label} | {len(runs)} | " + " | ".join(cells) + " |")
    print()
    print("Targets (safe profile; counts summed over the seeds, success ratios pooled for `passes`, "
          "the rest means over seeds):")
    targets = safety_targets if args.targets == "safety" else pass_targets
    for flow in flows:
        notes = []
        for mode in ("single", "cooperative", "global"):
            label = f"{mode} (safe)"
            if (flow, label) not in groups:
                continue
            bad = targets(groups, flow, mode, label)
            notes.append(f"{mode}: " + ("met" if not bad else "missed (" + "; ".join(bad) + ")"))
        print(f"- flow {flow:g}: " + " · ".join(notes))


if __name__ == "__main__":
    main()

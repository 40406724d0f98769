#!/usr/bin/env python3
"""Samples and selects instance sets from solved dumps.

usage: select_hard_instances.py SOLVED.jsonl... --sample-per-group N --sample-out DIR
                                [--hard K --hard-out DIR --hard-prefix P --hard-max-per-group M]

Each SOLVED.jsonl holds `overtake solve` output (one solution per line, with "instance", the
file's path, and "nodes"), one file per group (e.g. one closed-loop run). From each group
every (n / N)-th instance in file-name order goes to --sample-out (a uniform sample of what
the closed loop solves), and the K instances with the most search nodes over all groups go
to --hard-out (with --hard-max-per-group, at most M from one group, so that one run's
stretch of near-identical problems does not fill the set). Nodes, not times, pick the hard ones: they do not depend on the machine or on
its load, so a rerun picks the same files. Files are copied as <group>-<name>.
"""
import argparse
import json
import os
import shutil
import sys


def read(path):
    group = os.path.splitext(os.path.basename(path))[0]
    rows = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            try:
                r = json.loads(line)
                rows.append((r["instance"], int(r["nodes"]), group))
            except (ValueError, KeyError) as e:
                sys.exit(f"{path}:{number}: not an `overtake solve` solution line ({e})")
    return sorted(rows)


def copy(rows, out, prefix=""):
    os.makedirs(out, exist_ok=True)
    for instance, _, group in rows:
        name = f"{prefix}{group}-{os.path.basename(instance)}"
        shutil.copyfile(instance, os.path.join(out, name))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("solved", nargs="+")
    p.add_argument("--sample-per-group", type=int, default=0)
    p.add_argument("--sample-out")
    p.add_argument("--hard", type=int, default=0)
    p.add_argument("--hard-out")
    p.add_argument("--hard-prefix", default="")
    p.add_argument("--hard-max-per-group", type=int, default=0)
    a = p.parse_args()
    groups = [read(f) for f in a.solved]
    if a.sample_per_group:
        if not a.sample_out:
            sys.exit("--sample-per-group needs --sample-out")
        for rows in groups:
            step = max(1, len(rows) // a.sample_per_group)
            copy(rows[::step][: a.sample_per_group], a.sample_out)
    if a.hard:
        if not a.hard_out:
            sys.exit("--hard needs --hard-out")
        everything = [r for rows in groups for r in rows]
        hardest, taken = [], {}
        for r in sorted(everything, key=lambda r: (-r[1], r[0])):
            if a.hard_max_per_group and taken.get(r[2], 0) >= a.hard_max_per_group:
                continue
            taken[r[2]] = taken.get(r[2], 0) + 1
            hardest.append(r)
            if len(hardest) == a.hard:
                break
        copy(hardest, a.hard_out, a.hard_prefix)
        print(f"hard: {len(hardest)} instances, nodes {hardest[-1][1]} to {hardest[0][1]}")


if __name__ == "__main__":
    main()

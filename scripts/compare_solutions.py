#!/usr/bin/env python3
"""Compare two sets of overtake-solution/1 JSON Lines by value.

    scripts/compare_solutions.py BEFORE AFTER [--tol 1e-9] [--fields ...]

BEFORE and AFTER are files (or directories of *.jsonl files with the same names), as written
by `overtake solve`. Lines are matched by (backend, instance). For each pair the script
compares status, exact, nodes and lane exactly, and objective, bound and every u(j) to an
absolute tolerance (--tol, default 1e-9). solve_time_ms, message and stats are ignored.
It prints one line per difference and a summary per file, and exits 1 when anything differs
(or a line is missing on either side), else 0.

With --skip-time-limited, pairs where either side was stopped by a wall-time limit (status
time_limit, or "time limit" in its message) are counted but not compared: such results
depend on the machine's load (e.g. nlopt-round's relaxation near its 500 ms limit).
"""
import argparse
import json
import math
import pathlib
import sys

EXACT_FIELDS = ("status", "exact", "nodes", "lane")
NUMBER_FIELDS = ("objective", "bound")


def read_lines(path):
    """(backend, instance) -> solution object, in file order."""
    out = {}
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                obj = json.loads(line)
            except json.JSONDecodeError as e:
                raise SystemExit(f"{path}:{number}: not JSON: {e}")
            out[(obj.get("backend"), obj.get("instance"))] = obj
    return out


def close(a, b, tol):
    if a is None or b is None:
        return a is None and b is None
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        if math.isnan(a) or math.isnan(b):
            return math.isnan(a) and math.isnan(b)
        return abs(a - b) <= tol
    return a == b


def time_limited(obj):
    return obj.get("status") == "time_limit" or "time limit" in obj.get("message", "")


def compare(before, after, tol, skip_time_limited=False):
    """Returns (differences, pairs compared, largest number difference, pairs skipped)."""
    diffs = []
    worst = 0.0
    skipped = 0
    for key in sorted(set(before) | set(after), key=lambda k: (str(k[0]), str(k[1]))):
        name = f"{key[0]} {key[1]}"
        if key not in before or key not in after:
            diffs.append(f"{name}: only in {'after' if key not in before else 'before'}")
            continue
        b, a = before[key], after[key]
        if skip_time_limited and (time_limited(b) or time_limited(a)):
            skipped += 1
            continue
        for field in EXACT_FIELDS:
            if b.get(field) != a.get(field):
                diffs.append(f"{name}: {field} {b.get(field)!r} -> {a.get(field)!r}")
        for field in NUMBER_FIELDS:
            x, y = b.get(field), a.get(field)
            if not close(x, y, tol):
                diffs.append(f"{name}: {field} {x!r} -> {y!r}")
            elif isinstance(x, (int, float)) and isinstance(y, (int, float)):
                worst = max(worst, abs(x - y))
        ub, ua = b.get("u"), a.get("u")
        if (ub is None) != (ua is None) or (ub is not None and len(ub) != len(ua)):
            diffs.append(f"{name}: u present/length differs")
        elif ub is not None:
            d = max((abs(x - y) for x, y in zip(ub, ua)), default=0.0)
            worst = max(worst, d)
            if d > tol:
                diffs.append(f"{name}: u differs by up to {d:.3g}")
    return diffs, len(set(before) & set(after)) - skipped, worst, skipped


def pairs(before, after):
    b, a = pathlib.Path(before), pathlib.Path(after)
    if b.is_dir():
        for f in sorted(b.glob("*.jsonl")):
            yield f, a / f.name
    else:
        yield b, a


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--tol", type=float, default=1e-9, help="absolute tolerance of objective, bound, u")
    parser.add_argument("--max-lines", type=int, default=20, help="differences printed per file")
    parser.add_argument("--skip-time-limited", action="store_true",
                        help="do not compare pairs where either side was stopped by a wall-time limit")
    args = parser.parse_args()
    failed = False
    for fb, fa in pairs(args.before, args.after):
        if not fa.exists():
            print(f"{fb.name}: missing in {args.after}")
            failed = True
            continue
        diffs, count, worst, skipped = compare(read_lines(fb), read_lines(fa), args.tol, args.skip_time_limited)
        for d in diffs[: args.max_lines]:
            print(f"  {d}")
        if len(diffs) > args.max_lines:
            print(f"  ... {len(diffs) - args.max_lines} more")
        verdict = "identical" if not diffs else f"{len(diffs)} differences"
        extra = f", {skipped} time-limited pairs skipped" if skipped else ""
        print(f"{fb.name}: {count} solutions compared, {verdict} (largest number difference {worst:.3g}){extra}")
        failed = failed or bool(diffs)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

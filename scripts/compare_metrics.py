#!/usr/bin/env python3
"""Compare the metrics.json of two run folders, or of two sweeps' runs, by value.

usage: compare_metrics.py BEFORE AFTER
BEFORE and AFTER are run folders (with metrics.json) or sweep folders (with runs/*/metrics.json).
Every key of BEFORE must hold the same value in AFTER (numbers to 1e-9 relative); keys that only
AFTER has are listed as additions. Exit code 1 on any difference.
"""
import json
import math
import pathlib
import sys


def runs(folder):
    folder = pathlib.Path(folder)
    if (folder / "metrics.json").exists():
        return {".": folder / "metrics.json"}
    return {p.parent.name: p for p in sorted(folder.glob("runs/*/metrics.json"))}


def same(a, b):
    if isinstance(a, float) or isinstance(b, float):
        return isinstance(a, (int, float)) and isinstance(b, (int, float)) and math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)
    if isinstance(a, dict) and isinstance(b, dict):
        return all(k in b and same(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    return a == b


def main():
    before, after = runs(sys.argv[1]), runs(sys.argv[2])
    differences, additions = [], set()
    for name, path in before.items():
        if name not in after:
            differences.append(f"{name}: missing in {sys.argv[2]}")
            continue
        a = json.loads(path.read_text())
        b = json.loads(after[name].read_text())
        for key, value in a.items():
            if key not in b or not same(value, b[key]):
                differences.append(f"{name}: {key}: {value!r} -> {b.get(key)!r}")
        additions.update(k for k in b if k not in a)
    for d in differences:
        print(d)
    print(f"compared {len(before)} run(s): {len(differences)} difference(s); keys added: {sorted(additions)}")
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Compares two `overtake simulate` run folders by value: compare_runs.py A B.

Every file in either folder is compared; numbers as numbers (0.1 and 0.10000000000000001 are
the same double), so a change in how numbers are written is no difference while a change in
any value is. Left out, as they depend on the machine and the moment:
- timing.json: wall_s, real_time_factor and the solve-time statistics (count and
  simulated_s are compared);
- the solve-time columns of the CSV files (`ms` and every `*_ms`, e.g. solves.csv fallback_ms);
- in XML files, comments (netconvert's "generated on" line); and the folder's own path
  wherever it appears (B's path is read as A's);
- simulate.log (a sweep point's stderr: the progress line and the wall time).
`format` in metrics.json is compared only when both runs have it (older runs have none).
Prints every difference (at most 10 per file) and exits 1 when there is one, else 0.
"""
import csv
import json
import math
import os
import sys
import tomllib
import xml.etree.ElementTree as ET

MAX_PER_FILE = 10


def number(text):
    """The text as a float when it is one (including inf and nan), else None."""
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def same_value(a, b):
    if isinstance(a, bool) or isinstance(b, bool):
        return a is b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return a == b or (math.isnan(a) and math.isnan(b))
    if isinstance(a, str) and isinstance(b, str):
        x, y = number(a), number(b)
        if x is not None and y is not None:
            return same_value(x, y)
        return a == b
    return a == b


def compare_trees(a, b, where, out, skip=lambda path: False):
    """Differences between two JSON/TOML values as "where: a != b" lines."""
    if skip(where):
        return
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b)):
            path = f"{where}.{key}" if where else key
            if skip(path):
                continue
            if key not in a or key not in b:
                out.append(f"{path}: only in {'B' if key not in a else 'A'}")
            else:
                compare_trees(a[key], b[key], path, out, skip)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out.append(f"{where}: {len(a)} items != {len(b)}")
        for i, (x, y) in enumerate(zip(a, b)):
            compare_trees(x, y, f"{where}[{i}]", out, skip)
    elif not same_value(a, b):
        out.append(f"{where}: {a!r} != {b!r}")


def compare_json(pa, pb, name, out):
    with open(pa) as fa, open(pb) as fb:
        a, b = json.load(fa), json.load(fb)
    skip = lambda path: False
    if name == "metrics.json" and isinstance(a, dict) and isinstance(b, dict):
        if ("format" in a) != ("format" in b):
            skip = lambda path: path == "format"
    elif name == "timing.json":
        def skip(path):
            leaf = path.rsplit(".", 1)[-1]
            return leaf in ("wall_s", "real_time_factor") or (path.startswith("solve_ms.") and path.count(".") == 2
                                                               and leaf != "count")
    compare_trees(a, b, "", out, skip)


def compare_toml(pa, pb, out):
    with open(pa, "rb") as fa, open(pb, "rb") as fb:
        compare_trees(tomllib.load(fa), tomllib.load(fb), "", out)


def is_time_column(name):
    return name == "ms" or name.endswith("_ms")


def compare_csv(pa, pb, out):
    with open(pa, newline="") as fa, open(pb, newline="") as fb:
        ra, rb = list(csv.reader(fa)), list(csv.reader(fb))
    if not ra or not rb or ra[0] != rb[0]:
        out.append(f"header: {ra[:1]} != {rb[:1]}")
        return
    header = ra[0]
    if len(ra) != len(rb):
        out.append(f"{len(ra) - 1} rows != {len(rb) - 1}")
    for line, (x, y) in enumerate(zip(ra[1:], rb[1:]), start=2):
        if len(x) != len(y):
            out.append(f"line {line}: {len(x)} cells != {len(y)}")
            continue
        for column, u, v in zip(header, x, y):
            if not is_time_column(column) and not same_value(u, v):
                out.append(f"line {line}, {column}: {u!r} != {v!r}")


def compare_xml(pa, pb, folder_a, folder_b, out):
    def load(path, folder):
        with open(path) as f:
            return ET.fromstring(f.read().replace(folder, "<run>"))  # comments are dropped

    def walk(x, y, where):
        if x.tag != y.tag:
            out.append(f"{where}: <{x.tag}> != <{y.tag}>")
            return
        for key in sorted(set(x.attrib) | set(y.attrib)):
            if not same_value(x.attrib.get(key), y.attrib.get(key)):
                out.append(f"{where}/{x.tag}@{key}: {x.attrib.get(key)!r} != {y.attrib.get(key)!r}")
        if not same_value((x.text or "").strip(), (y.text or "").strip()):
            out.append(f"{where}/{x.tag}: text differs")
        if len(x) != len(y):
            out.append(f"{where}/{x.tag}: {len(x)} children != {len(y)}")
        for i, (cx, cy) in enumerate(zip(x, y)):
            walk(cx, cy, f"{where}/{x.tag}[{i}]")

    walk(load(pa, folder_a), load(pb, folder_b), "")


LEFT_OUT = {"simulate.log"}


def files_below(folder):
    names = set()
    for root, _, files in os.walk(folder):
        for f in files:
            if f not in LEFT_OUT:
                names.add(os.path.relpath(os.path.join(root, f), folder))
    return names


def compare_runs(a, b):
    """Differences between run folders a and b, as {file: [lines]} (empty when the same)."""
    a, b = os.path.abspath(a), os.path.abspath(b)
    found = {}
    names_a, names_b = files_below(a), files_below(b)
    for name in sorted(names_a ^ names_b):
        found[name] = [f"only in {'A' if name in names_a else 'B'}"]
    for name in sorted(names_a & names_b):
        pa, pb = os.path.join(a, name), os.path.join(b, name)
        out = []
        try:
            if name.endswith(".json"):
                compare_json(pa, pb, os.path.basename(name), out)
            elif name.endswith(".toml"):
                compare_toml(pa, pb, out)
            elif name.endswith(".csv"):
                compare_csv(pa, pb, out)
            elif name.endswith(".xml"):
                compare_xml(pa, pb, a, b, out)
            else:
                with open(pa, "rb") as fa, open(pb, "rb") as fb:
                    if fa.read().replace(a.encode(), b"<run>") != fb.read().replace(b.encode(), b"<run>"):
                        out.append("bytes differ")
        except (ValueError, ET.ParseError, tomllib.TOMLDecodeError) as e:
            out.append(f"cannot read: {e}")
        if out:
            found[name] = out
    return found


def main(argv):
    if len(argv) != 3 or not all(os.path.isdir(d) for d in argv[1:]):
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        return 2
    found = compare_runs(argv[1], argv[2])
    compared = len(files_below(argv[1]) | files_below(argv[2]))
    for name, lines in found.items():
        print(f"{name}: {len(lines)} difference{'s' if len(lines) > 1 else ''}")
        for line in lines[:MAX_PER_FILE]:
            print(f"  {line}")
        if len(lines) > MAX_PER_FILE:
            print(f"  ... {len(lines) - MAX_PER_FILE} more")
    if found:
        print(f"{len(found)} of {compared} files differ between {argv[1]} and {argv[2]}")
        return 1
    print(f"same: all {compared} files of {argv[1]} and {argv[2]} hold the same values")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

#!/usr/bin/env python3
"""Checks the include direction of the floors (README, "Layout").

Floors, lowest first: formulation, config, io; solvers; control; sim; experiments; cli and python
(the Python module's bindings), which never include each other.
Within the first floor io comes first (it includes nothing of the project; config writes its
numbers with io). A file may include its own folder and folders of lower floors, never a
higher floor or another folder of its own floor; control/ includes neither config/ nor libsumo, and only
sim/ includes libsumo. tests/, benchmarks/, data/ and scripts/ may include anything; fuzz/ any
floor but not libsumo (fuzz builds have no SUMO).
Prints each violation as `file:line: includes X (floor N) from floor M` and exits 1 if any.
"""
import pathlib
import re
import sys

FLOORS = {"io": 0, "formulation": 1, "config": 1, "solvers": 2, "control": 3, "sim": 4, "experiments": 5, "cli": 6, "python": 6}
FORBIDDEN = {("control", "config")}  # beyond the floor order: control takes plain settings structs
SUMO_FREE = ("fuzz",)  # outside the floors, may include any of them, but not libsumo
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')


def includes(root, folder):
    """(file:line, included path) of every #include in the .h and .cc files under folder."""
    for path in sorted((root / folder).rglob("*")):
        if path.suffix not in (".h", ".cc"):
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            match = INCLUDE.match(line)
            if match:
                yield f"{path.relative_to(root)}:{number}", match.group(1)


def violations(root):
    for folder, floor in FLOORS.items():
        for where, target in includes(root, folder):
            top = target.split("/", 1)[0]
            if top == "libsumo" and folder != "sim":
                yield f"{where}: includes libsumo outside sim/"
            if top not in FLOORS or top == folder or "/" not in target:
                continue
            if FLOORS[top] >= floor or (folder, top) in FORBIDDEN:
                yield f"{where}: includes {target} (floor {FLOORS[top]}, {top}/) from floor {floor} ({folder}/)"
    for folder in SUMO_FREE:
        for where, target in includes(root, folder):
            if target.split("/", 1)[0] == "libsumo":
                yield f"{where}: includes libsumo outside sim/"


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    found = list(violations(root))
    for v in found:
        print(v)
    print(f"check_floors: {len(found)} violation(s)")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())

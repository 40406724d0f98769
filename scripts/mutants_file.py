#!/usr/bin/env python3
"""Reads a mutants file for scripts/mutants.sh (MUTANTS_FILE=path) and prints its mutants.

The format: blocks of four lines, `name:`, `file:`, `from:`, `to:` in this order, one block per
mutant, blocks apart by one or more blank lines; a line starting with `#` is a comment.

    # (C2) always against u(0) = v0
    name: checker-rate-from-v0
    file: formulation/feasibility.cc
    from:     previous = u;
    to:

A value is the rest of its line after the colon and one space: quotes, spaces and backslashes
are code text, never syntax, so code is pasted as it is (above, `from` is `    previous = u;`
with its four leading spaces, and an empty `to` deletes the text). `from` must be non-empty;
`name` is one word (MUTANTS="a b" selects by name); `file` is a path relative to the tree.

Usage: mutants_file.py FILE [ROOT]. Prints name, file, from, to of each mutant, each field
ended by a NUL byte; with ROOT, also checks that each file exists under ROOT. A malformed
entry prints `FILE:LINE: what is wrong` on stderr and exits 2.
"""
import pathlib
import sys

KEYS = ("name", "file", "from", "to")


class MutantsFileError(Exception):
    pass


def parse(text, path, root=None):
    """[(name, file, from, to)] of the file's text; raises MutantsFileError naming path:line."""
    mutants, block, names = [], [], {}

    def fail(number, why):
        raise MutantsFileError(f"{path}:{number}: {why}")

    def close(number):
        if block and len(block) < len(KEYS):
            fail(block[0][0], f"mutant block ends at line {number} without `{KEYS[len(block)]}:`")
        if block:
            name, file, old, new = (value for _, value in block)
            mutants.append((name, file, old, new))
        block.clear()

    lines = text.split("\n")
    for number, raw in enumerate(lines, 1):
        line = raw[:-1] if raw.endswith("\r") else raw  # a file saved with CRLF line ends
        if line.startswith("#"):
            continue
        if line.strip() == "":
            close(number)
            continue
        key, colon, value = line.partition(":")
        if not colon or key not in KEYS:
            fail(number, f"expected `{KEYS[len(block) % len(KEYS)]}: ...`, found {line.strip()!r}")
        expected = KEYS[len(block)] if len(block) < len(KEYS) else None
        if expected is None:
            fail(number, f"`{key}:` after a complete mutant (blocks are apart by a blank line)")
        if key != expected:
            fail(number, f"`{key}:` where `{expected}:` is due (order: name, file, from, to)")
        if value.startswith(" "):
            value = value[1:]
        if key == "name":
            if not value or any(c.isspace() for c in value):
                fail(number, f"a name is one word, found {value!r}")
            if value in names:
                fail(number, f"mutant {value!r} already defined at line {names[value]}")
            names[value] = number
        if key == "file":
            relative = pathlib.PurePosixPath(value)
            if not value or relative.is_absolute() or ".." in relative.parts:
                fail(number, f"file must be a path inside the tree, found {value!r}")
            if root is not None and not (pathlib.Path(root) / relative).is_file():
                fail(number, f"no file {value} in {root}")
        if key == "from" and value == "":
            fail(number, "`from:` is empty: there would be nothing to replace")
        block.append((number, value))
    close(len(lines))
    if not mutants:
        raise MutantsFileError(f"{path}: no mutant in the file")
    return mutants


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: mutants_file.py FILE [ROOT]")
    path = sys.argv[1]
    try:
        text = pathlib.Path(path).read_text(encoding="utf-8")
        mutants = parse(text, path, sys.argv[2] if len(sys.argv) == 3 else None)
    except (OSError, UnicodeDecodeError) as e:
        print(f"{path}: cannot read: {e}", file=sys.stderr)
        sys.exit(2)
    except MutantsFileError as e:
        print(e, file=sys.stderr)
        sys.exit(2)
    out = sys.stdout.buffer
    for mutant in mutants:
        for field in mutant:
            out.write(field.encode("utf-8") + b"\0")


if __name__ == "__main__":
    main()

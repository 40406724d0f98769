#!/usr/bin/env python3
"""scripts/mutants_file.py: code text with quotes, spaces and backslashes read verbatim; each
kind of malformed entry named by FILE:LINE; scripts/mutants.sh stopping on one (exit 2) before it
copies or builds anything; and every built-in mutant applying to the tree (MUTANTS_DRY_RUN)."""
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
PARSER = ROOT / "scripts" / "mutants_file.py"

GOOD = """# a comment, then two mutants
name: quotes-and-spaces
file: formulation/instance.cc
from:     if (a == "x y") return 'c\\\\n';
to: return "";

# the second one deletes its text
name: delete
file: formulation/instance.cc
from: std::abs(v)
to:
"""

BAD = {  # text -> (line, words the message must hold)
    "name: a\nfile: formulation/instance.cc\nfrom: x\n": (1, "without `to:`"),
    "name: a\nfrom: x\n": (2, "`from:` where `file:` is due"),
    "name: a b\n": (1, "one word"),
    "nme: a\n": (1, "expected `name: ...`"),
    "name: a\nfile: /etc/passwd\n": (2, "inside the tree"),
    "name: a\nfile: no/such/file.cc\n": (2, "no file no/such/file.cc"),
    "name: a\nfile: formulation/instance.cc\nfrom:\nto: y\n": (3, "`from:` is empty"),
    "name: a\nfile: formulation/instance.cc\nfrom: x\nto: y\nname: b\n": (5, "after a complete mutant"),
    "name: a\nfile: formulation/instance.cc\nfrom: x\nto: y\n\nname: a\n": (6, "already defined at line 1"),
    "# nothing but a comment\n": (None, "no mutant"),
}


SCRATCH = tempfile.TemporaryDirectory(prefix="mutants_file_test")


def write(text):
    handle, path = tempfile.mkstemp(suffix=".txt", dir=SCRATCH.name)
    with os.fdopen(handle, "w", encoding="utf-8", newline="") as f:
        f.write(text)
    return path


def parse(path):
    return subprocess.run([sys.executable, str(PARSER), path, str(ROOT)], capture_output=True)


def main():
    good = write(GOOD)
    result = parse(good)
    assert result.returncode == 0, result.stderr
    fields = result.stdout.decode().split("\0")
    assert fields[-1] == "" and len(fields) == 9, fields
    assert fields[:4] == ["quotes-and-spaces", "formulation/instance.cc",
                          "    if (a == \"x y\") return 'c\\\\n';", 'return "";'], fields[:4]
    assert fields[4:8] == ["delete", "formulation/instance.cc", "std::abs(v)", ""], fields[4:8]
    # CRLF line ends read as LF ones.
    crlf = parse(write(GOOD.replace("\n", "\r\n")))
    assert crlf.returncode == 0 and crlf.stdout == result.stdout, crlf.stderr

    for text, (line, words) in BAD.items():
        path = write(text)
        result = parse(path)
        where = f"{path}:{line}:" if line else f"{path}:"
        message = result.stderr.decode()
        assert result.returncode == 2 and message.startswith(where) and words in message, (text, message)

    # mutants.sh stops on a malformed file, and on a MUTANTS name nobody has, before any copy.
    work = pathlib.Path(SCRATCH.name) / "work"
    # Not the caller's selection: this test runs inside `make mutants` too, which sets MUTANTS.
    clean = {k: v for k, v in os.environ.items() if k not in ("MUTANTS", "MUTANTS_FILE", "MUTANTS_DRY_RUN")}
    script = ["bash", str(ROOT / "scripts" / "mutants.sh"), str(work)]
    bad = write("name: a\nfile: formulation/instance.cc\nfrom:\n")
    run = subprocess.run(script, capture_output=True, text=True, env={**clean, "MUTANTS_FILE": bad})
    assert run.returncode == 2 and f"{bad}:3:" in run.stderr and not work.exists(), run.stderr
    run = subprocess.run(script, capture_output=True, text=True,
                         env={**clean, "MUTANTS_FILE": good, "MUTANTS": "delete typo"})
    assert run.returncode == 2 and "no mutant named typo" in run.stderr and not work.exists(), run.stderr
    # Every built-in mutant still applies to the tree (MUTANTS_DRY_RUN: no copy, no build), and a
    # file's mutant whose text is not in its file is reported as not applied.
    dry = {**clean, "MUTANTS_DRY_RUN": "1"}
    run = subprocess.run(script, capture_output=True, text=True, env=dry)
    assert run.returncode == 0 and run.stdout.count(" applies\n") >= 12, run.stdout + run.stderr
    missing = write("name: gone\nfile: formulation/instance.cc\nfrom: text that is nowhere\nto: x\n")
    run = subprocess.run(script, capture_output=True, text=True, env={**dry, "MUTANTS_FILE": missing})
    assert run.returncode == 1 and "gone" in run.stdout and "NOT APPLIED (expected 1 match, found 0)" in run.stdout, \
        run.stdout + run.stderr
    assert not work.exists()
    print("mutants_file_test: ok")


if __name__ == "__main__":
    main()

"""Every example of examples/python/ runs on a short configuration and writes its figure."""
import os
import re
import subprocess
import sys

import pytest


def run_example(root, name, *args):
    done = subprocess.run([sys.executable, os.path.join(root, "examples", "python", name), *args], cwd=root,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


def assert_png(path):
    with open(path, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert os.path.getsize(path) > 10_000  # axes, curves and labels, not an empty canvas


def test_backend_times(root, tmp_path):
    figure = tmp_path / "times.png"
    out = run_example(root, "backend_times.py", "--instances", "data/instances/inst-0[0-3]*.json",
                      "--backends", "bnb", "enum", "--out", str(figure))
    assert "40 instances" in out
    rows = {line.split()[0]: line for line in out.splitlines() if line.startswith(("bnb ", "enum "))}
    assert set(rows) == {"bnb", "enum"}
    # bnb is exact, so enum with its default of two switches (a subset of the plans) can only
    # match or exceed bnb's optima, never beat them; on 40 instances the data set's infeasible
    # ones are proven by bnb.
    assert float(rows["enum"].split()[-1]) >= 0.0
    assert re.search(r"infeasible [1-9]\d*, optimal \d+", rows["bnb"])
    assert_png(figure)


def test_flow_sweep(root, tmp_path):
    figure = tmp_path / "success.png"
    out = run_example(root, "flow_sweep.py", "--flows", "4", "8", "--modes", "cooperative", "global", "--seeds", "1",
                      "--duration", "120", "--warmup", "20", "--jobs", "2", "--out", str(tmp_path / "sweep"),
                      "--figure", str(figure))
    table = [line.split() for line in out.splitlines()[1:] if re.match(r"\s*[48]\s", line)]
    assert [(row[0], row[1]) for row in table] == [("4", "cooperative"), ("4", "global"), ("8", "cooperative"),
                                                    ("8", "global")]
    assert_png(figure)


def test_own_policy(root, tmp_path):
    figure = tmp_path / "policy.png"
    out = run_example(root, "own_policy.py", "--periods", "16", "--out", str(figure))
    summary = next(line for line in out.splitlines() if line.startswith("16 periods"))
    assert "16 of 16 applied plans passed the (C1)-(C4) check" in summary
    assert_png(figure)

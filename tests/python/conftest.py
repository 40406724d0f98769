"""Shared fixtures of the Python module's tests: the source tree, the `overtake` binary the module
belongs to, and `overtake solve` as the CLI runs it (the reference the bindings must agree with)."""
import glob
import json
import os
import subprocess

import pytest

import overtake

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
INSTANCES = sorted(glob.glob(os.path.join(ROOT, "data", "instances", "inst-*.json")))


@pytest.fixture(scope="session")
def root():
    return ROOT


def cli(*args, check=True):
    """`overtake ARGS...` -> CompletedProcess (text)."""
    done = subprocess.run([overtake.binary(), *args], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"overtake {' '.join(args)} exited {done.returncode}: {done.stderr}")
    return done


def cli_solve(backend, paths, sets=()):
    """The solution lines of `overtake solve --backend BACKEND [--set ...] PATHS...`, parsed."""
    args = ["solve", "--backend", backend]
    for s in sets:
        args += ["--set", s]
    done = cli(*args, *paths, check=False)
    return [json.loads(line) for line in done.stdout.splitlines()], done

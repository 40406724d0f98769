#!/usr/bin/env python3
"""The include-direction check: passes on the tree, fails on planted violations."""
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
CHECK = ROOT / "scripts" / "check_floors.py"


def run(tree):
    return subprocess.run([sys.executable, str(CHECK), str(tree)], capture_output=True, text=True)


def planted(files):
    tmp = pathlib.Path(tempfile.mkdtemp())
    for name, text in files.items():
        (tmp / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp / name).write_text(text)
    return run(tmp)


def main():
    tree = run(ROOT)
    assert tree.returncode == 0, tree.stdout
    cases = {
        "solvers includes sim": {"solvers/a.cc": '#include "sim/run.h"\n'},
        "control includes config": {"control/a.h": '#include "config/config.h"\n'},
        "control includes libsumo": {"control/a.cc": "#include <libsumo/libsumo.h>\n"},
        "formulation includes config (same floor)": {"formulation/a.cc": '#include "config/config.h"\n'},
        "io includes config": {"io/a.cc": '#include "config/config.h"\n'},
        "fuzz includes libsumo": {"fuzz/a.cc": "#include <libsumo/libsumo.h>\n"},
    }
    for name, files in cases.items():
        result = planted(files)
        assert result.returncode == 1 and "violation" in result.stdout, f"{name}: {result.stdout}"
    allowed = planted({"sim/a.cc": '#include "control/scene.h"\n#include <libsumo/libsumo.h>\n',
                       "cli/a.cc": '#include "experiments/x.h"\n',
                       "fuzz/a.cc": '#include "experiments/x.h"\n#include "sim/settings.h"\n'})
    assert allowed.returncode == 0, allowed.stdout
    print("floors_test: ok")


if __name__ == "__main__":
    main()

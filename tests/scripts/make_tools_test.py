#!/usr/bin/env python3
"""scripts/check_make_tools.py: passes on the tree, and fails on planted trees whose scripts call
a program that install-deps does not install and that they do not guard, or one it does not know."""
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
CHECK = ROOT / "scripts" / "check_make_tools.py"
MAKEFILE = "JOBS ?= $(shell nproc)\n.PHONY: deps mutants\ndeps:\n\t@bash scripts/install-deps.sh\n" \
           "mutants: deps\n\t@JOBS=$(JOBS) bash scripts/mutants.sh\n"


def install_deps(*packages):
    return "#!/usr/bin/env bash\npackages=(\n  cmake  # (building)\n" + "".join(f"  {p}\n" for p in packages) + ")\n"


def run(tree):
    return subprocess.run([sys.executable, str(CHECK), str(tree)], capture_output=True, text=True)


SCRATCH = tempfile.TemporaryDirectory(prefix="make_tools_test")


def planted(files, packages=()):
    tmp = pathlib.Path(tempfile.mkdtemp(dir=SCRATCH.name))
    files = {"Makefile": MAKEFILE, "scripts/install-deps.sh": install_deps(*packages), **files}
    for name, text in files.items():
        (tmp / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp / name).write_text(text)
    return run(tmp)


# The bug of issue 24: the mutants' copy configured with ccache as its launcher, unguarded.
CCACHE = 'cmake -S src -B "$build" \\\n  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >log 2>&1\n'
GUARDED = 'launcher=()\nif command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi\n' \
          'cmake -S src "${launcher[@]}"\n'


def fails(result, *words):
    return result.returncode == 1 and all(w in result.stdout for w in words)


def main():
    tree = run(ROOT)
    assert tree.returncode == 0, tree.stdout

    result = planted({"scripts/mutants.sh": CCACHE})
    assert fails(result, "make mutants: scripts/mutants.sh:1: calls `ccache`", "not guarded"), result.stdout
    assert planted({"scripts/mutants.sh": CCACHE}, ["ccache"]).returncode == 0
    assert planted({"scripts/mutants.sh": GUARDED}).returncode == 0
    # A guard after the call does not count.
    late = planted({"scripts/mutants.sh": "ccache -s\ncommand -v ccache\n"})
    assert fails(late, "scripts/mutants.sh:1: calls `ccache`"), late.stdout

    cases = {  # script text -> words of the failure
        "x=$(sbatch job.sh)\n": ["scripts/mutants.sh:1: calls `sbatch`"],
        'echo "at $(date), $(squeue -h)" | tee -a log\n': ["calls `squeue`"],
        "nice -n 5 xvfb-run true\n": ["calls `xvfb-run`"],
        "ls | xargs -I{} gnuplot {}\n": ["calls `gnuplot`"],
        "f() { sshd -D; }\nf\n": ["scripts/mutants.sh:1: calls `sshd`"],
        "frobnicate --all\n": ["calls program `frobnicate`", "PROGRAMS table"],
        "bash scripts/inner.sh\n": ["scripts/inner.sh:2: calls `parallel`"],
        "python3 scripts/plot.py\n": ["scripts/plot.py:1: calls `numpy`", "scripts/plot.py:3: calls `gnuplot`"],
        'case "$1" in a) ls ;; esac\n': ["unsupported syntax"],
        "echo `parallel`\n": ["unsupported syntax"],
    }
    extra = {"scripts/inner.sh": "#!/usr/bin/env bash\nparallel -j2 ::: a\n",
             "scripts/plot.py": "import numpy\nimport subprocess, json\nsubprocess.run(['gnuplot'], input='')\n"}
    for text, words in cases.items():
        result = planted({"scripts/mutants.sh": text, **extra})
        assert fails(result, *words), (text, result.stdout)

    # Not calls: data in quotes, heredoc bodies, comments, redirect targets, array items, guards.
    quiet = ("echo 'sbatch && squeue'  # sbatch\ncat <<EOF > sbatch\nsbatch\nEOF\n"
             "packages=(\n  sbatch  # (x)\n)\n"
             "if command -v parallel >/dev/null 2>&1; then parallel ::: a; fi\n"
             "python3 - <<'PY'\nimport numpy\nPY\n")
    result = planted({"scripts/mutants.sh": quiet}, ["python3"])
    assert result.returncode == 0, result.stdout
    print("make_tools_test: ok")


if __name__ == "__main__":
    main()

"""simulate(), sweep() and report(): the `overtake` binary run as a child process, exactly as
from a shell, so that SUMO (loaded only by `overtake simulate`) runs outside the interpreter and
a crash in it is an exception here, not a dead interpreter."""
import os
import signal
import subprocess
import tempfile

from . import _build
from .errors import SimulationError, SweepFailedError
from .run_files import load_run
from .sweep_files import load_sweep
from .toml_values import set_arguments, toml_value

STDERR_LINES = 20  # lines of the child's stderr kept in an error's message


def binary():
    """The `overtake` executable: $OVERTAKE_BINARY, else the one of the build this package is from."""
    return os.environ.get("OVERTAKE_BINARY", _build.OVERTAKE_BINARY)


def describe_exit(returncode):
    if returncode < 0:
        try:
            return f"was killed by {signal.Signals(-returncode).name}"
        except ValueError:
            return f"was killed by signal {-returncode}"
    return f"exited with code {returncode}" + (" (usage or config error: nothing was run)" if returncode == 2 else "")


def run_command(subcommand, args, out, error_type, quiet):
    """Runs `overtake SUBCOMMAND ARGS...`; raises error_type naming the command, how it ended and
    the last lines of its stderr unless it exits 0. With quiet=False its stderr (progress lines)
    passes through to ours."""
    command = [binary(), subcommand, *args]
    try:
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE if quiet else None, text=True)
    except OSError as e:
        raise error_type(f"overtake {subcommand}: cannot run {command[0]}: {e}", None, command, "", out) from None
    if done.returncode != 0:
        tail = "\n".join((done.stderr or "").strip().splitlines()[-STDERR_LINES:])
        raise error_type(f"overtake {subcommand} {describe_exit(done.returncode)}" + (f":\n{tail}" if tail else ""),
                         done.returncode, command, tail, out)
    return done.stdout


def simulate(config, set=None, out=None, *, dump_instances=None, dump_every=None, quiet=True):
    """One closed-loop SUMO run: `overtake simulate --config CONFIG [--set key=value ...] --out OUT
    [--dump-instances DIR [--dump-every N]]`, then load_run(OUT).

    config: a run config (TOML file); set: {key: value} overrides (numbers, booleans, strings,
    lists); out: the run folder (missing, empty, or a run folder to replace). Raises SimulationError
    when the run fails or is killed (its message holds the CLI's, e.g. an unknown config key)."""
    if out is None:
        raise TypeError("simulate: out= is required (the run folder)")
    args = ["--config", os.fspath(config), *set_arguments(set), "--out", os.fspath(out)]
    if dump_instances is not None:
        args += ["--dump-instances", os.fspath(dump_instances)]
        if dump_every is not None:
            args += ["--dump-every", str(int(dump_every))]
    run_command("simulate", args, os.fspath(out), SimulationError, quiet)
    return load_run(out)


def sweep_file_text(base, grid, fixed):
    """A sweep file (docs/experiments.md): base, [grid] key = [values], [set] key = value."""
    lines = [f"base = {toml_value(os.path.abspath(os.fspath(base)), 'base')}", "", "[grid]"]
    lines += [f"{toml_value(key, 'grid')} = {toml_value(list(values), key)}" for key, values in (grid or {}).items()]
    lines += ["", "[set]"]
    lines += [f"{toml_value(key, 'set')} = {toml_value(value, key)}" for key, value in (fixed or {}).items()]
    return "\n".join(lines) + "\n"


def sweep(config=None, out=None, *, base=None, grid=None, set=None, jobs=None, executor="local", quiet=True):
    """A parameter sweep: `overtake sweep --config SWEEP.toml --out OUT [--jobs N] [--executor E]`,
    then load_sweep(OUT). Either config= a sweep file, or base= a run config with grid={key:
    [values]} and set={key: value}, from which the sweep file is written. Resumable as the CLI is:
    a rerun into the same OUT runs only the points without results. Raises SweepFailedError when
    the sweep fails or some point did (the others' results are in OUT)."""
    if out is None:
        raise TypeError("sweep: out= is required (the sweep folder)")
    if (config is None) == (base is None):
        raise TypeError("sweep: give either config= (a sweep file) or base= with grid= and set=")
    extra = (["--jobs", str(int(jobs))] if jobs is not None else []) + ["--executor", executor]
    with tempfile.TemporaryDirectory(prefix="overtake-sweep-") as tmp:
        if config is None:
            config = os.path.join(tmp, "sweep.toml")
            with open(config, "w") as f:
                f.write(sweep_file_text(base, grid, set))
        run_command("sweep", ["--config", os.fspath(config), "--out", os.fspath(out), *extra], os.fspath(out),
                    SweepFailedError, quiet)
    return load_sweep(out)


def report(path, quiet=True):
    """`overtake report PATH`: figures and report.md of a run or sweep folder; returns the CLI's output."""
    return run_command("report", [os.fspath(path)], os.fspath(path), SimulationError, quiet)

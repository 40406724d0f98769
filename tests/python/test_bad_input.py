"""Bad input raises a package exception (never a crash) whose message names the field, key or
folder, and where `overtake` has the same case, it is the CLI's message."""
import json
import os
import re
import stat

import numpy as np
import pytest

import overtake
from conftest import INSTANCES, cli, cli_solve


def broken_instance(tmp_path, change):
    """A copy of inst-000 with `change(dict)` applied, as a file."""
    with open(INSTANCES[0]) as f:
        data = json.load(f)
    change(data)
    path = tmp_path / "broken.json"
    path.write_text(json.dumps(data))
    return path, data


def assert_same_message_as_solve(path, error):
    """`overtake solve` reports a malformed instance on its solution line; same text as ours."""
    lines, _ = cli_solve("bnb", [str(path)])
    assert lines[0]["status"] == "error"
    assert lines[0]["message"] == str(error.value)


@pytest.mark.parametrize("change, field", [
    (lambda d: d.pop("horizon"), "horizon: expected a value, got nothing (missing)"),
    (lambda d: d["ego"].pop("v"), "ego.v: expected a value, got nothing (missing)"),
    (lambda d: d["vehicles"][1]["s"].pop(), "vehicles[1].s: expected 21 numbers (horizon + 1), got 20"),
    (lambda d: d["vehicles"][0].update(lane=2), "vehicles[0].lane: expected 0 (own lane) or 1 (oncoming lane), got 2"),
    (lambda d: d["limits"].update(a_min=1.0), "limits.a_min: expected a number < 0, got 1"),
])
def test_file_errors_name_the_field_as_the_cli_does(tmp_path, change, field):
    path, data = broken_instance(tmp_path, change)
    with pytest.raises(overtake.InstanceError) as error:
        overtake.Instance.from_file(path)
    assert field in str(error.value) and str(path) in str(error.value)
    assert_same_message_as_solve(path, error)
    # The same data as text and as a dict: the same field, without the file name.
    for read in (lambda: overtake.Instance.from_json(json.dumps(data)), lambda: overtake.Instance.from_dict(data)):
        with pytest.raises(overtake.InstanceError, match=re.escape(field)):
            read()


def test_errors_are_value_errors_of_the_package():
    assert issubclass(overtake.InstanceError, overtake.Error) and issubclass(overtake.InstanceError, ValueError)
    assert issubclass(overtake.SettingsError, overtake.Error) and issubclass(overtake.SettingsError, ValueError)
    with pytest.raises(overtake.InstanceError, match="format: expected"):
        overtake.Instance.from_json('{"format": "something-else"}')
    with pytest.raises(overtake.InstanceError):
        overtake.Instance.from_json("{ not json")
    with pytest.raises(overtake.InstanceError, match="/nonexistent/instance.json: no such file"):
        overtake.Instance.from_file("/nonexistent/instance.json")


EGO = dict(s=0.0, v=15.0, lane=0, length=5.0)


def vehicle(n=21, **kw):
    return dict(dict(lane=0, length=5.0, s=np.linspace(50.0, 150.0, n), v=np.full(n, 10.0)), **kw)


def test_numpy_input_errors_name_the_field():
    cases = [
        (dict(vehicles=[vehicle(), vehicle(20)]), r"vehicles\[1\]\.s: expected 21 numbers \(horizon \+ 1\), got 20"),
        (dict(vehicles=[vehicle(s=np.array([np.nan] * 21))]), r"vehicles\[0\]\.s\[0\]: expected a finite number"),
        (dict(vehicles=[vehicle(lane=0.0)]), r"vehicles\[0\]\.lane: expected an integer, got a number"),
        (dict(vehicles=[{k: v for k, v in vehicle().items() if k != "v"}]), r"vehicles\[0\]\.v: expected a value, got nothing"),
        (dict(limits={"vmax": 30.0}), r"limits\.vmax: unknown field \(known: a_max, a_min, v_max\)"),
        (dict(horizon=0), r"horizon: expected an integer from 1 to"),
        (dict(vehicles=[vehicle(s=object())]), r"vehicles\[0\]\.s: expected a number, string, list, array or dict, got a object"),
    ]
    for kwargs, message in cases:
        with pytest.raises(overtake.InstanceError, match=message):
            overtake.Instance(ego=EGO, **kwargs)
    with pytest.raises(overtake.InstanceError, match="ego.v: expected a value"):
        overtake.Instance(ego=dict(s=0.0, lane=0, length=5.0))


def first_stderr_line(done):
    return done.stderr.strip().splitlines()[0].removeprefix("overtake solve: ")


def test_unknown_backend_and_bad_settings_raise_the_cli_message():
    inst = overtake.Instance.from_file(INSTANCES[0])
    cases = [  # solve(...) keyword arguments and the equivalent `overtake solve` arguments
        (dict(backend="simplex"), ["--backend", "simplex"]),
        (dict(backend="enum", max_switchez=4), ["--backend", "enum", "--set", "solver.enum.max_switchez=4"]),
        (dict(backend="enum", max_switches=2.5), ["--backend", "enum", "--set", "solver.enum.max_switches=2.5"]),
        (dict(backend="bnb", qp="fastest"), ["--backend", "bnb", "--set", "solver.bnb.qp=fastest"]),
        (dict(backend="bnb", time_limit_ms=-1.0), ["--backend", "bnb", "--set", "solver.bnb.time_limit_ms=-1.0"]),
    ]
    for kwargs, args in cases:
        with pytest.raises(overtake.SettingsError) as error:
            overtake.solve(inst, **kwargs)
        done = cli("solve", *args, INSTANCES[0], check=False)
        assert done.returncode == 2
        assert str(error.value) == first_stderr_line(done), args
    with pytest.raises(overtake.SettingsError, match="solver.bnb.time_limit_ms: expected a number, an integer"):
        overtake.solve(inst, time_limit_ms=[1, 2])
    with pytest.raises(TypeError, match=r"warm_start: expected \(u, lanes\)"):
        overtake.solve(inst, warm_start=("fast", "left"))


def test_check_and_objective_reject_wrong_lengths():
    inst = overtake.Instance.from_file(INSTANCES[0])
    report = overtake.check(inst, np.zeros(19), np.zeros(19, dtype=int))
    assert not report and report.constraint == "shape"
    with pytest.raises(ValueError, match="u: expected 20 values"):
        overtake.objective(inst, np.zeros(19), np.zeros(20, dtype=int))
    with pytest.raises(ValueError, match="lanes: expected 20 values"):
        overtake.objective(inst, np.zeros(20), np.zeros(21, dtype=int))


def test_folders_that_are_not_runs_or_sweeps(tmp_path):
    with pytest.raises(overtake.NotARunError, match="not a run folder \\(no metrics.json\\)"):
        overtake.load_run(tmp_path)
    with pytest.raises(overtake.NotARunError, match="not a folder"):
        overtake.load_run(tmp_path / "missing")
    (tmp_path / "metrics.json").write_text('{"format": "overtake-sweep/1"}')
    with pytest.raises(overtake.NotARunError, match="metrics.json: format: expected overtake-metrics/1"):
        overtake.load_run(tmp_path)
    with pytest.raises(overtake.SweepError, match="not a sweep folder"):
        overtake.load_sweep(tmp_path)
    (tmp_path / "sweep.json").write_text('{"format": "overtake-run/1"}')
    with pytest.raises(overtake.SweepError, match="sweep.json: format: expected overtake-sweep/1"):
        overtake.load_sweep(tmp_path)


def test_simulate_errors_are_exceptions(tmp_path, root, monkeypatch):
    config = os.path.join(root, "experiments", "configs", "demo.toml")
    with pytest.raises(overtake.SimulationError, match="(?s)exited with code 2.*sim.durration: unknown key") as error:
        overtake.simulate(config, set={"sim.durration": 10}, out=tmp_path / "run")
    assert error.value.returncode == 2
    # A child that dies of a signal (as SUMO crashing would take it) is an exception too.
    crash = tmp_path / "crashing-overtake"
    crash.write_text("#!/bin/sh\necho 'segfault ahead' >&2\nkill -SEGV $$\n")
    crash.chmod(crash.stat().st_mode | stat.S_IXUSR)
    monkeypatch.setenv("OVERTAKE_BINARY", str(crash))
    with pytest.raises(overtake.SimulationError, match="was killed by SIGSEGV:\nsegfault ahead") as error:
        overtake.simulate(config, out=tmp_path / "run")
    assert error.value.returncode == -11
    with pytest.raises(overtake.SweepFailedError, match="was killed by SIGSEGV"):
        overtake.sweep(base=config, grid={"sim.seed": [1]}, out=tmp_path / "sweep")

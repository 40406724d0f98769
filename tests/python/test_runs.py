"""simulate() and load_run() on a fresh short run, sweep() and load_sweep() on a small sweep:
the DataFrames hold the files' values with the declared column types, and the sweep tables equal
the CLI's summary.csv and report/aggregate.csv."""
import csv
import json
import math
import os

import numpy as np
import pandas
import pytest

import overtake
from overtake.run_columns import COLUMNS

SHORT = {"sim.duration": 60, "sim.warmup": 10}


@pytest.fixture(scope="module")
def run(tmp_path_factory, root):
    out = tmp_path_factory.mktemp("run") / "demo"
    dumps = tmp_path_factory.mktemp("dumps")
    config = os.path.join(root, "experiments", "configs", "demo.toml")
    return overtake.simulate(config, set=dict(SHORT, **{"cav.mode": "global"}), out=out, dump_instances=dumps,
                             dump_every=10), dumps


def test_metrics_and_config_are_the_files(run):
    r, _ = run
    with open(os.path.join(r.path, "metrics.json")) as f:
        assert r.metrics == json.load(f)
    assert r.metrics["format"] == "overtake-metrics/1"
    assert r.config["sim"]["duration"] == 60 and r.config["cav"]["mode"] == "global"
    assert r.timing["real_time_factor"] > 0
    assert len(r.solves) > 0 and len(r.trajectories) > 0


@pytest.mark.parametrize("name", sorted(COLUMNS))
def test_tables_have_the_declared_types_and_the_files_values(run, name):
    r, _ = run
    table = {"events.csv": r.events, "solves.csv": r.solves, "trajectories.csv": r.trajectories}[name]
    with open(os.path.join(r.path, name)) as f:
        rows = list(csv.DictReader(f))
    header = list(rows[0].keys()) if rows else next(csv.reader(open(os.path.join(r.path, name))))
    untyped = [c for c in header if c not in COLUMNS[name]]
    assert not untyped, f"{name}: give these columns a type in python/overtake/run_columns.py: {untyped}"
    assert list(table.columns) == header and len(table) == len(rows)
    for column, kind in COLUMNS[name].items():
        if column not in table:
            continue
        series = table[column]
        assert str(series.dtype) == kind, column
        for i in range(0, len(rows), max(1, len(rows) // 50)):  # a sample of rows, against the text
            text, value = rows[i][column], series.iloc[i]
            if kind == "category":
                assert (text == "" and pandas.isna(value)) or value == text, (column, i)
            elif kind == "bool":
                assert value == (text == "1"), (column, i)
            elif kind == "int64":
                assert value == int(text), (column, i)
            else:
                assert (text == "" and math.isnan(value)) or value == float(text), (column, i)


def test_events_count_the_metrics_attempts(run):
    r, _ = run
    measured = r.events[r.events.measured]
    assert len(measured) == r.metrics["attempts"]
    assert int(measured.success.sum()) == r.metrics["attempt_outcomes"].get("success", 0)


def test_dumped_instances_read_and_solve(run):
    _, dumps = run
    files = sorted(os.listdir(dumps))
    assert files
    inst = overtake.Instance.from_file(os.path.join(dumps, files[0]))
    assert overtake.solve(inst).status in ("optimal", "feasible", "infeasible")


@pytest.fixture(scope="module")
def small_sweep(tmp_path_factory, root):
    out = tmp_path_factory.mktemp("sweep") / "flow"
    base = os.path.join(root, "experiments", "configs", "demo.toml")
    sweep = overtake.sweep(base=base, grid={"traffic.flow": [4, 8], "cav.mode": ["global"], "sim.seed": [1, 2]},
                           set=SHORT, out=out, jobs=2)
    overtake.report(out)
    return sweep


def read_csv_numbers(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_sweep_tables_equal_the_clis(small_sweep):
    s = small_sweep
    assert len(s.summary) == 4 and len(s.aggregate) == 2 and s.missing == []
    assert s.summary["flow"].tolist() == [4, 4, 8, 8] and s.summary["seed"].tolist() == [1, 2, 1, 2]
    assert s.summary["flow"].dtype == np.int64 and isinstance(s.summary["mode"].dtype, pandas.CategoricalDtype)
    assert s.aggregate["runs"].tolist() == [2, 2]
    for table, path in ((s.summary, os.path.join(s.path, "summary.csv")),
                        (s.aggregate, os.path.join(s.path, "report", "aggregate.csv"))):
        rows = read_csv_numbers(path)
        assert [c for c in table.columns if c != "id"] == list(rows[0].keys())
        for i, row in enumerate(rows):
            for column, text in row.items():
                value = table[column].iloc[i]
                if column in ("flow", "mode", "seed", "runs"):
                    assert str(value) == text
                elif text == "":
                    assert math.isnan(value), column
                else:  # the CSVs hold 6 significant digits
                    assert value == pytest.approx(float(text), rel=5e-6, abs=1e-12), column
    first = s.run(s.summary["id"].iloc[0])
    assert first.metrics["attempts"] == s.summary["attempts"].iloc[0]
    assert s.metric_labels["success_ratio"]

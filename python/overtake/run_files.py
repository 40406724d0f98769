"""load_run(dir): one `overtake simulate` run folder as Python objects: metrics.json and
timing.json as dicts, config.toml as a dict, and events.csv, solves.csv and trajectories.csv as
pandas DataFrames with the column types of run_columns.py."""
from __future__ import annotations  # pandas types in annotations, imported on use

import dataclasses
import json
import os
import tomllib


from .errors import NotARunError
from .run_columns import BOOL, COLUMNS, INT

METRICS_FORMAT = "overtake-metrics/1"


@dataclasses.dataclass
class Run:
    path: str
    metrics: dict            # metrics.json (format overtake-metrics/1)
    timing: dict             # timing.json (wall time, real-time factor, solve-time statistics); {} if absent
    config: dict             # config.toml, the resolved configuration (every value used, defaults included)
    events: pandas.DataFrame        # events.csv: one row per overtaking attempt
    solves: pandas.DataFrame        # solves.csv: one row per controller decision
    trajectories: pandas.DataFrame  # trajectories.csv: every vehicle every sim.trajectory_interval s

    def __repr__(self):
        return (f"Run({self.path!r}: {self.metrics.get('attempts')} attempts, {len(self.solves)} solves, "
                f"{len(self.trajectories)} trajectory rows)")


def read_table(path, name):
    """One CSV of a run folder with its column types; a cell that does not fit its column's type
    raises NotARunError naming the file and the column."""
    import pandas  # here, not at the top: it takes most of a second, and solving needs none of it
    file = os.path.join(path, name)
    if not os.path.isfile(file):
        raise NotARunError(f"{file}: missing; expected the {name} that overtake simulate writes")
    types = COLUMNS[name]
    # Integers and booleans are read as numbers first, so that an empty cell is reported, not guessed.
    read_as = {c: ("float64" if t in (INT, BOOL) else t) for c, t in types.items()}
    # round_trip: the files hold the fewest digits that read back (io::NumberText); the default
    # fast parser can be one unit in the last place off.
    table = pandas.read_csv(file, dtype=read_as, keep_default_na=False, na_values=[""], float_precision="round_trip")
    for column, kind in types.items():
        if column not in table or kind not in (INT, BOOL):
            continue
        values = table[column]
        if values.isna().any() or (values % 1 != 0).any() or (kind == BOOL and not values.isin([0, 1]).all()):
            raise NotARunError(f"{file}: column {column}: expected {'0 or 1' if kind == BOOL else 'integers'} in every row")
        table[column] = values.astype(kind)
    return table


def read_json(path, name, required):
    file = os.path.join(path, name)
    if not os.path.isfile(file):
        if required:
            raise NotARunError(f"{path}: not a run folder (no {name}); expected a folder written by overtake simulate")
        return {}
    try:
        with open(file) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise NotARunError(f"{file}: cannot be read as JSON ({e})") from None


def load_run(path):
    """The run folder `path` (`overtake simulate --out PATH`) as a Run. Raises NotARunError naming
    the file when it is not one (no metrics.json of format overtake-metrics/1, a missing CSV)."""
    path = os.fspath(path)
    if not os.path.isdir(path):
        raise NotARunError(f"{path}: not a folder; expected a run folder written by overtake simulate")
    metrics = read_json(path, "metrics.json", required=True)
    if not isinstance(metrics, dict) or metrics.get("format") != METRICS_FORMAT:
        raise NotARunError(f"{os.path.join(path, 'metrics.json')}: format: expected {METRICS_FORMAT}")
    config = {}
    config_file = os.path.join(path, "config.toml")
    if os.path.isfile(config_file):
        with open(config_file, "rb") as f:
            config = tomllib.load(f)
    return Run(path=path, metrics=metrics, timing=read_json(path, "timing.json", required=False), config=config,
               events=read_table(path, "events.csv"), solves=read_table(path, "solves.csv"),
               trajectories=read_table(path, "trajectories.csv"))

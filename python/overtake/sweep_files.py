"""load_sweep(dir): one `overtake sweep` folder as Python objects. The summary (one row per point
with results) and the aggregate over seeds (mean, 95% interval, min, max per metric) come from the
C++ code of `overtake report` (experiments/report), so they equal summary.csv and
report/aggregate.csv to their printed digits."""
from __future__ import annotations  # pandas types in annotations, imported on use

import dataclasses
import json
import os


from . import _overtake
from .errors import SweepError
from .run_files import load_run
from .toml_values import from_toml_value


@dataclasses.dataclass
class Sweep:
    path: str
    manifest: dict               # sweep.json (overtake-sweep/1): base, grid, fixed overrides, points and statuses
    summary: pandas.DataFrame    # id, the grid labels, then every metric of summary.csv (float64, NaN when none)
    aggregate: pandas.DataFrame  # the labels but the seed's, runs, then <metric>_mean, _lo, _hi, _min, _max
    missing: list                # "id: why" of every point without usable results
    metric_labels: dict          # metric -> its label with the unit, for axes

    def run(self, point_id):
        """The run folder of one point (an id of summary.id) as a Run."""
        return load_run(os.path.join(self.path, "runs", point_id))

    def __repr__(self):
        return f"Sweep({self.path!r}: {len(self.summary)} runs, {len(self.aggregate)} groups, {len(self.missing)} missing)"


def grid_column(texts, axis_values):
    """A grid label's column: numbers and booleans as such, strings as a categorical in grid order."""
    import pandas  # on use, as in run_files.read_table
    values = [from_toml_value(t) for t in texts]
    order = [from_toml_value(t) for t in axis_values]
    if all(isinstance(v, str) for v in order):
        return pandas.Categorical(values, categories=order, ordered=True)
    return pandas.Series(values, dtype=None if values else "float64").to_numpy()


def frame(columns, grid_values):
    import pandas
    data = {}
    for name, values in columns.items():
        data[name] = grid_column(values, grid_values[name]) if name in grid_values else values
    return pandas.DataFrame(data)


def load_sweep(path):
    """The sweep folder `path` (`overtake sweep --out PATH`) as a Sweep; raises SweepError naming the
    file when PATH/sweep.json is missing or not an overtake-sweep/1 file."""
    path = os.fspath(path)
    if not os.path.isfile(os.path.join(path, "sweep.json")):
        raise SweepError(f"{path}: not a sweep folder (no sweep.json); expected a folder written by overtake sweep")
    tables = _overtake.sweep_tables(path)
    with open(os.path.join(path, "sweep.json")) as f:
        manifest = json.load(f)
    # Each grid label's values in grid order (labels as summary.csv has them: the key's last part,
    # or the whole key when two axes share it).
    labels = {}
    for axis in manifest.get("grid", []):
        labels[axis["label"]] = [json.dumps(v) for v in axis["values"]]  # JSON scalars are TOML
    return Sweep(path=path, manifest=manifest, summary=frame(tables["summary"], labels),
                 aggregate=frame(tables["aggregate"], labels), missing=list(tables["missing"]),
                 metric_labels=dict(tables["metric_labels"]))

"""overtake.Instance: every way in and out (file, JSON text, dict, numpy arrays, pickle) gives the
same instance, and the numpy views hold the file's numbers."""
import json
import pickle

import numpy as np
import pytest

import overtake
from conftest import INSTANCES


def test_the_data_set_is_there():
    assert len(INSTANCES) == 130


@pytest.mark.parametrize("path", INSTANCES[::13])
def test_round_trips(path, tmp_path):
    inst = overtake.Instance.from_file(path)
    assert overtake.Instance.from_json(inst.to_json()) == inst
    assert overtake.Instance.from_dict(inst.to_dict()) == inst
    assert pickle.loads(pickle.dumps(inst)) == inst
    inst.write(tmp_path / "copy.json")
    assert overtake.Instance.from_file(tmp_path / "copy.json") == inst
    assert (tmp_path / "copy.json").read_text() == inst.to_json() + "\n"


@pytest.mark.parametrize("path", INSTANCES[::13])
def test_views_hold_the_files_numbers(path):
    inst = overtake.Instance.from_file(path)
    with open(path) as f:
        raw = json.load(f)
    assert inst.horizon == raw["horizon"] and inst.dt == raw["dt"]
    assert inst.ego == raw["ego"] and inst.limits == raw["limits"] and inst.weights == raw["weights"]
    n, h = len(raw["vehicles"]), raw["horizon"]
    assert inst.vehicle_s.shape == (n, h + 1) and inst.vehicle_v.shape == (n, h + 1)
    for p, veh in enumerate(raw["vehicles"]):
        assert inst.vehicle_s[p].tolist() == veh["s"]
        assert inst.vehicle_v[p].tolist() == veh["v"]
        assert inst.vehicle_lanes[p] == veh["lane"] and inst.vehicle_lengths[p] == veh["length"]
        assert inst.vehicle_ids[p] == veh.get("id", "")


def test_numpy_construction_equals_the_file():
    path = next(p for p in INSTANCES if len(json.load(open(p))["vehicles"]) >= 3)
    ref = overtake.Instance.from_file(path)
    vehicles = [dict(id=i, lane=int(lane), length=float(length), s=s, v=v)
                for i, lane, length, s, v in zip(ref.vehicle_ids, ref.vehicle_lanes, ref.vehicle_lengths,
                                                 ref.vehicle_s, ref.vehicle_v)]
    built = overtake.Instance(ego=ref.ego, vehicles=vehicles, horizon=ref.horizon, dt=ref.dt, limits=ref.limits,
                              weights=ref.weights, margins=ref.margins)
    assert built == ref
    assert isinstance(ref.vehicle_s, np.ndarray) and ref.vehicle_s.dtype == np.float64


def test_defaults_are_the_papers():
    inst = overtake.Instance(ego=dict(s=0.0, v=15.0, lane=0, length=5.0))
    assert (inst.horizon, inst.dt) == (20, 0.5)
    assert inst.limits == {"v_max": 20.0, "a_max": 4.0, "a_min": -9.0}
    assert inst.margins == {"nominal": 10.0, "velocity": 5.0, "accel": 5.0, "lane": 10.0}
    assert inst.vehicles == [] and inst.vehicle_s.shape == (0, 21)
    changed = overtake.Instance(ego=inst.ego, weights={"lane": 3.0})
    assert changed.weights == {"speed": 1.0, "lane": 3.0, "smooth": 0.5}
    assert changed != inst

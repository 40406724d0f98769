"""overtake.failed_attempts on a pass that failed in the closed loop (cooperative, flow 10, seed 1:
cav.ba.11 pulled out at 393.0 s to return between hdv.ba.35 and hdv.ba.33 and saw hdv.ba.34,
hidden ahead of its leader, from the oncoming lane at 393.5 s), and on that committed problem as
the pass problem predicted it, with one thing changed at a time: each cause is found, and only
its own."""
import copy
import csv
import json
import math
import os

import pytest

import overtake
from overtake import failed_attempts as fa

DATA = os.path.join(os.path.dirname(__file__), "data", "failed_attempts")


def load(name):
    with open(os.path.join(DATA, name)) as f:
        return json.load(f)


@pytest.fixture(scope="module")
def pair():
    return load("t00393000_cav.ba.11_pass.json"), load("t00393500_cav.ba.11_committed.json")


def predicted(pass_problem, committed):
    """`committed` with the ego where the pass plan's first step takes it and every vehicle the
    pass problem knew where it predicted it one period on: nothing breaks the shifted plan."""
    plan = overtake.solve(overtake.Instance.from_dict(pass_problem))
    s1 = overtake.ego_positions(overtake.Instance.from_dict(pass_problem), plan.u)[1]
    out = copy.deepcopy(committed)
    out["ego"].update(s=s1, v=plan.u[0], lane=int(plan.lanes[0]))
    known = {v["id"]: v for v in pass_problem["vehicles"] if fa._real(v)}
    vehicles = []
    for v in out["vehicles"]:
        if not fa._real(v):
            vehicles.append(v)
        elif v["id"] in known:
            p = known[v["id"]]
            vehicles.append(dict(p, s=p["s"][1:] + [2 * p["s"][-1] - p["s"][-2]], v=p["v"][1:] + p["v"][-1:]))
    out["vehicles"] = vehicles
    return out


def test_the_closed_loop_failure_is_the_hidden_vehicle(pair):
    got = fa.classify(*pair)
    assert got["cause"] == "hidden_own_lane"
    assert got["vehicle"] == "hdv.ba.34"
    assert got["violation_m"] > 1.0


def test_as_predicted_the_shifted_plan_stays_feasible(pair):
    assert fa.classify(pair[0], predicted(*pair))["cause"] == "plan_feasible"


def test_a_vehicle_hidden_in_the_return_gap(pair):
    c = predicted(*pair)
    c["vehicles"].insert(0, next(v for v in pair[1]["vehicles"] if v["id"] == "hdv.ba.34"))
    assert fa.classify(pair[0], c)["cause"] == "hidden_own_lane"


def test_a_leader_faster_than_predicted(pair):
    c = predicted(*pair)
    leader = next(v for v in c["vehicles"] if v["id"] == "hdv.ba.35")
    leader["s"] = [x + 0.6 * j for j, x in enumerate(leader["s"])]  # 1.2 m/s faster
    got = fa.classify(pair[0], c)
    assert got["cause"] == "own_prediction" and got["vehicle"] == "hdv.ba.35"
    assert got["violation_m"] > 0


def test_an_oncoming_vehicle_first_seen_now(pair):
    c = predicted(*pair)
    ego = c["ego"]["s"]
    c["vehicles"].insert(0, {"id": "hdv.ab.99", "lane": 1, "length": 5.0,
                             "s": [ego + 150 - 10 * j for j in range(21)], "v": [20.0] * 21})
    assert fa.classify(pair[0], c)["cause"] == "new_oncoming"


def test_a_sight_that_shrank(pair):
    c = predicted(*pair)
    unseen = next(v for v in c["vehicles"] if v["id"] == fa.UNSEEN_ID)
    near = unseen["s"][0] - unseen["length"] - c["ego"]["s"]
    unseen["s"] = [x - (near - 120) for x in unseen["s"]]  # its near end 120 m ahead
    got = fa.classify(pair[0], c)
    assert got["cause"] == "sight" and got["vehicle"] == fa.UNSEEN_ID


def test_a_run_folder(tmp_path, pair):
    run, dumps = tmp_path / "run", tmp_path / "dumps"
    run.mkdir()
    dumps.mkdir()
    (run / "config.toml").write_text("[control]\nperiod = 0.5\n")
    for name in os.listdir(DATA):
        (dumps / name).write_text(open(os.path.join(DATA, name)).read())
    columns = ["cav", "start_s", "duration_s", "outcome", "passed", "measured"]
    rows = [["cav.ba.11", "393.1", "1.5", "failed", "0", "1"],
            ["cav.ba.12", "412.1", "1.5", "failed", "0", "1"],   # not dumped
            ["cav.ba.13", "420.1", "4.5", "success", "1", "1"],  # not a failure
            ["cav.ba.14", "100.1", "1.5", "failed", "0", "0"]]   # warm-up
    with open(run / "events.csv", "w", newline="") as f:
        csv.writer(f).writerows([columns] + rows)
    got = fa.failed_attempts(str(run), str(dumps))
    assert [(r["cav"], r["cause"]) for r in got] == [("cav.ba.11", "hidden_own_lane"), ("cav.ba.12", "missing")]
    assert math.isnan(got[1]["violation_m"])
    assert fa.summary(got)["hidden_own_lane"] == 1 and list(fa.summary(got)) == list(fa.CAUSES)


def test_bad_folders_are_named(tmp_path, capsys):
    with pytest.raises(SystemExit) as e:
        fa.main([str(tmp_path / "nope"), str(tmp_path)])
    assert "events.csv" in str(e.value) and "expected a run folder" in str(e.value)

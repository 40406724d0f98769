"""overtake.solve agrees with `overtake solve` on data/instances (same statuses, objectives and
plans), every plan passes overtake.check with the objective overtake.objective computes, and
threads solving at once give the sequential answers."""
import json
import math
import threading

import numpy as np
import pytest

import overtake
from conftest import INSTANCES, cli, cli_solve

# (backend, settings): the exact backend, enum with its default and with fewer switches
# (feasible plans, not exact below H switches), and one rounding backend.
# The rounding backend takes ~50 ms an instance (every 4th instance here) and more on a loaded
# machine, where its 500 ms default limit made the CLI's and the module's statuses differ
# (time_limit against feasible): a limit no solve reaches, so that the two runs are the same.
CASES = [("bnb", {}, 1), ("enum", {}, 1), ("enum", {"max_switches": 1}, 1),
         ("nlopt-round", {"time_limit_ms": 60000}, 4)]


@pytest.fixture(scope="module")
def instances():
    return [overtake.Instance.from_file(p) for p in INSTANCES]


@pytest.mark.parametrize("backend, settings, stride", CASES, ids=lambda c: str(c))
def test_agrees_with_the_cli(instances, backend, settings, stride):
    sets = [f"solver.{backend}.{k}={v}" for k, v in settings.items()]
    reference, done = cli_solve(backend, INSTANCES[::stride], sets)
    assert len(reference) == len(INSTANCES[::stride]), done.stderr
    statuses = {}
    for inst, ref in zip(instances[::stride], reference):
        sol = overtake.solve(inst, backend, **settings)
        assert sol.status == ref["status"], ref["instance"]
        assert sol.backend == ref["backend"] and sol.exact == ref["exact"]
        statuses[sol.status] = statuses.get(sol.status, 0) + 1
        if not sol.has_plan:
            assert math.isnan(sol.objective) and sol.u.size == 0 and "objective" not in ref
            continue
        # The same code on the same numbers: the same plan, to rounding in the last digits.
        assert sol.objective == pytest.approx(ref["objective"], rel=1e-9, abs=1e-9), ref["instance"]
        np.testing.assert_allclose(sol.u, ref["u"], rtol=1e-7, atol=1e-7)
        assert sol.lanes.tolist() == ref["lane"]
        assert sol.stats["nodes_explored"] >= 0 and sol.solve_time_ms > 0 and sol.cpu_time_ms >= 0
        report = overtake.check(inst, sol.u, sol.lanes)
        assert report.feasible, report.message
        assert overtake.objective(inst, sol.u, sol.lanes) == pytest.approx(sol.objective, rel=1e-12, abs=1e-9)
    # The data set's 10 infeasible instances, proven by the exact backend.
    if backend == "bnb":
        assert statuses == {"optimal": 120, "infeasible": 10}


def test_solution_line_is_the_clis_format(instances):
    sol = overtake.solve(instances[0])
    line = json.loads(sol.to_json("x.json"))
    ref, _ = cli_solve("bnb", INSTANCES[:1])
    assert set(line) == set(ref[0]) and line["format"] == "overtake-solution/1" and line["instance"] == "x.json"


def test_backends_list_what_the_cli_lists():
    listed = cli("backends").stdout
    infos = overtake.backends()
    assert [b["name"] for b in infos] == ["bnb", "enum", "ipopt-round", "nlopt-round"]
    assert [b["name"] for b in infos if b["default"]] == [overtake.default_backend()] == ["bnb"]
    for b in infos:
        assert f"{b['name']}" in listed and b["exactness"] in listed
        for name, s in b["settings"].items():
            assert f"solver.{b['name']}.{name}" in listed
            assert s["type"] in ("number", "integer", "boolean", "choice") and s["help"]
            assert (s["choices"] is None) == (s["type"] != "choice")
            kind = {"number": float, "integer": int, "boolean": bool, "choice": str}[s["type"]]
            assert type(s["default"]) is kind
    bnb = next(b for b in infos if b["name"] == "bnb")["settings"]
    assert bnb["time_limit_ms"]["default"] == 500.0
    assert set(bnb["qp"]["choices"]) == {"dense", "sparse", "auto"} and bnb["qp"]["default"] == "auto"


def test_version_is_the_clis():
    assert cli("--version").stdout.split()[:2] == ["overtake", overtake.__version__]


def test_a_backend_object_keeps_its_settings(instances):
    enum = overtake.Backend("ENUM", max_switches=1)
    assert enum.name == "enum" and not enum.is_exact(instances[0])
    assert overtake.Backend("enum", max_switches=20).is_exact(instances[0])
    sol = enum.solve(instances[0])
    assert sol.status == overtake.solve(instances[0], "enum", max_switches=1).status
    # A warm start is a hint: the same answer from the previous plan.
    again = enum.solve(instances[0], warm_start=(sol.u, sol.lanes))
    assert again.objective == pytest.approx(sol.objective, abs=1e-9)


def test_threads_solving_at_once_give_the_sequential_answers(instances):
    sequential = [overtake.solve(inst).objective for inst in instances]
    results = [None] * len(instances)

    def work(part):
        backend = overtake.Backend("bnb")
        for i in range(part, len(instances), 2):
            results[i] = backend.solve(instances[i]).objective

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    np.testing.assert_array_equal(np.array(results), np.array(sequential))

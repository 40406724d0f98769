"""Why passes fail: each failed attempt of a run, classified on the problems it was dumped with.

A pass starts on the plan P of the pass problem at the decision t that pulls out; at t + Ts the
CAV, now in the oncoming lane, solves the committed problem C. Under the complete rule P shifted
by one period (the controller's warm start, u(2..H), u(H) repeated) completes the pass, so a pass
that fails had P's continuation broken by what C knows that the pass problem did not, or by the
controller choosing otherwise. The cause of each failed attempt (events.csv `passed` = 0, in the
measured window) is the first that holds of:

  missing          the two dumps are not there (dump every instance: --dump-every 1)
  plan_feasible    shifted P is still feasible for C: the return is C's choice (its objective),
                   or a later decision's
  hidden_own_lane  shifted P becomes feasible once C's own-lane vehicles that the pass problem did
                   not know are removed: a vehicle hidden ahead of the leader, seen from the
                   oncoming lane (cav.known_return_gap makes the pass return only into the known)
  new_oncoming     the same for oncoming vehicles first known at t + Ts
  sight            shifted P violates (C4) for the unseen oncoming vehicle: the sight shrank
                   (a cover lost) faster than the unseen vehicle approaches
  own_prediction   shifted P violates (C3) for an own-lane vehicle known at t: its prediction at
                   t was off (regression) by `violation_m` metres
  oncoming_prediction  the same for (C4) and a known oncoming vehicle
  other            anything else (a virtual obstacle of C; `vehicle` names it)

Usage: python3 -m overtake.failed_attempts RUN_DIR DUMP_DIR [--json OUT]
(RUN_DIR from `overtake simulate --dump-instances DUMP_DIR --dump-every 1`).
"""
import argparse
import collections
import csv
import json
import math
import os
import sys
import tomllib

from ._overtake import Instance, check, solve

CAUSES = ("missing", "plan_feasible", "hidden_own_lane", "new_oncoming", "sight", "own_prediction",
          "oncoming_prediction", "other")
UNSEEN_ID = "unseen_oncoming"  # control/candidate_problems.h kUnseenId
PASS_PROBLEMS = ("pass", "pass_nominal")  # control.pass_rule = complete | contingency
COMMITTED_PROBLEMS = ("committed", "committed_nominal", "committed_deadline")


def _real(vehicle):
    """A sensed vehicle, not a virtual obstacle (HDV and CAV ids, sim/demand.cc)."""
    return vehicle["id"].startswith(("hdv.", "cav."))


def _dump(dumps, time_s, cav, problems):
    for problem in problems:
        path = os.path.join(dumps, f"t{int(round(time_s * 1000)):08d}_{cav}_{problem}.json")
        if os.path.exists(path):
            with open(path) as f:
                return json.load(f)
    return None


def _feasible_without(problem, vehicles, u, lanes):
    """The check of (u, lanes) on `problem` with `vehicles` (dicts of it) taken out, and that problem."""
    kept = dict(problem, vehicles=[v for v in problem["vehicles"] if v not in vehicles])
    return check(Instance.from_dict(kept), u, lanes), kept


def _shifted(solution):
    u, lanes = list(solution.u), list(solution.lanes)
    return u[1:] + u[-1:], lanes[1:] + lanes[-1:]


def classify(pass_problem, committed, backend="bnb"):
    """The cause (CAUSES) of a failed pass started on `pass_problem` and followed by `committed`
    (overtake-miqp/1 dicts), with the vehicle and the violation in metres where there is one."""
    p = solve(Instance.from_dict(pass_problem), backend)
    if not p.has_plan:
        return {"cause": "other", "vehicle": "", "violation_m": math.nan}
    u, lanes = _shifted(p)
    report = check(Instance.from_dict(committed), u, lanes)
    if report.feasible:
        return {"cause": "plan_feasible", "vehicle": "", "violation_m": 0.0}
    known = {v["id"] for v in pass_problem["vehicles"] if _real(v)}
    new = [v for v in committed["vehicles"] if _real(v) and v["id"] not in known]
    for lane, cause in ((0, "hidden_own_lane"), (1, "new_oncoming")):
        appeared = [v for v in new if v["lane"] == lane]
        if not appeared:
            continue
        if _feasible_without(committed, appeared, u, lanes)[0].feasible:
            return {"cause": cause, "vehicle": " ".join(v["id"] for v in appeared),
                    "violation_m": report.worst_violation}
    left, without_new = _feasible_without(committed, new, u, lanes)
    if left.feasible:  # only the new vehicles of both lanes together break it
        return {"cause": "hidden_own_lane" if any(v["lane"] == 0 for v in new) else "new_oncoming",
                "vehicle": " ".join(v["id"] for v in new), "violation_m": report.worst_violation}
    vehicle = without_new["vehicles"][left.vehicle]
    if vehicle["id"] == UNSEEN_ID:
        cause = "sight"
    elif _real(vehicle):
        cause = "own_prediction" if left.constraint == "C3" else "oncoming_prediction"
    else:
        cause = "other"
    return {"cause": cause, "vehicle": vehicle["id"], "violation_m": left.worst_violation}


def failed_attempts(run_dir, dumps, backend="bnb"):
    """Every failed attempt of the measured window of `run_dir`, with its cause (classify)."""
    with open(os.path.join(run_dir, "config.toml"), "rb") as f:
        period = tomllib.load(f)["control"]["period"]
    with open(os.path.join(run_dir, "events.csv")) as f:
        events = [e for e in csv.DictReader(f) if e["passed"] == "0" and e["measured"] == "1"]
    rows = []
    for e in events:
        row = {"cav": e["cav"], "start_s": float(e["start_s"]), "duration_s": float(e["duration_s"]),
               "outcome": e["outcome"]}
        # The decision that pulled out: the last period time at or before the lane change.
        decision = math.floor(row["start_s"] / period + 1e-9) * period
        p = _dump(dumps, decision, e["cav"], PASS_PROBLEMS)
        c = _dump(dumps, decision + period, e["cav"], COMMITTED_PROBLEMS)
        if p is None or c is None:
            rows.append(dict(row, cause="missing", vehicle="", violation_m=math.nan))
        else:
            rows.append(dict(row, **classify(p, c, backend=backend)))
    return rows


def summary(rows):
    """Counts per cause, in CAUSES order."""
    counts = collections.Counter(r["cause"] for r in rows)
    return {c: counts[c] for c in CAUSES}


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m overtake.failed_attempts",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("run_dir")
    parser.add_argument("dumps")
    parser.add_argument("--json", help="write the attempts and the counts to this file")
    args = parser.parse_args(argv)
    for path, what in ((os.path.join(args.run_dir, "events.csv"), "a run folder (events.csv)"),
                       (args.dumps, "a folder of dumped instances")):
        if not os.path.exists(path):
            sys.exit(f"failed_attempts: {path}: not found; expected {what}")
    rows = failed_attempts(args.run_dir, args.dumps)
    counts = summary(rows)
    for r in rows:
        violation = "" if math.isnan(r["violation_m"]) else f"{r['violation_m']:.2f} m"
        print(f"{r['cav']:>12} {r['start_s']:8.1f} s {r['duration_s']:5.1f} s  {r['cause']:<20} {r['vehicle']} {violation}")
    print(f"{len(rows)} failed attempts: " + ", ".join(f"{c} {n}" for c, n in counts.items() if n))
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"attempts": rows, "counts": counts}, f, indent=1)


if __name__ == "__main__":
    main()

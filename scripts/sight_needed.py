#!/usr/bin/env python3
"""The sight a pass needs, measured on dumped pass problems (README, "Why no pass").

usage: sight_needed.py OVERTAKE_BINARY DUMP_DIR [--sample N] [--after S] [--seed K] [--json OUT]

DUMP_DIR holds the instances of one run (`overtake simulate --dump-instances DUMP_DIR`). Of its
pass problems (`*_pass.json`) after S seconds (default 300, the warm-up), those of CAVs directly
behind a slower own-lane vehicle (the nearest own-lane vehicle ahead within 60 m, slower than
v_max - 1 m/s) are sampled (N, default 200). Each is solved as dumped; an infeasible one is solved
again without its unseen oncoming body (`unseen_oncoming`): if that is infeasible too, known
traffic blocks the pass. Otherwise the body is replaced by the plain unseen vehicle of the
complete-the-pass model (its near end S ahead at step 0, approaching at v_max, its head-on
extension kept) and S found by bisection to 5 m: the smallest S at which the pass becomes
feasible is the sight that pass needs against an unseen vehicle at the speed limit (the
cooperative model, in which an unseen vehicle within V2V range is an HDV, needs less). One
`overtake solve` call per bisection round.
"""
import argparse, glob, json, os, random, subprocess, sys, tempfile

WALL = 10000.0  # control/virtual_obstacles.h kWallLength


def leader_gap(d):
    ego = d["ego"]
    ahead = [v for v in d["vehicles"] if v["lane"] == 0 and v["length"] < WALL and v["s"][0] > ego["s"]]
    if not ahead:
        return None
    lead = min(ahead, key=lambda v: v["s"][0])
    slower = lead["v"][0] < d["limits"]["v_max"] - 1.0
    return lead["s"][0] - lead["length"] - ego["s"] if slower else None


def unseen_of(d):
    for v in d["vehicles"]:
        if v["id"] == "unseen_oncoming":
            return v
    return None


def near_end(d, v):
    """Distance from the ego's front to the body's near end at step 0, less its head-on extension."""
    return v["s"][0] - WALL - d["ego"]["s"]


def solve_all(binary, instances, workdir):
    paths = []
    for i, d in enumerate(instances):
        p = os.path.join(workdir, f"i{i:05d}.json")
        with open(p, "w") as f:
            json.dump(d, f)
        paths.append(p)
    if not paths:
        return []
    out = subprocess.run([binary, "solve", *paths], capture_output=True, text=True)
    lines = [l for l in out.stdout.splitlines() if l.strip()]
    if len(lines) != len(paths):
        sys.exit(f"sight_needed: {binary} solve gave {len(lines)} results for {len(paths)} instances: {out.stderr}")
    return [json.loads(l)["status"] in ("optimal", "feasible") for l in lines]


def shifted(d, v_index, distance):
    """`d` with its unseen body at `distance`, approaching at v_max (AddUnseenOncoming's single-speed body)."""
    e = json.loads(json.dumps(d))
    v = e["vehicles"][v_index]
    speed = d["limits"]["v_max"]
    v["s"] = [d["ego"]["s"] + distance + WALL - speed * d["dt"] * j for j in range(d["horizon"] + 1)]
    v["v"] = [speed] * (d["horizon"] + 1)
    return e


def quantiles(xs):
    xs = sorted(xs)
    return {f"p{int(q * 100)}": xs[min(len(xs) - 1, int(q * len(xs)))] for q in (0.1, 0.25, 0.5, 0.75, 0.9)} if xs else {}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("binary")
    ap.add_argument("dump_dir")
    ap.add_argument("--sample", type=int, default=200)
    ap.add_argument("--after", type=float, default=300.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--json")
    a = ap.parse_args()
    files = sorted(glob.glob(os.path.join(a.dump_dir, "*_pass.json")))
    if not files:
        sys.exit(f"sight_needed: {a.dump_dir}: no pass problems (*_pass.json); dump a run with --dump-instances")
    behind = []
    for f in files:
        t = int(os.path.basename(f)[1:8]) / 10
        if t < a.after:
            continue
        with open(f) as fh:
            d = json.load(fh)
        g = leader_gap(d)
        if g is not None and g <= 60.0:
            behind.append(d)
    random.seed(a.seed)
    sample = random.sample(behind, min(a.sample, len(behind)))
    with tempfile.TemporaryDirectory() as work:
        feasible = solve_all(a.binary, sample, work)
        blocked = [d for d, ok in zip(sample, feasible) if not ok]
        has_unseen = [d for d in blocked if unseen_of(d) is not None]
        free = solve_all(a.binary, [dict(d, vehicles=[v for v in d["vehicles"] if v["id"] != "unseen_oncoming"])
                                    for d in has_unseen], work)
        by_sight = [d for d, ok in zip(has_unseen, free) if ok]
        idx = [d["vehicles"].index(unseen_of(d)) for d in by_sight]
        sight = [near_end(d, unseen_of(d)) for d in by_sight]
        lo, hi = [0.0] * len(by_sight), [2000.0] * len(by_sight)
        reach = solve_all(a.binary, [shifted(d, i, h) for d, i, h in zip(by_sight, idx, hi)], work)
        live = [k for k, ok in enumerate(reach) if ok]
        while live and max(hi[k] - lo[k] for k in live) > 5.0:
            mids = [(lo[k] + hi[k]) / 2 for k in live]
            ok = solve_all(a.binary, [shifted(by_sight[k], idx[k], m) for k, m in zip(live, mids)], work)
            for k, m, good in zip(live, mids, ok):
                if good:
                    hi[k] = m
                else:
                    lo[k] = m
        needed = [hi[k] for k in live]
    result = {
        "pass_problems": len(files), "behind_slower_leader": len(behind), "sample": len(sample),
        "feasible_as_dumped": sum(feasible), "blocked_by_known_traffic": len(blocked) - len(by_sight),
        "blocked_by_sight": len(by_sight), "needed_beyond_2000m": len(by_sight) - len(live),
        "sight_of_blocked_m": quantiles(sight), "sight_needed_m": quantiles(needed),
        "missing_m": quantiles([n - s for n, s in zip(needed, [sight[k] for k in live])]),
    }
    print(json.dumps(result, indent=1))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()

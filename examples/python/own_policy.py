"""A controller written in Python, closing the loop through the solver on a dumped instance.

    PYTHONPATH=build/python python3 examples/python/own_policy.py \
        [--instance data/sim-instances/h20/<file>.json] [--periods 40] [--out out/python/own_policy.png]

The scene is an instance that `overtake simulate --dump-instances` wrote. The world is simple: the
other vehicles drive along their predictions (beyond the horizon at their last speed), the ego
follows its commands, s(j) = s(j-1) + Ts (u(j-1) + u(j)) / 2. Every period the policy

  1. solves the scene's MI-MPC with bnb, warm-started with its previous plan shifted by a step;
  2. in its own lane, starts a pass only on a plan that is back in the own lane by the end of the
     horizon (a rule of this policy, not of the solver); otherwise it closes the oncoming lane with
     a virtual oncoming vehicle too long to pass beside and solves again (the stay problem); in
     the oncoming lane it follows the solver's plan;
  3. has the plan refereed by overtake.check, applies u(1) and D(1), and moves the world on.

When no plan is found, it brakes in the lane it is in. Prints one line per period, a summary, and draws a
space-time plot of the ego and the vehicles."""
import argparse
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import overtake  # noqa: E402
from example_support import save_figure  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEFAULT_INSTANCE = os.path.join(ROOT, "data", "sim-instances", "h20", "cooperative-t0002760_cav.ab.5.json")
CLOSED_LANE_LENGTH = 1e5  # m: longer than any distance the ego covers in a horizon


def with_vehicles(inst, ego, s, v, lanes, lengths):
    """The instance `inst` with another ego state and vehicle arrays (rows of s and v: H+1 values)."""
    vehicles = [dict(lane=int(lane), length=float(length), s=sp, v=vp) for sp, vp, lane, length in zip(s, v, lanes, lengths)]
    return overtake.Instance(ego=ego, vehicles=vehicles, horizon=inst.horizon, dt=inst.dt, limits=inst.limits,
                             weights=inst.weights, margins=inst.margins)


def stay_problem(inst):
    """The scene with the oncoming lane closed: a standing oncoming vehicle at the ego's position,
    CLOSED_LANE_LENGTH long, so that (C4) holds for no position the ego can reach."""
    h = inst.horizon
    s = np.vstack([inst.vehicle_s, np.full((1, h + 1), inst.ego["s"])])
    v = np.vstack([inst.vehicle_v, np.zeros((1, h + 1))])
    return with_vehicles(inst, inst.ego, s, v, np.append(inst.vehicle_lanes, 1),
                         np.append(inst.vehicle_lengths, CLOSED_LANE_LENGTH))


def shifted(inst, u1, lane1):
    """The next period's scene: the ego after one step of its command, the vehicles one step along
    their predictions, extended at their last speed (the last step's displacement)."""
    s, v = inst.vehicle_s, inst.vehicle_v
    step = s[:, -1:] - s[:, -2:-1]
    next_s = np.hstack([s[:, 1:], s[:, -1:] + step])
    next_v = np.hstack([v[:, 1:], v[:, -1:]])
    ego = dict(inst.ego, s=float(overtake.ego_positions(inst, np.full(inst.horizon, u1))[1]), v=float(u1),
               lane=int(lane1))
    return with_vehicles(inst, ego, next_s, next_v, inst.vehicle_lanes, inst.vehicle_lengths)


def braking_plan(inst):
    """The current lane, slowing at the deceleration limit to a stop."""
    u, speed = [], inst.ego["v"]
    for _ in range(inst.horizon):
        speed = max(0.0, speed + inst.limits["a_min"] * inst.dt)
        u.append(speed)
    return np.array(u), np.full(inst.horizon, inst.ego["lane"], dtype=int)


class CompletePassPolicy:
    """The policy: from the own lane, the solver's plan if it completes its pass within the
    horizon, else the best plan that stays; in the oncoming lane, the solver's plan."""

    def __init__(self, backend="bnb"):
        self.solver = overtake.Backend(backend)
        self.previous = None  # the plan applied last period, (u, lanes)

    def decide(self, inst):
        hint = None
        if self.previous is not None:
            u, lanes = self.previous
            hint = (np.append(u[1:], u[-1]), np.append(lanes[1:], lanes[-1]))
        sol = self.solver.solve(inst, warm_start=hint)
        kind = "mpc"
        if inst.ego["lane"] == 0 and sol.has_plan and sol.lanes[-1] == 1:
            sol, kind = self.solver.solve(stay_problem(inst)), "stay"
        if sol.has_plan:
            u, lanes = sol.u, sol.lanes
        else:
            (u, lanes), kind = braking_plan(inst), "brake"
        self.previous = (u, lanes)
        return u, lanes, kind, sol


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instance", default=DEFAULT_INSTANCE, help="a dumped overtake-miqp/1 file")
    parser.add_argument("--periods", type=int, default=40)
    parser.add_argument("--out", default="out/python/own_policy.png")
    args = parser.parse_args()

    inst = overtake.Instance.from_file(args.instance)
    policy = CompletePassPolicy()
    history, checked, kinds = [], 0, {}
    print(f"{'t s':>6}{'s m':>10}{'v m/s':>8}{'lane':>6}{'plan':>7}{'status':>12}{'ms':>8}")
    for k in range(args.periods):
        u, lanes, kind, sol = policy.decide(inst)
        report = overtake.check(inst, u, lanes)  # the referee: every plan that is applied
        checked += bool(report)
        kinds[kind] = kinds.get(kind, 0) + 1
        history.append((k * inst.dt, inst.ego["s"], inst.ego["lane"], inst.vehicle_s[:, 0].copy(), inst.vehicle_lanes))
        print(f"{k * inst.dt:>6.1f}{inst.ego['s']:>10.1f}{inst.ego['v']:>8.2f}{inst.ego['lane']:>6}{kind:>7}"
              f"{sol.status:>12}{sol.solve_time_ms:>8.2f}" + ("" if report else f"  check: {report.message}"))
        inst = shifted(inst, u[0], lanes[0])

    (_, s_first, _, first, lanes), (_, s_last, _, last, _) = history[0], history[-1]
    ahead = (lanes == 0) & (first > s_first)  # own-lane vehicles ahead of the ego at the start
    print(f"{args.periods} periods: {', '.join(f'{n} {k}' for k, n in sorted(kinds.items()))}; "
          f"{checked} of {args.periods} applied plans passed the (C1)-(C4) check; "
          f"passed {int(np.sum(last[ahead] < s_last))} of the {int(ahead.sum())} own-lane vehicles ahead at the start")

    fig, ax = plt.subplots(figsize=(7, 4))
    t = np.array([h[0] for h in history])
    positions = np.array([h[3] for h in history])
    for p in range(positions.shape[1]):
        ax.plot(t, positions[:, p], color="grey" if history[0][4][p] == 0 else "tab:blue", linewidth=1)
    ego_s = np.array([h[1] for h in history])
    ego_lane = np.array([h[2] for h in history])
    ax.scatter(t, ego_s, c=np.where(ego_lane == 1, "tab:green", "tab:red"), s=12, zorder=3)
    ax.set_ylim(ego_s.min() - 150.0, ego_s.max() + 150.0)  # the ego's stretch, not the road end
    ax.set_xlabel("time (s)")
    ax.set_ylabel("position on the ego's axis (m)")
    ax.set_title("ego (red: own lane, green: oncoming), own-lane vehicles grey, oncoming blue", fontsize=9)
    save_figure(fig, args.out)


if __name__ == "__main__":
    main()

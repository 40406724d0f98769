"""A flow sweep at a few points and the paper's success-ratio figure, drawn from load_sweep.

    PYTHONPATH=build/python python3 examples/python/flow_sweep.py \
        [--flows 2 6 10] [--modes single cooperative global] [--seeds 1 2] [--duration 900] \
        [--out out/python/flow-sweep] [--figure out/python/success_ratio.png]

Runs `overtake sweep` on experiments/configs/paper.toml over traffic.flow x cav.mode x sim.seed
(resumable: a rerun runs only the points without results), then plots the success ratio over
flow per mode, pooled over seeds with its 95% Wilson interval (the aggregate's
success_ratio_mean, _lo, _hi). The figure goes beside the sweep folder, not into it: a sweep
folder holds only what `overtake sweep` writes, or a rerun refuses it."""
import argparse
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import overtake  # noqa: E402
from example_support import save_figure  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--flows", nargs="+", type=float, default=[2, 6, 10], help="veh/min per direction")
    parser.add_argument("--modes", nargs="+", default=["single", "cooperative", "global"])
    parser.add_argument("--seeds", nargs="+", type=int, default=[1, 2])
    parser.add_argument("--duration", type=float, default=900.0, help="simulated s per run")
    parser.add_argument("--warmup", type=float, default=300.0, help="s before measuring")
    parser.add_argument("--jobs", type=int, default=os.cpu_count())
    parser.add_argument("--out", default="out/python/flow-sweep", help="the sweep folder")
    parser.add_argument("--figure", default="out/python/success_ratio.png")
    args = parser.parse_args()

    sweep = overtake.sweep(base=os.path.join(ROOT, "experiments", "configs", "paper.toml"),
                           grid={"traffic.flow": args.flows, "cav.mode": args.modes, "sim.seed": args.seeds},
                           set={"sim.duration": args.duration, "sim.warmup": args.warmup},
                           out=args.out, jobs=args.jobs)
    agg = sweep.aggregate
    print(agg[["flow", "mode", "runs", "attempts_mean", "success_ratio_mean", "success_ratio_lo",
               "success_ratio_hi"]].to_string(index=False))

    fig, ax = plt.subplots(figsize=(6, 4))
    for mode, rows in agg.groupby("mode", observed=True):
        rows = rows.sort_values("flow")
        attempted = rows["success_ratio_mean"].notna().any()  # a ratio needs attempts
        line, = ax.plot(rows["flow"], rows["success_ratio_mean"], marker="o",
                        label=mode if attempted else f"{mode} (no attempts)")
        ax.fill_between(rows["flow"], rows["success_ratio_lo"], rows["success_ratio_hi"], color=line.get_color(),
                        alpha=0.2)
    ax.set_xlabel("traffic flow (veh/min per direction)")
    ax.set_ylabel("success ratio (95% Wilson interval)")
    ax.set_ylim(0, 1.05)
    ax.legend(title="mode")
    save_figure(fig, args.figure)


if __name__ == "__main__":
    main()

"""Solve a data set with two backends and plot their solve-time distributions.

    PYTHONPATH=build/python python3 examples/python/backend_times.py \
        [--instances 'data/instances/*.json'] [--backends bnb nlopt-round] [--out out/python/backend_times.png]

Prints a table per backend (statuses, median, p99 and max solve time, largest gap to the first
backend's objective) and draws the empirical distribution of solve times (log scale) with the
500 ms control budget."""
import argparse
import glob

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import overtake  # noqa: E402
from example_support import save_figure  # noqa: E402


def solve_all(instances, backend):
    solver = overtake.Backend(backend)
    return [solver.solve(inst) for inst in instances]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", default="data/instances/*.json", help="glob of overtake-miqp/1 files")
    parser.add_argument("--backends", nargs=2, default=["bnb", "nlopt-round"])
    parser.add_argument("--out", default="out/python/backend_times.png")
    args = parser.parse_args()
    paths = sorted(glob.glob(args.instances))
    if not paths:
        parser.error(f"--instances {args.instances}: no file matches")
    instances = [overtake.Instance.from_file(p) for p in paths]
    results = {b: solve_all(instances, b) for b in args.backends}

    reference = results[args.backends[0]]
    print(f"{len(instances)} instances from {args.instances}")
    print(f"{'backend':<14}{'statuses':<44}{'median ms':>10}{'p99 ms':>10}{'max ms':>10}{'max gap':>10}")
    for backend, sols in results.items():
        times = np.array([s.solve_time_ms for s in sols])
        statuses = {}
        for s in sols:
            statuses[s.status] = statuses.get(s.status, 0) + 1
        gaps = [s.objective - r.objective for s, r in zip(sols, reference) if s.has_plan and r.has_plan]
        text = ", ".join(f"{k} {v}" for k, v in sorted(statuses.items()))
        print(f"{backend:<14}{text:<44}{np.median(times):>10.3f}{np.percentile(times, 99):>10.3f}"
              f"{times.max():>10.3f}{max(gaps, default=0.0):>10.4f}")

    fig, ax = plt.subplots(figsize=(7, 4))
    for backend, sols in results.items():
        times = np.sort([s.solve_time_ms for s in sols])
        ax.step(times, np.arange(1, len(times) + 1) / len(times), where="post", label=backend)
    ax.axvline(500.0, color="grey", linestyle="--", label="control budget 500 ms")
    ax.set_xscale("log")
    ax.set_xlabel("solve time (ms)")
    ax.set_ylabel("fraction of instances solved")
    ax.legend(loc="lower right")
    save_figure(fig, args.out)


if __name__ == "__main__":
    main()

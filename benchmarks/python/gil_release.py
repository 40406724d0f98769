"""Does overtake.solve release the GIL? One thread solving a batch of instances against two
threads solving a batch each at once, as the ratio of wall times

    r = T(2 threads, 2 batches) / T(1 thread, 1 batch):

r = 1 when the two solves run in parallel (GIL released, two idle cores), r = 2 when they run one
after the other (GIL held). Each batch is every instance of data/instances solved by bnb, as
often as `--repeat` says; each time is the median of `--rounds` rounds. Run by `make bench`
(BENCH_SUITES=python); prints the load average, since other work on the cores raises r.

    PYTHONPATH=build/python python3 benchmarks/python/gil_release.py [--repeat 5] [--rounds 5]
"""
import argparse
import glob
import os
import statistics
import threading
import time

import overtake


def batch(instances, repeat):
    backend = overtake.Backend("bnb")
    for _ in range(repeat):
        for inst in instances:
            backend.solve(inst)


def timed(threads, instances, repeat):
    workers = [threading.Thread(target=batch, args=(instances, repeat)) for _ in range(threads)]
    start = time.perf_counter()
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", default="data/instances/*.json")
    parser.add_argument("--repeat", type=int, default=5, help="times each batch solves every instance")
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    instances = [overtake.Instance.from_file(p) for p in sorted(glob.glob(args.instances))]
    timed(1, instances, 1)  # warm-up: page in the code, fill the caches
    one, two = [], []
    for _ in range(args.rounds):
        one.append(timed(1, instances, args.repeat))
        two.append(timed(2, instances, args.repeat))
    t1, t2 = statistics.median(one), statistics.median(two)
    print(f"{len(instances)} instances x {args.repeat} per batch, bnb, median of {args.rounds} rounds, "
          f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    print(f"{'threads':>8}{'batches':>9}{'wall s':>10}")
    print(f"{1:>8}{1:>9}{t1:>10.3f}")
    print(f"{2:>8}{2:>9}{t2:>10.3f}")
    print(f"ratio T2/T1 = {t2 / t1:.2f}  (1: solves in parallel, GIL released; 2: serialized)")


if __name__ == "__main__":
    main()

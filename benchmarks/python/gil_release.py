"""Does overtake.solve release the GIL? One thread solving a batch of instances against two
threads solving a batch each at once, as the ratio of wall times

    r = T(2 threads, 2 batches) / T(1 thread, 1 batch):

r = 1 when the two solves run in parallel (GIL released, two idle cores), r = 2 when they run one
after the other (GIL held) or when the machine has no second core to spare. Each batch is every instance of data/instances solved by `--backend`
(bnb), as often as `--repeat` says; each time is the median of `--rounds` rounds. The same harness on a
pure-Python loop of about the same length, which holds the GIL, is the reference for r = 2.

Since a loaded machine hides r = 1, a second measure does not need a free core: the rate at
which a pure-Python thread counts while the main thread solves, over its rate alone,

    p = rate(during solves) / rate(alone):

p = 0 when solving holds the GIL (the counter cannot run), p > 0 when it does not (about 1 with a
free core, about 1/2 when the two threads share one). Run by `make bench`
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


def batch(instances, repeat, backend_name):
    backend = overtake.Backend(backend_name)
    for _ in range(repeat):
        for inst in instances:
            backend.solve(inst)


def python_batch(iterations):
    """CPU work that holds the GIL throughout."""
    total = 0
    for i in range(iterations):
        total += i * i
    return total


def timed(threads, work, *args):
    """Wall time of `threads` threads each running work(*args)."""
    return timed_cpu(threads, work, *args)[0]


def timed_cpu(threads, work, *args):
    """(wall time, the process's CPU time over it) of `threads` threads each running work(*args)."""
    workers = [threading.Thread(target=work, args=args) for _ in range(threads)]
    start, cpu = time.perf_counter(), time.process_time()
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    return time.perf_counter() - start, time.process_time() - cpu


def progress_during(work, seconds=1.0):
    """p: a counting thread's rate while the main thread calls work() repeatedly, over its rate alone."""
    count, stop = [0], [False]

    def spin():
        while not stop[0]:
            count[0] += 1

    spinner = threading.Thread(target=spin)
    spinner.start()
    time.sleep(0.1)
    start, c0 = time.perf_counter(), count[0]
    while time.perf_counter() - start < seconds:
        work()
    during, c1 = time.perf_counter() - start, count[0]
    time.sleep(during)
    alone, c2 = during, count[0]
    stop[0] = True
    spinner.join()
    return ((c1 - c0) / during) / ((c2 - c1) / alone)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", default="data/instances/*.json")
    parser.add_argument("--repeat", type=int, default=5, help="times each batch solves every instance")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--backend", default="bnb")
    args = parser.parse_args()
    instances = [overtake.Instance.from_file(p) for p in sorted(glob.glob(args.instances))]
    timed(1, batch, instances, 1, args.backend)  # warm-up: page in the code, fill the caches
    # The reference loop's length: about one solve batch.
    probe = 200_000
    iterations = int(probe * timed(1, batch, instances, args.repeat, args.backend) / timed(1, python_batch, probe))
    rows = []
    for name, work, work_args in ((f"overtake.solve ({args.backend})", batch, (instances, args.repeat, args.backend)),
                                  ("pure-Python loop", python_batch, (iterations,))):
        one, two, overlap = [], [], []
        for _ in range(args.rounds):
            one.append(timed(1, work, *work_args))
            wall, cpu = timed_cpu(2, work, *work_args)
            two.append(wall)
            overlap.append(cpu / wall)
        rows.append((name, statistics.median(one), statistics.median(two), statistics.median(overlap)))
    print(f"{len(instances)} instances x {args.repeat} per batch, median of {args.rounds} rounds, "
          f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    print(f"{'work':<22}{'T1 s (1 thread)':>17}{'T2 s (2 threads)':>18}{'T2/T1':>7}{'CPU/wall (2 threads)':>22}")
    for name, t1, t2, parallel in rows:
        print(f"{name:<22}{t1:>17.3f}{t2:>18.3f}{t2 / t1:>7.2f}{parallel:>22.2f}")
    print("T2/T1 = 1 and CPU/wall = 2: the two threads ran in parallel (GIL released); T2/T1 = 2 and "
          "CPU/wall = 1: one after the other (GIL held), or no second core free (see the reference row).")
    backend = overtake.Backend(args.backend)
    p = progress_during(lambda: [backend.solve(inst) for inst in instances])
    # Reference for p = 0: a C++ call that keeps the GIL for long (reading an instance with H =
    # 10000 and 40 vehicles, ~0.1 s; between calls the counter gets the GIL for Python's 5 ms
    # switch interval, so p is about 5 ms / the call's time).
    n = 10000
    text = overtake.Instance(ego=dict(s=0.0, v=10.0, lane=0, length=5.0), horizon=n,
                             vehicles=[dict(lane=0, length=5.0, s=[50.0 + k for k in range(n + 1)], v=[10.0] * (n + 1))] * 40
                             ).to_json()
    held = progress_during(lambda: overtake.Instance.from_json(text))
    print("a Python thread's progress while the main thread is in C++, over its progress alone (p = 0: the "
          "call holds the GIL; about 1 with a free core, 1/2 on a shared one):")
    for name, value in ((f"overtake.solve ({args.backend})", p), ("Instance.from_json (keeps the GIL)", held)):
        print(f"  {name:<38}{value:>6.2f}")


if __name__ == "__main__":
    main()

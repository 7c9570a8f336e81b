"""poisson_lab's optimization="lloyd" against scipy's, side by side: fill_space() of
PoissonDisk(d, radius=r, optimization="lloyd") in 2D and 3D, the median seconds of a few
seeds, and the closest pair of each set over r (scipy's Lloyd promises no spacing).

    python crates/python/bench_lloyd.py [--reps N]

Prints a markdown table.
"""

import argparse
import statistics
import time

from scipy.spatial import distance
from scipy.stats.qmc import PoissonDisk as Scipy

from poisson_lab.qmc import PoissonDisk as Ours


def run(engine_class, d, radius, reps):
    times, closest, count = [], [], 0
    for rep in range(reps):
        e = engine_class(d, radius=radius, rng=rep, optimization="lloyd")
        t = time.perf_counter()
        sample = e.fill_space()
        times.append(time.perf_counter() - t)
        count = len(sample)
        closest.append(distance.pdist(sample).min() / radius)
    return count, statistics.median(times), min(closest)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=3)
    args = ap.parse_args()
    print("| d | r | poisson_lab samples | s | closest / r | scipy samples | s | closest / r "
          "| speed-up |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for d, r in [(2, 0.01), (2, 0.005), (3, 0.05)]:
        n1, t1, c1 = run(Ours, d, r, args.reps)
        n2, t2, c2 = run(Scipy, d, r, args.reps)
        print(f"| {d} | {r} | {n1} | {t1:.2f} | {c1:.3f} | {n2} | {t2:.2f} | {c2:.3f} "
              f"| {t2 / t1:.1f}x |")


if __name__ == "__main__":
    main()

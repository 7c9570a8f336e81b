"""poisson_lab against scipy.stats.qmc.PoissonDisk, one run: fill_space() per sample in 2D
(r = 0.01), 3D (r = 0.05) and 5D (r = 0.25), the median of a few repetitions each.

    python crates/python/bench.py [--reps N]

Prints a markdown table: samples, seconds and samples per second for each, and the ratio.
"""

import argparse
import statistics
import time

import numpy as np

from poisson_lab.qmc import PoissonDisk as Ours

try:
    from scipy.stats.qmc import PoissonDisk as Scipy
except ImportError:  # pragma: no cover - the benchmark needs scipy
    raise SystemExit("the benchmark compares against scipy: pip install scipy")


def timed(engine_class, d, radius, reps):
    times, count = [], 0
    for rep in range(reps):
        e = engine_class(d, radius=radius, rng=rep)
        t = time.perf_counter()
        count = len(e.fill_space())
        times.append(time.perf_counter() - t)
    return count, statistics.median(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=3)
    args = ap.parse_args()
    print("| d | r | poisson_lab samples | s | samples/s | scipy samples | s | samples/s "
          "| per-sample speed-up |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for d, r in [(2, 0.01), (3, 0.05), (5, 0.25)]:
        n1, t1 = timed(Ours, d, r, args.reps)
        n2, t2 = timed(Scipy, d, r, max(1, args.reps))
        s1, s2 = n1 / t1, n2 / t2
        print(f"| {d} | {r} | {n1} | {t1:.4f} | {s1:.3e} | {n2} | {t2:.3f} | {s2:.3e} "
              f"| {s1 / s2:.0f}x |")


if __name__ == "__main__":
    np.seterr(all="ignore")
    main()

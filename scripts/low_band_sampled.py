"""The low band of a large set on the unit torus (any dimension d), estimated: the
periodogram |sum exp(2 pi i k.p)|^2 / N (white noise 1) at M integer wave vectors drawn
uniformly (seeded) from 0 < |k| < 0.4 N^(1/d), their mean and its standard error. At N = 10^6
in 2D the band holds about 500,000 vectors, too many to sum over every point; M of them
estimate its mean.

    python scripts/low_band_sampled.py SET.npy [--samples M] [--seed S]
"""

import argparse

import numpy as np


def drawn_vectors(n, dim, samples, seed):
    """`samples` integer wave vectors drawn uniformly (seeded) from 0 < |k| < 0.4 n^(1/dim),
    and that bound."""
    top = 0.4 * n ** (1.0 / dim)
    m = int(np.ceil(top))
    rng = np.random.default_rng(seed)
    ks = []
    while len(ks) < samples:
        k = rng.integers(-m, m + 1, size=dim)
        if 0 < k @ k < top * top:
            ks.append(k)
    return np.array(ks, float), top


def power_at(p, ks):
    """The periodogram |sum exp(2 pi i k.p)|^2 / N of the points `p` at each vector of `ks`."""
    n = len(p)
    power = []
    for chunk in np.array_split(ks, max(1, len(ks) // 16)):
        phase = 2 * np.pi * (p @ chunk.T)
        power.extend((np.cos(phase).sum(0) ** 2 + np.sin(phase).sum(0) ** 2) / n)
    return np.array(power)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file")
    ap.add_argument("--samples", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    p = np.load(args.file)
    n, dim = p.shape
    ks, top = drawn_vectors(n, dim, args.samples, args.seed)
    power = power_at(p, ks)
    print(f"N = {n}: low band {power.mean():.4e} +/- {power.std() / np.sqrt(len(power)):.1e} "
          f"({len(power)} wave vectors of 0 < |k| < {top:.1f})")

if __name__ == "__main__":
    main()

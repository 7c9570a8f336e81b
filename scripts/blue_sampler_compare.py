"""poisson-lab's Gaussian blue noise against blue-sampler's recursive GBN (method="rgbn"),
side by side on the 2D unit torus: seconds, the low band (the periodogram's mean over
0 < |k| < 0.4 sqrt(N), white noise 1: every wave vector up to N = 16,384, 2,000 drawn at
random above) and the closest pair over the hexagonal spacing (rho).

Run it in a venv with blue-sampler (Python 3.12: `python3.12 -m venv V; V/bin/pip install
blue-sampler`), from the repository root, after `cargo build --release -p poisson-lab`:

    V/bin/python scripts/blue_sampler_compare.py [--sizes 4096,131072,1000000] [--reps 3]

Ours: `generate --count N --periodic --algorithm gbn --iterations 30` (Bridson's set
relaxed, every core), and with `--keep-radius R` at 0.75 of the hexagonal spacing. Prints a
markdown table.
"""

import argparse
import os
import statistics
import subprocess
import tempfile
import time

import numpy as np

# The sampled band of scripts/low_band_sampled.py (this script's folder is on the path).
from low_band_sampled import drawn_vectors, power_at

BIN = os.path.join("target", "release", "poisson-lab")


def low_band(p, samples=2000, seed=1):
    n = len(p)
    if n > 16384:
        return float(power_at(p, drawn_vectors(n, 2, samples, seed)[0]).mean())
    top = 0.4 * np.sqrt(n)
    m = int(np.ceil(top))
    ks = np.array([(x, y) for x in range(-m, m + 1) for y in range(-m, m + 1)
                   if 0 < x * x + y * y < top * top], float)
    return float(power_at(p, ks).mean())


def hex_spacing(n):
    return np.sqrt(2.0 / (np.sqrt(3.0) * n))


def closest(path):
    out = subprocess.run([BIN, "stats", path, "--radius", "1e-12", "--periodic"],
                         check=True, capture_output=True, text=True).stdout
    line = next(l for l in out.splitlines() if l.startswith("min_distance:"))
    return float(line.split(":")[1])


def ours(n, keep, reps, tmp):
    path = os.path.join(tmp, f"ours-{n}-{keep}.npy")
    args = [BIN, "generate", "--count", str(n), "--periodic", "--seed", "1", "--algorithm",
            "gbn", "--iterations", "30", "--out", path]
    if keep:
        args[-2:-2] = ["--keep-radius", repr(float(0.75 * hex_spacing(n)))]
    times = []
    for _ in range(reps):
        t = time.perf_counter()
        subprocess.run(args, check=True, capture_output=True)
        times.append(time.perf_counter() - t)
    return np.load(path), path, statistics.median(times)


def theirs(n, reps, tmp):
    from blue_sampler import sample_points
    times = []
    for _ in range(reps):
        t = time.perf_counter()
        p = np.asarray(sample_points(n, 2, method="rgbn"), dtype=np.float64)
        times.append(time.perf_counter() - t)
    path = os.path.join(tmp, f"theirs-{n}.npy")
    np.save(path, np.mod(p, 1.0))
    return np.load(path), path, statistics.median(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="4096,131072,1000000")
    ap.add_argument("--reps", type=int, default=3)
    args = ap.parse_args()
    print("| N | sampler | s | low band | rho (closest pair / hexagonal spacing) |")
    print("|---:|---|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for n in [int(s) for s in args.sizes.split(",")]:
            reps = args.reps if n <= 200_000 else 1
            for name, run in [("blue-sampler rgbn", lambda: theirs(n, reps, tmp)),
                              ("poisson-lab gbn, 30 iterations", lambda: ours(n, False, reps, tmp)),
                              ("poisson-lab gbn, 30 iterations, keep 0.75 hex",
                               lambda: ours(n, True, reps, tmp))]:
                p, path, secs = run()
                rho = closest(path) / hex_spacing(len(p))
                print(f"| {len(p)} | {name} | {secs:.2f} | {low_band(p):.2e} | {rho:.3f} |",
                      flush=True)


if __name__ == "__main__":
    main()

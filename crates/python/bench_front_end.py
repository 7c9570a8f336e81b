"""The front end's costs, side by side in one run (medians of ``--reps``):

1. ``generate(2, radius=0.0008)`` against ``poisson-lab bench --radius 0.0008`` (the CLI's
   in-process median after a warm-up) with the same threads: the package's samples/s over the
   core's, and where the difference goes (the core call alone, the array handed to numpy).
2. ``mri.poisson((320, 320), 8)`` against ``sigpy.mri.poisson`` where sigpy imports (its
   numba compile excluded: one warm-up call first).

    python crates/python/bench_front_end.py [--cli target/release/poisson-lab] [--reps 5]

Build both the same way (``maturin develop --release`` and ``cargo build --release -p
poisson-lab``) for figures worth quoting.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import time
from typing import Any, Callable, List, Tuple

import poisson_lab
from poisson_lab import mri


def median_time(call: Callable[[], Any], reps: int) -> Tuple[float, Any]:
    call()  # warm-up, as the CLI's bench does
    times: List[float] = []
    out = None
    for _ in range(reps):
        t = time.perf_counter()
        out = call()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def generation(cli: str, reps: int, threads: int) -> None:
    r = 0.0008
    secs, pts = median_time(lambda: poisson_lab.generate(2, radius=r, threads=threads), reps)
    ours = len(pts) / secs
    out = subprocess.run(
        [cli, "bench", "--radius", str(r), "--threads", str(threads), "--reps", str(reps),
         "--json"], capture_output=True, text=True, check=True)
    theirs = json.loads(out.stdout)
    print(f"| {threads} | {len(pts)} | {secs:.4f} | {ours:.3e} | {theirs['median_s']:.4f} | "
          f"{theirs['samples_per_s']:.3e} | {ours / theirs['samples_per_s']:.3f} |")


def masks(reps: int) -> None:
    shape, accel, calib = (320, 320), 8, (24, 24)
    secs, m = median_time(lambda: mri.poisson(shape, accel, calib=calib, seed=1), reps)
    line = f"| poisson_lab.mri | {secs:.4f} | {m.size / abs(m).sum():.3f} |"
    print("| mask (320x320, accel 8, calib 24x24) | s | achieved accel |")
    print("|---|---:|---:|")
    print(line)
    try:
        import sigpy.mri  # type: ignore[import-not-found]
    except ImportError:
        print("| sigpy.mri | (sigpy does not import here) | |")
        return
    s2, m2 = median_time(lambda: sigpy.mri.poisson(shape, accel, calib=calib, seed=1), reps)
    print(f"| sigpy.mri {getattr(sigpy, '__version__', '')} | {s2:.4f} | "
          f"{m2.size / abs(m2).sum():.3f} |")
    print(f"\nsigpy's time over ours: {s2 / secs:.1f}x")


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--cli", default="target/release/poisson-lab")
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--threads", default="1,2")
    args = ap.parse_args()
    print("| threads | samples | package s | package samples/s | CLI bench s | CLI samples/s "
          "| package / CLI |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    for t in args.threads.split(","):
        generation(args.cli, args.reps, int(t))
    print()
    masks(args.reps)


if __name__ == "__main__":
    main()

"""``poisson_lab.dask`` against ``poisson-lab generate --out`` side by side, in one run:

    python crates/python/bench_dask.py [--samples 1e8] [--tile-size 65536] [--reps 3]
        [--cli target/release/poisson-lab] [--workers 2] [--rows-in-flight 4]

Both write the same 2D set (the radius that gives about ``--samples`` in the unit square,
seed 1, the same tile size) to a ``.npy``: the CLI with ``--threads`` = workers, the package
through ``to_npy`` on a ``LocalCluster`` of that many one-thread worker processes (a fresh
cluster a repetition; its start is not timed, its graph building is). Reported: the median
wall time of each and the ratio of samples/s, each worker's peak resident memory, the
files' equality, the task count, and the bytes a tile hands on (its output, the readers of
it, and what crossed between workers as measured by distributed).

Build both the same way (``maturin develop --release``, ``cargo build --release -p
poisson-lab``) for figures worth quoting.
"""

from __future__ import annotations

import argparse
import hashlib
import math
import os
import resource
import statistics
import subprocess
import tempfile
import time
from typing import Any, Dict, List

import distributed

import poisson_lab
import poisson_lab.dask as pld

# Bridson's 2D sets hold about this many samples per r^2 of area (measured: radius 0.004
# gives 38,609 in the unit square).
PER_R2 = 0.618


def digest(path: str) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while True:
            block = f.read(1 << 24)
            if not block:
                return h.hexdigest()
            h.update(block)


def peak_rss_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def outgoing(dask_worker: Any = None) -> int:
    return int(dask_worker.transfer_outgoing_bytes_total)


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--samples", type=float, default=1e8)
    ap.add_argument("--tile-size", type=int, default=65536)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--rows-in-flight", type=int, default=4)
    ap.add_argument("--cli", default="target/release/poisson-lab")
    ap.add_argument("--dir", default=None, help="where the files go (default: a temp dir)")
    a = ap.parse_args()
    r = math.sqrt(PER_R2 / a.samples)
    folder = a.dir or tempfile.mkdtemp(prefix="bench-dask-")
    cli_out = os.path.join(folder, "cli.npy")
    dask_out = os.path.join(folder, "dask.npy")
    opts = dict(radius=r, seed=1, tile_size=a.tile_size)
    cli_times: List[float] = []
    dask_times: List[float] = []
    peaks: List[List[float]] = []
    moved: List[int] = []
    n = 0
    for rep in range(a.reps):
        # Alternate which goes first, so neither always meets a warm cache.
        order = ["cli", "dask"] if rep % 2 == 0 else ["dask", "cli"]
        for which in order:
            if which == "cli":
                t = time.perf_counter()
                subprocess.run(
                    [a.cli, "generate", "--dim", "2", "--radius", repr(r), "--seed", "1",
                     "--tile-size", str(a.tile_size), "--threads", str(a.workers),
                     "--out", cli_out], check=True, capture_output=True)
                cli_times.append(time.perf_counter() - t)
                continue
            with distributed.LocalCluster(
                n_workers=a.workers, threads_per_worker=1, processes=True,
                dashboard_address=None, silence_logs=40, memory_limit=0,
            ) as c, distributed.Client(c) as cl:
                t = time.perf_counter()
                # Lazy, so the scheduler frees each row once written (a frame built with
                # client= holds every row in the cluster until it is dropped).
                n = pld.to_npy(pld.generate(2, **opts, rows_in_flight=a.rows_in_flight), dask_out,
                               client=cl)
                dask_times.append(time.perf_counter() - t)
                peaks.append(sorted(cl.run(peak_rss_mib).values()))
                moved.append(sum(cl.run(outgoing).values()))
    same = digest(cli_out) == digest(dask_out)
    graph = pld.Plan(*poisson_lab._request(
        2, radius=r, count=None, k=30, seed=1, shape="box", bounds=None, periodic=False,
        algorithm=None, progressive=False, threads=1, tile_size=a.tile_size, density=None,
        rmin=None, rmax=None, gamma=1.0, invert=False, polygon=None)).graph()
    tiles = len(graph)
    rows = graph.counts[-1]
    reads = sum(len(graph.before(t)) for t in range(tiles))
    per_tile = n / tiles * (2 * 8 + 1)
    cli_s, dask_s = statistics.median(cli_times), statistics.median(dask_times)
    report: Dict[str, Any] = {
        "samples": n,
        "radius": r,
        "tile_size": a.tile_size,
        "workers": a.workers,
        "rows_in_flight": a.rows_in_flight,
        "cpus": os.cpu_count(),
        "cli_s": cli_times,
        "dask_s": dask_times,
        "cli_median_s": cli_s,
        "dask_median_s": dask_s,
        "dask_over_cli_samples_per_s": cli_s / dask_s,
        "files_equal": same,
        "peak_rss_mib_per_worker": peaks,
        "tasks": {"tiles": tiles, "rows": rows, "gates": rows, "writes": rows, "plan": 1,
                  "total": tiles + 3 * rows + 1},
        "tile_output_bytes_mean": per_tile,
        "readers_per_tile_mean": (reads + tiles) / tiles,
        "bytes_between_workers_per_tile": [m / tiles for m in moved],
    }
    for k, v in report.items():
        print(f"{k}: {v}")


if __name__ == "__main__":
    main()

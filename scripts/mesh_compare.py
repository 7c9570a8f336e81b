#!/usr/bin/env python3
"""Sets on a mesh side by side: poisson-lab (dart throwing and maximal, exact counts) against
Open3D's sample_points_poisson_disk, PyMeshLab's generate_sampling_poisson_disk and trimesh's
sample_surface_even, all judged by one judge: `poisson-lab stats --mesh` (the count returned,
rho of the set's own closest pair on the mesh's area, and the largest gap from surface probes
in units of that closest pair).

The peers are for this measurement only, in a throwaway venv (shared/peers/README.md):

    python3 -m venv V && V/bin/pip install open3d-cpu pymeshlab trimesh numpy
    apt-get install libusb-1.0-0          # Open3D imports it
    V/bin/python scripts/mesh_compare.py --mesh bunny.obj --count 50000 100000 --runs 3

Every tool runs on one thread (OMP_NUM_THREADS=1 and `--threads 1`); times are the median of
`--runs` runs of the sampling call alone (the mesh read beforehand), taken alternately in one
sitting. Ours is timed by the CLI's own report of its sampling time.
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CLI = os.environ.get("POISSON_LAB", str(ROOT / "target" / "release" / "poisson-lab"))


def ours(mesh, n, algorithm, out):
    args = [CLI, "generate", "--mesh", mesh, "--count", str(n), "--threads", "1",
            "--algorithm", algorithm, "--out", out]
    done = subprocess.run(args, check=True, capture_output=True, text=True)
    secs = float(re.search(r" in ([0-9.]+) s", done.stderr).group(1))
    return np.load(out), secs


def open3d_sample(mesh, n):
    import open3d as o3d
    m = o3d.io.read_triangle_mesh(mesh)
    t = time.perf_counter()
    pc = m.sample_points_poisson_disk(number_of_points=n)
    secs = time.perf_counter() - t
    return np.asarray(pc.points), secs


def pymeshlab_sample(mesh, n):
    import pymeshlab
    ms = pymeshlab.MeshSet()
    ms.load_new_mesh(mesh)
    t = time.perf_counter()
    ms.generate_sampling_poisson_disk(samplenum=n)
    secs = time.perf_counter() - t
    return ms.current_mesh().vertex_matrix(), secs


def trimesh_sample(mesh, n):
    import trimesh
    m = trimesh.load(mesh, force="mesh")
    t = time.perf_counter()
    pts, _ = trimesh.sample.sample_surface_even(m, n, seed=1)
    secs = time.perf_counter() - t
    return np.asarray(pts), secs


def judge(mesh, points, probes):
    """count, rho and the largest gap over the set's own closest pair r, by `stats --mesh`
    (no pair is under r by r's definition, so that column would say nothing)."""
    with tempfile.TemporaryDirectory() as d:
        f = os.path.join(d, "p.npy")
        np.save(f, np.ascontiguousarray(points, dtype=np.float64))
        # The closest pair first (any radius), then the gap in its units.
        first = subprocess.run([CLI, "stats", f, "--mesh", mesh, "--radius", "1e-9",
                                "--probes", "1", "--json"], check=True, capture_output=True,
                               text=True)
        r = json.loads(first.stdout)["min_distance"]
        done = subprocess.run([CLI, "stats", f, "--mesh", mesh, "--radius", repr(r),
                               "--probes", str(probes), "--json"], check=True,
                              capture_output=True, text=True)
        st = json.loads(done.stdout)
    return st["count"], st["rho"], st["largest_gap"] / r


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--mesh", required=True, nargs="+")
    ap.add_argument("--count", type=int, nargs="+", default=[50_000])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--probes", type=int, default=1_000_000)
    ap.add_argument("--peers", default="open3d,pymeshlab,trimesh")
    a = ap.parse_args()
    tools = {"ours (dart)": None, "ours (maximal)": None}
    peers = {"open3d": open3d_sample, "pymeshlab": pymeshlab_sample, "trimesh": trimesh_sample}
    for p in a.peers.split(","):
        if p:
            tools[p] = peers[p]
    print("| mesh | N | tool | count | rho | largest gap / r | time (s, median) "
          "| time / ours (dart) |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "o.npy")
        for mesh in a.mesh:
            for n in a.count:
                times = {t: [] for t in tools}
                sets = {}
                for _ in range(a.runs):
                    for name, f in tools.items():
                        if f is None:
                            pts, secs = ours(mesh, n, name.split("(")[1][:-1], out)
                        else:
                            pts, secs = f(mesh, n)
                        times[name].append(secs)
                        sets[name] = pts
                base = statistics.median(times["ours (dart)"])
                for name in tools:
                    count, rho, gap = judge(mesh, sets[name], a.probes)
                    t = statistics.median(times[name])
                    print(f"| {Path(mesh).name} | {n} | {name} | {count} | {rho:.4f} | "
                          f"{gap:.3f} | {t:.3f} | {t / base:.2f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

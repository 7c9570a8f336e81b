"""Issue 26's speed and exactness figures: poisson_lab.sample_mesh against Open3D's
TriangleMesh.sample_points_poisson_disk on the same mesh and the same N.

    python crates/python/bench_mesh.py [--reps 3] [--samples 100000] [--rings 224]

The mesh is a latitude-longitude unit sphere of 2 * rings^2 triangles (224: 100,352). Prints
a markdown table: the median seconds of --reps runs (ours on one thread and on every core;
Open3D as it runs), the count, the minimum distance, rho on the area and the largest gap from
probes, both sets measured by poisson_lab.mesh_stats. Open3D is optional (pip install
open3d-cpu); without it only our rows print.
"""

import argparse
import statistics
import time

import numpy as np

import poisson_lab


def sphere(rings):
    t = np.linspace(0, np.pi, rings + 1)
    p = np.linspace(0, 2 * np.pi, rings, endpoint=False)
    tt, pp = np.meshgrid(t, p, indexing="ij")
    v = np.stack([np.sin(tt) * np.cos(pp), np.sin(tt) * np.sin(pp), np.cos(tt)], -1)
    v = v.reshape(-1, 3)
    i, j = np.meshgrid(np.arange(rings), np.arange(rings), indexing="ij")
    a = (i * rings + j).ravel()
    b = (i * rings + (j + 1) % rings).ravel()
    f = np.concatenate([np.stack([a, a + rings, b], 1), np.stack([b, a + rings, b + rings], 1)])
    return v, f


def timed(run, reps):
    times, out = [], None
    for _ in range(reps):
        t = time.perf_counter()
        out = run()
        times.append(time.perf_counter() - t)
    return out, statistics.median(times), times


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--samples", type=int, default=100_000)
    ap.add_argument("--rings", type=int, default=224)
    a = ap.parse_args()
    v, f = sphere(a.rings)
    n = a.samples
    print(f"unit sphere, {len(f)} triangles, N = {n}, median of {a.reps}")
    print()
    print("| sampler | seconds | runs | count | min distance | rho | largest gap / r_ours |")
    print("|---|---|---|---|---|---|---|")
    rows = []
    for label, threads in (("poisson_lab, 1 thread", 1), ("poisson_lab, every core", 0)):
        pts, secs, times = timed(
            lambda: poisson_lab.sample_mesh(v, f, count=n, threads=threads), a.reps)
        rows.append((label, pts, secs, times))
    ours = rows[0][1]
    d = poisson_lab.mesh_stats(ours, v, f, 1e-9, probes=1)["min_distance"]
    try:
        import open3d as o3d
    except ImportError:
        o3d = None
    if o3d is not None:
        mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(v),
                                         o3d.utility.Vector3iVector(f.astype(np.int32)))

        def open3d_run():
            return np.asarray(mesh.sample_points_poisson_disk(number_of_points=n).points)

        pts, secs, times = timed(open3d_run, a.reps)
        rows.append((f"Open3D {o3d.__version__} sample_points_poisson_disk", pts, secs, times))
    for label, pts, secs, times in rows:
        st = poisson_lab.mesh_stats(pts, v, f, d, probes=20 * n)
        dist = st["min_distance"]
        rho = poisson_lab.mesh_stats(pts, v, f, dist, probes=1)["rho"]
        runs = ", ".join(f"{t:.3f}" for t in times)
        print(f"| {label} | {secs:.3f} | {runs} | {st['count']} | {dist:.7f} ({dist / d:.4f}x "
              f"ours) | {rho:.3f} | {st['largest_gap'] / d:.2f} |")


if __name__ == "__main__":
    main()

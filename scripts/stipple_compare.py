"""Stipples against weighted Voronoi stippling (issue 47): for each picture, `poisson-lab
stipple PICTURE --count N` against a Lloyd baseline written here in numpy/scipy (Secord
2002: 50 iterations of moving each stipple to its Voronoi cell's centroid of darkness, from
darkness-weighted random pixels, seed 1).

Both are judged on the same grid: the picture's darkness d = 1 - luminance (Rec. 709 on
RGB, as the CLI reads it) upsampled bilinearly until there are at least 200 samples a dot.
- capacity deviation: std / mean over the stipples of the darkness in each one's Voronoi
  cell, clipped to the picture (every sample belongs to its nearest stipple);
- tone error: the stipples as equal masses (total darkness / N) on the grid, blurred by a
  Gaussian of sigma one mean spacing, against the darkness blurred by the same Gaussian: the
  mean absolute difference over the mean darkness (L1, relative).

    python3 -m venv /tmp/sv && /tmp/sv/bin/pip install numpy scipy pillow
    /tmp/sv/bin/python scripts/stipple_compare.py --bin target/release/poisson-lab \\
        --count 20000 portrait.png landscape.jpg drawing.png
"""

import argparse
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np
from PIL import Image
from scipy import ndimage
from scipy.spatial import cKDTree

REC709 = np.array([0.2126, 0.7152, 0.0722])


def darkness(path):
    img = np.asarray(Image.open(path))
    if img.ndim == 3:
        rgb = img[:, :, :3].astype(np.float64)
        v = np.clip(rgb @ REC709 / 255.0, 0, 1)
        grey = (rgb[:, :, 0] == rgb[:, :, 1]) & (rgb[:, :, 1] == rgb[:, :, 2])
        v = np.where(grey, rgb[:, :, 0] / 255.0, v)
    else:
        v = img.astype(np.float64) / (65535.0 if img.dtype == np.uint16 else 255.0)
    return 1.0 - v


def grid(d, n):
    """The darkness upsampled to at least 200 samples a dot, with the samples' centres in
    the CLI's bounds (the longer side 0..1, y up)."""
    h, w = d.shape
    f = max(1, int(np.ceil(np.sqrt(200.0 * n / (h * w)))))
    fine = np.clip(ndimage.zoom(d, f, order=1, mode="nearest", grid_mode=True), 0, 1)
    H, W = fine.shape
    side = max(W, H)
    xs = (np.arange(W) + 0.5) / side
    ys = (H - np.arange(H) - 0.5) / side
    gx, gy = np.meshgrid(xs, ys)
    return fine, np.stack([gx.ravel(), gy.ravel()], axis=1), side


def lloyd(d, n, iterations=50):
    fine, pos, side = grid(d, n)
    mass = fine.ravel()
    rng = np.random.default_rng(1)
    pick = rng.choice(len(mass), size=n, replace=False, p=mass / mass.sum())
    pts = pos[pick] + (rng.random((n, 2)) - 0.5) / side
    live = mass > 0
    for _ in range(iterations):
        owner = cKDTree(pts).query(pos[live], workers=-1)[1]
        m = np.bincount(owner, weights=mass[live], minlength=n)
        sx = np.bincount(owner, weights=mass[live] * pos[live, 0], minlength=n)
        sy = np.bincount(owner, weights=mass[live] * pos[live, 1], minlength=n)
        ok = m > 0
        pts[ok, 0] = sx[ok] / m[ok]
        pts[ok, 1] = sy[ok] / m[ok]
    return pts


def judge(d, pts):
    n = len(pts)
    fine, pos, side = grid(d, n)
    mass = fine.ravel()
    owner = cKDTree(pts).query(pos, workers=-1)[1]
    m = np.bincount(owner, weights=mass, minlength=n)
    capacity = m.std() / m.mean()
    H, W = fine.shape
    col = np.clip((pts[:, 0] * side).astype(int), 0, W - 1)
    row = np.clip(((H / side - pts[:, 1]) * side).astype(int), 0, H - 1)
    dots = np.zeros_like(fine)
    np.add.at(dots, (row, col), mass.sum() / n)
    sigma = np.sqrt(fine.size / n)
    a = ndimage.gaussian_filter(dots, sigma, mode="constant")
    b = ndimage.gaussian_filter(fine, sigma, mode="constant")
    return capacity, np.abs(a - b).mean() / fine.mean()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("pictures", nargs="+")
    ap.add_argument("--bin", default="target/release/poisson-lab")
    ap.add_argument("--count", type=int, default=20000)
    a = ap.parse_args()
    tmp = Path(tempfile.mkdtemp())
    print("| picture | N | ours: capacity dev. | Lloyd: capacity dev. | ratio | ours: tone L1 | "
          "Lloyd: tone L1 | ours s | Lloyd s |")
    print("|---|---|---|---|---|---|---|---|---|")
    for pic in a.pictures:
        d = darkness(pic)
        out = tmp / "ours.npy"
        t = time.perf_counter()
        subprocess.run([a.bin, "stipple", pic, "--count", str(a.count), "--out", str(out)],
                       check=True, capture_output=True)
        ours_s = time.perf_counter() - t
        t = time.perf_counter()
        base = lloyd(d, a.count)
        base_s = time.perf_counter() - t
        (oc, ot), (bc, bt) = judge(d, np.load(out)), judge(d, base)
        print(f"| {Path(pic).name} | {a.count} | {oc:.4f} | {bc:.4f} | {oc / bc:.3f} | "
              f"{ot:.4f} | {bt:.4f} | {ours_s:.2f} | {base_s:.1f} |", flush=True)


if __name__ == "__main__":
    main()

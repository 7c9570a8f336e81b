"""The Python section's figures, written without a notebook or a plotting library (numpy and
zlib only): each is one call of the package, drawn as grey PNG.

    python crates/python/gallery.py [--out docs/gallery]

- ``density.png``: ``generate(2, density=picture, rmin, rmax)`` over a picture made here (a
  ramp with a dark ring), 512 px.
- ``callable.png``: ``generate(2, density=callable)``, finer towards the centre.
- ``polygon.png``: ``generate(2, radius, polygon=mapping)``, a star with a hole.
- ``axes.png``: ``generate(2, radius=[0.006, 0.02])``, per-axis radii.
- ``mri.png``: ``mri.poisson((256, 256), accel=6, calib=(24, 24))``, one pixel a k-space sample.
"""

from __future__ import annotations

import argparse
import math
import struct
import zlib
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

import poisson_lab
from poisson_lab import mri


def write_png(path: Path, grey: NDArray[np.uint8]) -> None:
    """An 8-bit grey PNG, row 0 at the top."""
    h, w = grey.shape
    raw = b"".join(b"\x00" + row.tobytes() for row in grey)

    def chunk(kind: bytes, data: bytes) -> bytes:
        crc = zlib.crc32(kind + data) & 0xFFFFFFFF
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc)

    head = struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)
    tmp = path.with_suffix(".tmp")
    tmp.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", head)
                    + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    tmp.replace(path)


def dots(points: NDArray[np.float64], bounds: tuple[float, float, float, float],
         size: int = 512, dot: float = 1.6) -> NDArray[np.uint8]:
    """Black discs of ``dot`` pixels' radius at the points, on white, y up."""
    x0, x1, y0, y1 = bounds
    h = int(round(size * (y1 - y0) / (x1 - x0)))
    img = np.full((h, size), 255, dtype=np.uint8)
    px = (points[:, 0] - x0) / (x1 - x0) * size
    py = (y1 - points[:, 1]) / (y1 - y0) * h
    reach = int(math.ceil(dot))
    for dy in range(-reach, reach + 1):
        for dx in range(-reach, reach + 1):
            if dx * dx + dy * dy > dot * dot:
                continue
            ix = np.floor(px).astype(np.int64) + dx
            iy = np.floor(py).astype(np.int64) + dy
            ok = (ix >= 0) & (ix < size) & (iy >= 0) & (iy < h)
            img[iy[ok], ix[ok]] = 0
    return img


def star(n: int = 5, outer: float = 1.0, inner: float = 0.45) -> list[list[float]]:
    ring = []
    for i in range(2 * n):
        r = outer if i % 2 == 0 else inner
        t = math.pi / 2 + i * math.pi / n
        ring.append([r * math.cos(t), r * math.sin(t)])
    return ring + [ring[0]]


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--out", default="docs/gallery")
    out = Path(ap.parse_args().out)
    out.mkdir(parents=True, exist_ok=True)

    y, x = np.mgrid[:128, :128] / 127.0
    picture = np.clip(x * 255, 0, 255)
    ring = np.abs(np.hypot(x - 0.5, y - 0.5) - 0.3) < 0.06
    picture[ring] = 0
    pts = poisson_lab.generate(2, density=picture.astype(np.uint8), rmin=0.004, rmax=0.03,
                               seed=1)
    write_png(out / "density.png", dots(pts, (0, 1, 0, 1)))

    def finer_in_the_middle(p: NDArray[np.float64]) -> NDArray[np.float64]:
        d: NDArray[np.float64] = np.hypot(p[:, 0] - 0.5, p[:, 1] - 0.5)
        return 0.004 + 0.03 * d

    pts = poisson_lab.generate(2, density=finer_in_the_middle, seed=2)
    write_png(out / "callable.png", dots(pts, (0, 1, 0, 1)))

    t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    hole = [[0.2 * math.cos(a), 0.2 * math.sin(a)] for a in t[::-1]]
    shape = {"type": "Polygon", "coordinates": [star(), hole + [hole[0]]]}
    pts = poisson_lab.generate(2, radius=0.02, polygon=shape, seed=3)
    write_png(out / "polygon.png", dots(pts, (-1.05, 1.05, -1.05, 1.05)))

    pts = poisson_lab.generate(2, radius=[0.006, 0.02], seed=4)
    write_png(out / "axes.png", dots(pts, (0, 1, 0, 1), dot=1.2))

    mask = mri.poisson((256, 256), accel=6, calib=(24, 24), seed=5, dtype=bool)
    write_png(out / "mri.png", np.where(mask, 0, 255).astype(np.uint8))
    print(f"wrote {', '.join(sorted(p.name for p in out.glob('*.png')))} to {out}")


if __name__ == "__main__":
    main()

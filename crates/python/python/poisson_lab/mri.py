"""Variable-density Poisson-disk masks for MRI: a drop-in for ``sigpy.mri.poisson``.

>>> from poisson_lab import mri
>>> mask = mri.poisson((256, 256), accel=8, calib=(24, 24), seed=1)
>>> round(mask.size / abs(mask).sum(), 1)
8.0

The mask has sigpy's semantics: ones on a pixel grid (``dtype``, complex by default), the
spacing between samples growing as ``1 + s |k|`` with the k-space radius ``|k|`` (each axis
scaled to 1 at the edge, past the calibration region; sigpy's docstring calls the density
``1 / (1 + s |k|)``), a fully sampled calibration region in the centre, and the corners
outside ``|k| < 1`` left empty with ``crop_corner``. Unlike sigpy it reaches the acceleration
asked for exactly (the nearest whole number of pixels, not just within ``tol``), for
non-square shapes and any calibration size; it never aborts or hangs; and the seed touches no
global random state (``seed=None`` draws fresh entropy).

How (Bridson 2007 with a radius field and the core's exact count): the points are a
Poisson-disk set in pixel units over the domain left once the calibration region (a hole)
and the corners (the outer edge) are cut away, with the radius ``c (1 + s |k|)``, ``c`` near
a pixel. The slope ``s`` is chosen (by bisection on the expected count of the field,
``0.604 / r^2`` a pixel at most one) so that the field as given holds about 3% more points
than the acceleration asks for; the core's exact count then keeps that run and trims the
surplus by weighted sample elimination. Each point marks the pixel it falls in; a point
whose pixel is already taken (two points a pixel apart in the densest part) or lies past
the cropped edge moves to the nearest free pixel that may be sampled.
"""

from __future__ import annotations

import math
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
from numpy.typing import DTypeLike, NDArray

from . import _args

__all__ = ["poisson"]

# Points a unit area holds at radius 1 under a slowly varying field: 0.604 / r^2 (rho ~ 0.72
# of the hexagonal packing's 2 / (sqrt(3) r^2), Lagae and Dutre 2008's normalisation),
# measured over six masks from 80x512 to 640x320 (got / expected 0.882 to 0.893 at 0.68).
PACKING = 0.604
# The slope aims this far above the count, inside the core's window for keeping a run.
AIM = 1.03
# Vertices of the outer edge of a cropped mask (a rounded rectangle).
EDGE_VERTICES = 720
# How far (pixels) a point whose pixel is taken may move to a free one.
MOVE_REACH = 8


def poisson(
    img_shape: Sequence[int],
    accel: float,
    calib: Sequence[int] = (0, 0),
    dtype: DTypeLike = complex,
    crop_corner: bool = True,
    return_density: bool = False,
    seed: Optional[int] = 0,
    max_attempts: int = 30,
    tol: float = 0.1,
) -> Union[NDArray[Any], Tuple[NDArray[Any], NDArray[np.float64]]]:
    """A variable-density Poisson-disk sampling mask of shape ``img_shape`` (ny, nx).

    Parameters
    ----------
    img_shape : (int, int)
        The mask's shape, rows first.
    accel : float
        The acceleration: pixels over sampled pixels, at least 1 (1 without ``crop_corner``
        is every pixel; with it, at least the ratio of the whole grid to the uncropped part).
    calib : (int, int)
        The fully sampled calibration region's shape, rows first, centred as sigpy's.
    dtype : numpy dtype
        The mask's type (ones and zeros).
    crop_corner : bool
        Leave the corners outside ``|k| < 1`` empty.
    return_density : bool
        Also return the density the mask was drawn from: the expected share of each pixel
        that is sampled (1 in the calibration region, 0 where cropped), summing to the
        sampled pixels.
    seed : int or None
        The same seed gives the same mask; no global random state is read or changed.
    max_attempts : int
        Candidates tried around each sample before it retires (Bridson's k).
    tol : float
        The achieved acceleration differs from ``accel`` by less than this, or ValueError.

    Returns
    -------
    numpy.ndarray, or (mask, density)
    """
    ny, nx = _shape(img_shape)
    accel = _args.number(accel, "accel")
    if not (math.isfinite(accel) and accel >= 1):
        raise ValueError(f"accel must be a number >= 1 (pixels over sampled pixels), got {accel}")
    cy, cx = _calib(calib, ny, nx)
    k = _args.whole(max_attempts, "max_attempts", 1)
    tol = _args.number(tol, "tol")
    if not (math.isfinite(tol) and tol > 0):
        raise ValueError(f"tol must be a number > 0, got {tol}")
    if seed is None:
        entropy: Any = np.random.SeedSequence().entropy
        seed = int(entropy) % (1 << 64)
    seed = _args.seed(seed)

    radius = _k_radius(ny, nx, cy, cx)
    rows, cols = _calib_slices(ny, nx, cy, cx)
    calib_mask = np.zeros((ny, nx), dtype=bool)
    calib_mask[rows, cols] = True
    allowed = (radius < 1) if crop_corner else np.ones((ny, nx), dtype=bool)
    allowed &= ~calib_mask
    total = ny * nx
    want = int(round(total / accel))
    fixed = int(calib_mask.sum())
    room = int(allowed.sum())

    if want >= fixed + room:
        mask = calib_mask | allowed
        if abs(total / max(1, fixed + room) - accel) >= tol:
            raise ValueError(
                f"accel must be at least {total / (fixed + room):.4f} for shape {(ny, nx)}"
                f"{' with crop_corner' if crop_corner else ''} (every pixel that may be "
                f"sampled is), got {accel}"
            )
    elif want <= fixed:
        mask = calib_mask.copy()
        if fixed == 0 or abs(total / fixed - accel) >= tol:
            raise ValueError(
                f"accel must be at most {total / max(fixed, 1):.4f} with calib {(cy, cx)}: "
                f"the calibration region alone samples {fixed} of {total} pixels, got {accel}"
            )
    else:
        mask = _sample(ny, nx, cy, cx, radius, allowed, calib_mask, want - fixed, crop_corner,
                       seed, k)
        got = int(mask.sum())
        if abs(total / got - accel) >= tol:
            raise ValueError(f"cannot reach accel={accel} within tol={tol} for shape "
                             f"{(ny, nx)}: got {total / got:.4f}")
    out = mask.astype(dtype)
    if return_density:
        return out, _density(radius, allowed, calib_mask, int(mask.sum()))
    return out


def _shape(img_shape: Sequence[int]) -> Tuple[int, int]:
    try:
        dims = [int(s) for s in img_shape]
    except (TypeError, ValueError):
        raise ValueError(f"img_shape must be two whole numbers, got {img_shape!r}") from None
    if len(dims) != 2 or min(dims) < 1 or any(float(s) != d for s, d in zip(img_shape, dims)):
        raise ValueError(f"img_shape must be two whole numbers >= 1, got {img_shape!r}")
    return dims[0], dims[1]


def _calib(calib: Sequence[int], ny: int, nx: int) -> Tuple[int, int]:
    try:
        c = [int(s) for s in calib]
    except (TypeError, ValueError):
        raise ValueError(f"calib must be two whole numbers, got {calib!r}") from None
    if len(c) != 2 or min(c) < 0 or c[0] > ny or c[1] > nx:
        raise ValueError(f"calib must be two whole numbers from 0 to img_shape {(ny, nx)}, "
                         f"got {calib!r}")
    return c[0], c[1]


def _k_radius(ny: int, nx: int, cy: int, cx: int) -> NDArray[np.float64]:
    """sigpy's normalised k-space radius of each pixel: each axis's distance from the centre
    past the calibration half-width, over its largest value."""
    y, x = np.mgrid[:ny, :nx].astype(np.float64)
    ax = np.maximum(np.abs(x - nx / 2) - cx / 2, 0)
    ay = np.maximum(np.abs(y - ny / 2) - cy / 2, 0)
    ax /= max(float(ax.max()), 1e-300)
    ay /= max(float(ay.max()), 1e-300)
    r: NDArray[np.float64] = np.sqrt(ax**2 + ay**2)
    return r


def _calib_slices(ny: int, nx: int, cy: int, cx: int) -> Tuple[slice, slice]:
    """The calibration region's rows and columns, as sigpy places it."""
    return (slice(int(ny / 2 - cy / 2), int(ny / 2 + cy / 2)),
            slice(int(nx / 2 - cx / 2), int(nx / 2 + cx / 2)))


def _slope(radius: NDArray[np.float64], allowed: NDArray[np.bool_], n: int) -> float:
    """The slope whose field ``1 + s |k|`` is expected to hold ``n`` points in the allowed
    pixels (at most one a pixel), by bisection on that expectation."""
    k = radius[allowed]

    def expected(s: float) -> float:
        return float(np.minimum(1.0, PACKING / (1 + s * k) ** 2).sum())

    lo, hi = 0.0, 1.0
    if expected(lo) <= n:
        return lo
    while expected(hi) > n and hi < 1e9:
        hi *= 2
    for _ in range(60):
        mid = (lo + hi) / 2
        if expected(mid) > n:
            lo = mid
        else:
            hi = mid
    return hi


def _domain(ny: int, nx: int, cy: int, cx: int, crop: bool) -> Optional[Dict[str, Any]]:
    """The GeoJSON polygon of the pixels that may be sampled: the grid (or with ``crop`` the
    rounded rectangle ``|k| < 1``), the calibration region a hole; ``None`` for the bare grid."""
    rings: List[List[List[float]]] = []
    if crop:
        xm, ym = nx / 2 - cx / 2, ny / 2 - cy / 2
        t = np.linspace(0, 2 * np.pi, EDGE_VERTICES, endpoint=False)
        c, s = np.cos(t), np.sin(t)
        xs = nx / 2 + np.sign(c) * (cx / 2 + xm * np.abs(c))
        ys = ny / 2 + np.sign(s) * (cy / 2 + ym * np.abs(s))
        outer = np.stack([np.clip(xs, 0, nx), np.clip(ys, 0, ny)], axis=1).tolist()
        rings.append(outer + [outer[0]])
    elif cy and cx:
        rings.append([[0.0, 0.0], [nx, 0.0], [nx, ny], [0.0, ny], [0.0, 0.0]])
    if cy and cx:
        rows, cols = _calib_slices(ny, nx, cy, cx)
        y0, y1, x0, x1 = float(rows.start), float(rows.stop), float(cols.start), float(cols.stop)
        rings.append([[x0, y0], [x0, y1], [x1, y1], [x1, y0], [x0, y0]])
    if not rings:
        return None
    return {"type": "Polygon", "coordinates": rings}


def _sample(
    ny: int, nx: int, cy: int, cx: int,
    radius: NDArray[np.float64], allowed: NDArray[np.bool_], calib_mask: NDArray[np.bool_],
    n: int, crop: bool, seed: int, k: int,
) -> NDArray[np.bool_]:
    """``n`` sampled pixels in ``allowed`` plus the calibration region: one exact-count run,
    each point marking its pixel; a point whose pixel is taken or not allowed (two points a
    pixel apart in the densest part, or one on the cropped edge) moves to the nearest free
    allowed pixel."""
    from . import generate

    # Aimed a little above the count, so the core's first run is kept and trimmed.
    s = _slope(radius, allowed, int(math.ceil(n * AIM)))
    kmax = float(radius.max())
    # The field as a picture over the grid, row 0 at the top (y = ny).
    picture = np.flipud(radius / kmax if kmax > 0 else np.zeros_like(radius))
    pts = generate(
        2, count=n, density=picture, rmin=1.0, rmax=1.0 + s * kmax, gamma=1.0,
        polygon=_domain(ny, nx, cy, cx, crop), bounds=[(0.0, nx), (0.0, ny)], seed=seed, k=k,
        algorithm="bridson",
    )
    ix = np.clip(np.floor(pts[:, 0]).astype(np.int64), 0, nx - 1)
    iy = np.clip(np.floor(pts[:, 1]).astype(np.int64), 0, ny - 1)
    flat = iy * nx + ix
    # The first point in each allowed pixel keeps it; the others move.
    inside = np.flatnonzero(allowed.ravel()[flat])
    _, first = np.unique(flat[inside], return_index=True)
    keep = np.zeros(len(flat), dtype=bool)
    keep[inside[first]] = True
    taken = np.zeros(ny * nx, dtype=bool)
    taken[flat[keep]] = True
    free = allowed.ravel() & ~taken
    for i in np.flatnonzero(~keep):
        j = _nearest_free(free, ny, nx, float(pts[i, 0]), float(pts[i, 1]))
        if j >= 0:
            free[j] = False
            taken[j] = True
    mask: NDArray[np.bool_] = taken.reshape(ny, nx) | calib_mask
    return mask


def _nearest_free(free: NDArray[np.bool_], ny: int, nx: int, x: float, y: float) -> int:
    """The free pixel whose centre is nearest ``(x, y)`` within ``MOVE_REACH`` pixels, or -1."""
    cx, cy = int(min(max(math.floor(x), 0), nx - 1)), int(min(max(math.floor(y), 0), ny - 1))
    for reach in range(1, MOVE_REACH + 1):
        x0, x1 = max(cx - reach, 0), min(cx + reach + 1, nx)
        y0, y1 = max(cy - reach, 0), min(cy + reach + 1, ny)
        window = free.reshape(ny, nx)[y0:y1, x0:x1]
        if window.any():
            wy, wx = np.nonzero(window)
            d = (wx + x0 + 0.5 - x) ** 2 + (wy + y0 + 0.5 - y) ** 2
            b = int(np.argmin(d))
            return int((wy[b] + y0) * nx + wx[b] + x0)
    return -1


def _density(
    radius: NDArray[np.float64], allowed: NDArray[np.bool_], calib_mask: NDArray[np.bool_],
    sampled: int,
) -> NDArray[np.float64]:
    """The expected share of each pixel that is sampled: ``1 / (1 + s |k|)^2`` scaled to the
    sampled pixels outside the calibration region, capped at 1."""
    n = sampled - int(calib_mask.sum())
    s = _slope(radius, allowed, n)
    d = np.where(allowed, np.minimum(1.0, PACKING / (1 + s * radius) ** 2), 0.0)
    total = d.sum()
    if total > 0:
        d *= n / total
    d = np.minimum(d, 1.0)
    d[calib_mask] = 1.0
    out: NDArray[np.float64] = d
    return out

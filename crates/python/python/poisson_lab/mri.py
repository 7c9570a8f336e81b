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

How (sigpy's own rule, in Rust: ``poisson_core::mri``): each pixel's radii along x and y
are ``(1 + s |k|)`` times ``nx / max(nx, ny)`` and ``ny / max(nx, ny)`` (at least one pixel),
and a discrete Bridson run on the pixel grid keeps every sample outside its neighbours'
ellipses, as ``sigpy.mri.poisson`` does; the calibration region is filled after sampling, and
with ``crop_corner`` the pixels past ``|k| = 1`` are cleared. The slope ``s`` is searched (a
safeguarded secant on the logarithm of the count, each trial one run with the same seed)
until the mask holds the count asked for or up to 2% more, whose surplus is then thinned
evenly at random (seeded), so the mask holds exactly the nearest whole number of pixels.
"""

from __future__ import annotations

import math
from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np
from numpy.typing import DTypeLike, NDArray

from . import _args, _core

__all__ = ["poisson"]

# The search stops at a mask within this share of the count asked (the count of one seed's
# runs is not monotone in the slope to better than about 1%); the surplus is thinned, and a
# shortfall filled, at random with the density's profile.
WINDOW = 0.03
# The law's constant the first trial aims with: a seed's runs hold 0.65 to 0.82 of
# ``_expected``'s count at ``c = 1`` on the issue's cases (``scripts/mri_compare.py``).
FIRST_AIM = 0.7
# Trials of the slope's search before the nearest is taken.
MAX_TRIALS = 40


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
        mask, slope = _sample(radius, allowed | calib_mask, calib_mask, want, seed, k)
        got = int(mask.sum())
        if abs(total / got - accel) >= tol:
            raise ValueError(f"cannot reach accel={accel} within tol={tol} for shape "
                             f"{(ny, nx)}: got {total / got:.4f}")
    out = mask.astype(dtype)
    if return_density:
        slope = slope if fixed < want < fixed + room else 0.0
        return out, _density(radius, slope, allowed, calib_mask, mask)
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


def _radii(r: NDArray[np.float64], slope: float, ny: int, nx: int
           ) -> Tuple[NDArray[np.float64], NDArray[np.float64]]:
    """sigpy's radii of each pixel along x and y at ``slope``: ``1 + slope |k|``, scaled by
    each axis's share of the longer side, at least one pixel."""
    m = max(nx, ny)
    base = 1 + r * slope
    return (np.clip(base * (nx / m), 1, None), np.clip(base * (ny / m), 1, None))


def _trial(r: NDArray[np.float64], slope: float, allowed: NDArray[np.bool_],
           calib_mask: NDArray[np.bool_], seed: int, k: int) -> NDArray[np.bool_]:
    """One run at ``slope``: sampled pixels where allowed, the calibration region filled."""
    ny, nx = r.shape
    rx, ry = _radii(r, slope, ny, nx)
    got: NDArray[np.bool_] = _core.pixel_mask(rx, ry, k, seed)
    return (got & allowed) | calib_mask


def _expected(rf: NDArray[np.float64], slope: float, c: float, ny: int, nx: int) -> float:
    """The count a run at ``slope`` is expected to hold over pixels of k-space radii ``rf``:
    ``c / (rx ry)`` a pixel, at most one (a Poisson-disk set's count goes as the inverse of
    the area its ellipses cover)."""
    rx, ry = _radii(rf, slope, ny, nx)
    return float(np.minimum(1.0, c / (rx * ry)).sum())


def _model_slope(rf: NDArray[np.float64], c: float, n: float, top: float, ny: int, nx: int
                 ) -> float:
    """The slope in [0, top] whose expected count (``_expected``) is ``n``, by bisection to
    a millionth of the range (the runs refine it)."""
    lo, hi = 0.0, top
    if _expected(rf, hi, c, ny, nx) >= n:
        return hi
    if _expected(rf, lo, c, ny, nx) <= n:
        return lo
    for _ in range(20):
        mid = (lo + hi) / 2
        if _expected(rf, mid, c, ny, nx) > n:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


def _sample(
    r: NDArray[np.float64], allowed: NDArray[np.bool_], calib_mask: NDArray[np.bool_],
    want: int, seed: int, k: int,
) -> Tuple[NDArray[np.bool_], float]:
    """Exactly ``want`` sampled pixels and the slope found over [0, max(nx, ny)] (sigpy's
    range): the slope whose run holds within ``WINDOW`` of ``want``. The first trial aims
    by the expected count (``_expected``) with ``FIRST_AIM``; later trials by its constant
    refitted to the nearest run, and once runs above and below are known, by a safeguarded
    secant (Illinois) on the logarithm of the count. The count is then made exact by
    ``_exact``."""
    ny, nx = r.shape
    free = allowed & ~calib_mask
    rf = r[free]
    need = want - int(calib_mask.sum())
    top = float(max(nx, ny))

    def run(s: float) -> Tuple[float, NDArray[np.bool_], float]:
        m = _trial(r, s, allowed, calib_mask, seed, k)
        return s, m, math.log(max(int(m.sum()), 1)) - math.log(want)

    c = FIRST_AIM
    trials = [run(_model_slope(rf, c, need, top, ny, nx))]
    below: Optional[Tuple[float, float, NDArray[np.bool_]]] = None  # too few: (s, f, mask)
    above: Optional[Tuple[float, float, NDArray[np.bool_]]] = None  # too many
    side = 0
    for _ in range(MAX_TRIALS):
        for s, m, f in trials:
            if abs(f) <= math.log1p(WINDOW) or (f > 0 and s >= top) or (f < 0 and s <= 0):
                return _exact(m, r, s, c, allowed, calib_mask, want, seed), s
            if f > 0 and (above is None or s > above[0]):
                if side == 1 and below is not None:
                    below = (below[0], below[1] / 2, below[2])
                above, side = (s, f, m), 1
            elif f < 0 and (below is None or s < below[0]):
                if side == -1 and above is not None:
                    above = (above[0], above[1] / 2, above[2])
                below, side = (s, f, m), -1
        # The law's constant from the nearest run so far.
        s, m, _ = trials[0]
        model = _expected(rf, s, c, ny, nx)
        got = int((m & free).sum())
        if got > 0 and model > 0:
            c *= got / model
        if above is not None and below is not None:
            (s0, f0, _), (s1, f1, _) = above, below
            s = s1 - f1 * (s1 - s0) / (f1 - f0)
            s = min(max(s, s0 + 0.05 * (s1 - s0)), s1 - 0.05 * (s1 - s0))
        else:
            s = _model_slope(rf, c, need, top, ny, nx)
            if above is not None and s <= above[0]:
                s = min(top, 2 * above[0] + 1)
            if below is not None and s >= below[0]:
                s = below[0] / 2
        trials = [run(s)]
    # The nearest run above the count (thinned), else the densest below it.
    near = above if above is not None else below
    assert near is not None
    return _exact(near[2], r, near[0], c, allowed, calib_mask, want, seed), near[0]


def _exact(mask: NDArray[np.bool_], r: NDArray[np.float64], slope: float, c: float,
           allowed: NDArray[np.bool_], calib_mask: NDArray[np.bool_], want: int, seed: int
           ) -> NDArray[np.bool_]:
    """``mask`` with exactly ``want`` pixels: a surplus removed uniformly at random outside
    the calibration region (the density keeps its profile), a shortfall added among the
    free pixels with the probability of the expected density there (``_expected``'s law)."""
    ny, nx = r.shape
    mask = mask.copy()
    got = int(mask.sum())
    rng = np.random.default_rng(seed)
    if got > want:
        movable = np.flatnonzero((mask & ~calib_mask).ravel())
        mask.ravel()[rng.choice(movable, size=got - want, replace=False)] = False
    elif got < want:
        spare = np.flatnonzero((allowed & ~mask).ravel())
        rx, ry = _radii(r, slope, ny, nx)
        weight = np.minimum(1.0, c / (rx * ry)).ravel()[spare]
        p = weight / weight.sum() if weight.sum() > 0 else None
        mask.ravel()[rng.choice(spare, size=min(want - got, len(spare)), replace=False,
                                p=p)] = True
    return mask


def _density(
    r: NDArray[np.float64], slope: float, allowed: NDArray[np.bool_],
    calib_mask: NDArray[np.bool_], mask: NDArray[np.bool_],
) -> NDArray[np.float64]:
    """The expected share of each pixel that is sampled: ``c / (rx ry)`` under the slope's
    radii (a Poisson-disk set's count goes as the inverse of the area its ellipses cover),
    capped at 1, with ``c`` chosen so that the sum over the pixels that may be sampled
    equals the mask's count there; 1 in the calibration region, 0 where cropped."""
    ny, nx = r.shape
    rx, ry = _radii(r, slope, ny, nx)
    law = 1.0 / (rx * ry)
    n = float(mask[allowed].sum())
    lo, hi = 0.0, 1.0
    while np.minimum(1.0, hi * law[allowed]).sum() < n and hi < 1e12:
        hi *= 2
    for _ in range(60):
        c = (lo + hi) / 2
        if np.minimum(1.0, c * law[allowed]).sum() < n:
            lo = c
        else:
            hi = c
    d = np.where(allowed, np.minimum(1.0, hi * law), 0.0)
    d[calib_mask] = 1.0
    out: NDArray[np.float64] = d
    return out

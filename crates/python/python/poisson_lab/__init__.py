"""Blue-noise (Poisson-disk) sampling in any dimension, over the poisson-lab Rust core.

>>> import poisson_lab
>>> pts = poisson_lab.generate(2, radius=0.05, seed=1)
>>> pts.shape[1], pts.dtype
(2, dtype('float64'))

``generate`` returns an ``(n, dim)`` float64 array; ``stats`` and ``spectrum`` return the
dicts that ``poisson-lab stats --json`` and ``poisson-lab spectrum --json`` print;
``poisson_lab.qmc.PoissonDisk`` is a drop-in for ``scipy.stats.qmc.PoissonDisk``. Every call
releases the GIL while it works, raises ``ValueError`` with the library's message for bad
input, and stops on Ctrl-C (``KeyboardInterrupt``).
"""

from __future__ import annotations

import json

import numpy as np

from . import _core
from . import qmc

__all__ = ["generate", "stats", "spectrum", "blue_noise", "mask_spectrum", "qmc", "MAX_DIM"]

MAX_DIM = _core.MAX_DIM


def _bounds(bounds, dim):
    """``None``, one ``(min, max)`` pair for every axis, or one pair per axis."""
    if bounds is None:
        return None
    b = np.asarray(bounds, dtype=np.float64)
    if b.shape == (2,):
        b = np.broadcast_to(b, (dim, 2))
    if b.ndim != 2 or b.shape[1] != 2:
        raise ValueError(
            f"bounds must be one (min, max) pair or one per axis, got shape {b.shape}"
        )
    return [(float(lo), float(hi)) for lo, hi in b]


def _seed(seed):
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)):
        raise ValueError(f"seed must be an integer, got {seed!r}")
    return int(seed) % (1 << 64)


def generate(
    dim,
    radius=None,
    *,
    count=None,
    k=30,
    seed=0,
    shape="box",
    bounds=None,
    periodic=False,
    algorithm=None,
    threads=None,
    progressive=False,
    device="cpu",
    adapter=None,
):
    """A Poisson-disk set: no two points closer than ``radius``.

    Parameters
    ----------
    dim : int
        Dimension, 1 to ``MAX_DIM``.
    radius : float
        The minimum distance.
    count : int, optional
        Exactly this many points, in place of ``radius``: the radius is searched and the
        surplus removed by weighted sample elimination (the CLI's ``--count``).
    k : int
        Candidates per active sample (Bridson's k).
    seed : int
        The same seed gives the same points on every platform.
    shape : {"box", "ball"}
        The box of the bounds, or the ball inscribed in it.
    bounds : (min, max) or sequence of them, optional
        Per axis; default ``(0, 1)`` on every axis.
    periodic : bool
        Every axis periodic (boxes only).
    algorithm : {"bridson", "surface", "dart", "maximal", "phases"}, optional
        The candidate scheme (maximal: up to 4D, no gap left; phases: exact and maximal on an
        integer lattice, boxes in 1 to 3D, the GPU's algorithm); default ``"bridson"``, or
        ``"surface"`` with ``count``.
    progressive : bool
        Order the points so that every prefix is well spread.
    threads : int, optional
        Threads (0 or None: every core); the points do not depend on it.
    device : {"cpu", "gpu"}
        ``"gpu"`` runs the phases algorithm on a GPU (implied), the same points as
        ``algorithm="phases"`` on the CPU; it needs a build with the ``gpu`` feature
        (``maturin develop --features gpu``).
    adapter : str, optional
        With ``device="gpu"``: the first adapter whose name contains it.

    Returns
    -------
    numpy.ndarray
        ``(n, dim)`` float64, in the order the samples were accepted.
    """
    if count is not None:
        if radius is not None:
            raise ValueError("count and radius are exclusive: give one")
        if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or count < 1:
            raise ValueError(f"count must be a whole number >= 1, got {count!r}")
    elif radius is None:
        raise ValueError("radius is required: the minimum distance, a number > 0 (or count)")
    # Without an algorithm the core picks the spacing's default (surface for a count).
    if threads is not None and (not isinstance(threads, (int, np.integer)) or threads < 0):
        raise ValueError(f"threads must be a whole number >= 0, got {threads!r}")
    if not isinstance(dim, (int, np.integer)) or isinstance(dim, bool):
        raise ValueError(f"dim must be an integer, got {dim!r}")
    if not isinstance(k, (int, np.integer)) or k < 1:
        raise ValueError(f"k must be at least 1, got {k!r}")
    if dim < 1:
        raise ValueError(f"dimension must be between 1 and {MAX_DIM}, got {dim}")
    return _core.generate(
        int(dim),
        None if radius is None else float(radius),
        int(k),
        _seed(seed),
        str(shape),
        _bounds(bounds, int(dim)),
        bool(periodic),
        None if algorithm is None else str(algorithm),
        None if count is None else int(count),
        bool(progressive),
        0 if threads is None else int(threads),
        str(device),
        None if adapter is None else str(adapter),
    )


def _points(points):
    a = np.ascontiguousarray(points, dtype=np.float64)
    if a.ndim == 1:
        a = a.reshape(-1, 1)
    if a.ndim != 2:
        raise ValueError(f"points must be an (n, dim) array, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError("points must be finite numbers")
    return a


def stats(points, radius, *, bounds=None, shape="box", periodic=False, probes=1_000_000):
    """The measures of ``poisson-lab stats --json`` for any ``(n, dim)`` point array.

    Returns a dict with ``count``, ``dim``, ``min_distance`` (exact), ``pairs_closer_than_radius``,
    ``rho``, ``uncovered_fraction``, ``uncovered_std_error``, ``probes`` and, in 2D,
    ``covering_radius`` (exact) and ``maximal``.
    """
    a = _points(points)
    if not isinstance(probes, (int, np.integer)) or probes < 0:
        raise ValueError(f"probes must be a whole number >= 0, got {probes!r}")
    text = _core.stats(
        a, float(radius), _bounds(bounds, a.shape[1]), str(shape), bool(periodic), int(probes)
    )
    return json.loads(text)


def spectrum(
    points,
    radius=None,
    *,
    bounds=None,
    shape="box",
    periodic=False,
    frequencies=None,
    gpu=False,
):
    """The measures of ``poisson-lab spectrum --json`` for one ``(n, 2)`` array or a list of
    them (averaged): radial power (white noise = 1), anisotropy in dB, effective Nyquist
    frequency and oscillation, frequencies in cycles per unit length. Bounded domains are
    analysed in Hann-windowed crops inside them. ``gpu=True`` uses the GPU (CPU twin by
    default; the numbers agree), in a package built with the ``gpu`` feature
    (``maturin develop --features gpu``); other builds raise ValueError for it.
    """
    sets = points if isinstance(points, (list, tuple)) else [points]
    arrays = [_points(s) for s in sets]
    if shape not in ("box", "ball"):
        raise ValueError(f"shape must be box or ball, got {shape!r}")
    b = _bounds(bounds, 2)
    if b is not None and len(b) != 2:
        raise ValueError(f"bounds must give 2 axes for a spectrum, got {len(b)}")
    if frequencies is not None and (
        not isinstance(frequencies, (int, np.integer)) or frequencies < 0
    ):
        raise ValueError(f"frequencies must be even and between 2 and 4096, got {frequencies!r}")
    text = _core.spectrum(
        arrays,
        None if radius is None else float(radius),
        None if b is None else (b[0], b[1]),
        shape == "ball",
        bool(periodic),
        None if frequencies is None else int(frequencies),
        bool(gpu),
    )
    return json.loads(text)


def blue_noise(shape, *, kind="void-cluster", sigma=None, time_sigma=None, seed=0,
               output="float", threads=1, values="scalar", sweeps=16):
    """A blue-noise mask (``poisson-lab noise``): void-and-cluster over every axis of
    ``shape`` (1 to 3 axes, NumPy order: ``(h, w)``, ``(d, h, w)``), or ``kind="stbn"``, a
    spatiotemporal mask of shape ``(t, h, w)`` (each slice blue, each pixel blue over t).
    Toroidal, so it tiles. ``sigma`` is the kernel's width in pixels (default 1.5, Ulichney's),
    ``time_sigma`` the temporal one of an stbn mask (default 1.5).

    ``output="float"`` (default) gives float32 thresholds rank / n in [0, 1);
    ``output="ranks"`` the exact ranks as uint32, a permutation of 0..n-1. The mask is the
    same for any ``threads``.

    ``values="unit2"`` or ``"unit3"`` gives a unit-vector mask instead: float32 of shape
    ``shape + (2,)`` or ``shape + (3,)``, a unit vector a pixel arranged by blue-noise dithered
    sampling's energy with ``sweeps`` swap trials a pixel (``output`` does not apply).
    """
    if isinstance(shape, (int, np.integer)):
        shape = (int(shape),)
    try:
        dims = tuple(int(s) for s in shape)
    except TypeError:
        raise ValueError(f"shape must be a tuple of 1 to 3 whole numbers, got {shape!r}") from None
    if any(not isinstance(s, (int, np.integer)) or s < 1 for s in shape):
        raise ValueError(f"shape must be whole numbers >= 1, got {shape!r}")
    if values not in ("scalar", "unit2", "unit3"):
        raise ValueError(f"values must be 'scalar', 'unit2' or 'unit3', got {values!r}")
    if values != "scalar":
        if not isinstance(sweeps, (int, np.integer)) or sweeps < 0:
            raise ValueError(f"sweeps must be a whole number >= 0, got {sweeps!r}")
        return _core.blue_noise_vectors(
            list(dims), str(kind),
            None if sigma is None else float(sigma),
            None if time_sigma is None else float(time_sigma),
            _seed(seed), 2 if values == "unit2" else 3, int(sweeps),
        )
    if output not in ("float", "ranks"):
        raise ValueError(f"output must be 'float' or 'ranks', got {output!r}")
    if not isinstance(threads, (int, np.integer)) or threads < 1:
        raise ValueError(f"threads must be a whole number >= 1, got {threads!r}")
    ranks = _core.blue_noise(
        list(dims),
        str(kind),
        None if sigma is None else float(sigma),
        None if time_sigma is None else float(time_sigma),
        _seed(seed),
        int(threads),
    )
    if output == "ranks":
        return ranks
    return (ranks.astype(np.float64) / ranks.size).astype(np.float32)


def mask_spectrum(mask, levels=(0.05, 0.25, 0.5)):
    """The measures of ``poisson-lab spectrum --mask`` for a mask array (any values: pixels
    are ranked by value, ties by position): for each level t, the periodogram of the pattern
    of the ``round(t * n)`` lowest pixels on the torus (white noise 1), its mean over the low
    band (0 < |f| < 0.35 f0, f0 = (min(t, 1 - t))^(1/D) cycles per pixel) and the radial
    profile in rings of one cycle per tile. Returns a list of dicts with ``level``, ``ones``,
    ``low_band`` and ``radial``.
    """
    a = np.asarray(mask)
    if a.ndim < 1 or a.ndim > 3 or a.size == 0:
        raise ValueError(f"mask must be an array of 1 to 3 axes, got shape {a.shape}")
    order = np.argsort(a.ravel(), kind="stable")
    ranks = np.empty(a.size, dtype=np.uint32)
    ranks[order] = np.arange(a.size, dtype=np.uint32)
    out = _core.mask_spectrum(list(a.shape), ranks.tolist(), [float(t) for t in levels])
    return [dict(level=l, ones=o, low_band=b, radial=r) for (l, o, b, r) in out]

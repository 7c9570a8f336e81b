"""A drop-in for ``scipy.stats.qmc.PoissonDisk`` over the poisson-lab core.

``PoissonDisk`` takes scipy's arguments and behaves as scipy's ``QMCEngine``: ``random(n)``
continues the same set, ``fill_space()`` fills the domain, ``reset()`` gives the same samples
again, ``integers`` maps samples to integers, ``num_generated`` counts them. It is exact in
every dimension (no pair closer than ``radius``) and far faster. ``optimization="lloyd"`` in
2D and 3D is poisson-lab's Lloyd relaxation (exact Voronoi cells clipped to the bounds); scipy
is needed only for ``"random-cd"`` and Lloyd in other dimensions (its own optimisers are used).

Differences from scipy, on purpose: dimensions above ``poisson_lab.MAX_DIM`` (12) are
refused; the samples come from poisson-lab's generator, so a given seed gives other points
than scipy's (the same seed always gives the same points here).
"""

from __future__ import annotations

from typing import Any, Callable, Optional, Tuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core

__all__ = ["PoissonDisk"]

_HYPERSPHERE = {"volume": "bridson", "surface": "surface"}
_OPTIMIZERS = ("random-cd", "lloyd")


def _validate_bounds(
    l_bounds: ArrayLike, u_bounds: ArrayLike, d: int
) -> Tuple[NDArray[np.float64], NDArray[np.float64]]:
    """scipy's bounds validation, with scipy's messages."""
    try:
        lower = np.broadcast_to(l_bounds, d)
        upper = np.broadcast_to(u_bounds, d)
    except ValueError as exc:
        msg = (
            "'l_bounds' and 'u_bounds' must be broadcastable and respect"
            " the sample dimension"
        )
        raise ValueError(msg) from exc
    if not np.all(lower < upper):
        raise ValueError("Bounds are not consistent 'l_bounds' < 'u_bounds'")
    return lower.astype(np.float64), upper.astype(np.float64)


def _seed_of(rng: Any) -> int:
    """A 64-bit seed from scipy's ``rng`` argument: None (fresh entropy), an integer, a
    numpy ``Generator`` or ``RandomState`` (one draw is consumed, so engines made one after
    another from the same generator differ)."""
    if rng is None:
        return int(np.random.default_rng().integers(0, 2**63, dtype=np.int64))
    if isinstance(rng, (bool, np.bool_)):
        raise ValueError(f"rng must be None, an integer or a numpy Generator, got {rng!r}")
    if isinstance(rng, (int, np.integer)):
        return int(rng) % (1 << 64)
    if isinstance(rng, np.random.Generator):
        return int(rng.integers(0, 2**63, dtype=np.int64))
    if isinstance(rng, np.random.RandomState):
        return int(rng.randint(0, 2**63 - 1, dtype=np.int64))
    raise ValueError(f"rng must be None, an integer or a numpy Generator, got {rng!r}")


#: Lloyd iterations a round; rounds run until the points' root-mean-square move in one is under
#: ``LLOYD_SETTLED`` of the mean spacing, at most ``LLOYD_ROUNDS`` of them. scipy's ten over-relaxed iterations, run
#: by our exact cells, spread a compact patch of Bridson's first samples too little to raise
#: its least distance (0.0507 against 0.0567 in scipy's ``test_optimizers``); run to rest,
#: Lloyd's relaxation does (0.10 after 100 iterations).
LLOYD_ITERATIONS = 10
#: See ``LLOYD_ITERATIONS``.
LLOYD_SETTLED = 0.02
#: See ``LLOYD_ITERATIONS``.
LLOYD_ROUNDS = 100


def _lloyd(
    lower: NDArray[np.float64], upper: NDArray[np.float64]
) -> Callable[[NDArray[np.float64]], NDArray[np.float64]]:
    """poisson-lab's Lloyd relaxation of a batch in the box ``[lower, upper]`` (walls)."""
    bounds = [(float(lo), float(hi)) for lo, hi in zip(lower, upper)]

    def relax(sample: NDArray[np.float64]) -> NDArray[np.float64]:
        out = np.ascontiguousarray(sample, dtype=np.float64)
        n, d = out.shape
        spacing = float(np.prod(upper - lower) / max(n, 1)) ** (1.0 / d)
        for _ in range(LLOYD_ROUNDS):
            moved: NDArray[np.float64] = _core.relax(
                out, bounds, [], "lloyd", LLOYD_ITERATIONS, 1.0, 0.3, None, 0, "cpu", None
            )
            step = float(np.sqrt(((moved - out) ** 2).sum(axis=1).mean())) if n else 0.0
            out = moved
            if step < LLOYD_SETTLED * spacing:
                break
        return out

    return relax


def _optimizer(
    optimization: Optional[str],
    seed: int,
    d: int,
    lower: NDArray[np.float64],
    upper: NDArray[np.float64],
) -> Optional[Callable[..., Any]]:
    """The optimiser for ``optimization`` (ours for Lloyd in 2D and 3D, else scipy's), or
    None."""
    if optimization is None:
        return None
    name = str(optimization).lower()
    if name not in _OPTIMIZERS:
        raise ValueError(
            f"{optimization!r} is not a valid optimization method. It must be one of"
            f" {set(_OPTIMIZERS)!r}"
        )
    if name == "lloyd" and d in (2, 3):
        return _lloyd(lower, upper)
    try:
        from scipy.stats._qmc import _select_optimizer  # type: ignore[import-untyped]
    except ImportError as exc:
        raise ImportError(
            f"optimization={optimization!r} uses scipy's optimisers: install scipy"
            " (pip install scipy), or pass optimization=None"
        ) from exc
    config = {
        "n_nochange": 100,
        "n_iters": 10_000,
        "rng": np.random.default_rng(seed),
        "tol": 1e-5,
        "maxiter": 10,
        "qhull_options": None,
    }
    chosen: Callable[..., Any] = _select_optimizer(name, config)
    return chosen


class PoissonDisk:
    """Poisson disk sampling, as ``scipy.stats.qmc.PoissonDisk``.

    Parameters
    ----------
    d : int
        Dimension of the parameter space (0 to ``poisson_lab.MAX_DIM``).
    radius : float
        Minimal distance between samples, in the space of the bounds.
    hypersphere : {"volume", "surface"}
        Candidates in the shell r..2r (Bridson) or on the sphere of radius r (the surface
        variant).
    ncandidates : int
        Candidates per active sample.
    optimization : {None, "random-cd", "lloyd"}
        Applied to each batch: ``"lloyd"`` in 2D and 3D is poisson-lab's Lloyd relaxation
        (``LLOYD_ITERATIONS`` iterations, each point to the centroid of its Voronoi cell clipped
        to the bounds); the others are scipy's optimisers (scipy needed).
    rng, seed : None, int or numpy.random.Generator
        The randomness (``seed`` is scipy's legacy name for it).
    l_bounds, u_bounds : array_like, optional
        The box sampled; default the unit hypercube.
    """

    def __init__(
        self,
        d: int,
        *,
        radius: float = 0.05,
        hypersphere: str = "volume",
        ncandidates: int = 30,
        optimization: Optional[str] = None,
        rng: Any = None,
        l_bounds: Optional[ArrayLike] = None,
        u_bounds: Optional[ArrayLike] = None,
        seed: Any = None,
    ) -> None:
        if not np.issubdtype(type(d), np.integer) or d < 0:
            raise ValueError("d must be a non-negative integer value")
        self.d = int(d)
        try:
            algorithm = _HYPERSPHERE[hypersphere]
        except (KeyError, TypeError) as exc:
            raise ValueError(
                f"{hypersphere!r} is not a valid hypersphere sampling"
                f" method. It must be one of {set(_HYPERSPHERE)!r}"
            ) from exc
        if not np.issubdtype(type(ncandidates), np.integer) or ncandidates < 1:
            raise ValueError(f"ncandidates must be a positive integer, got {ncandidates!r}")
        self.radius = radius
        self.hypersphere = hypersphere
        self.ncandidates = int(ncandidates)
        self._seed = _seed_of(rng if rng is not None else seed)
        if u_bounds is None:
            u_bounds = np.ones(self.d)
        if l_bounds is None:
            l_bounds = np.zeros(self.d)
        self.l_bounds, self.u_bounds = _validate_bounds(l_bounds, u_bounds, self.d)
        self.optimization_method = _optimizer(
            optimization, self._seed, self.d, self.l_bounds, self.u_bounds
        )
        self._optimization = optimization
        self.num_generated = 0
        self._engine: Optional[_core.Engine] = None
        self._cube = True
        self._scale = 1.0
        if self.d > 0:
            extent = self.u_bounds - self.l_bounds
            # A hypercube is sampled as the unit cube, scaled: bounds then only shift and
            # scale the sample, as scipy's do. Any other box is sampled as it is.
            self._cube = bool(np.all(extent == extent[0]))
            if self._cube:
                self._scale = float(extent[0])
                unit_radius = float(radius) / self._scale
                bounds = [(0.0, 1.0)] * self.d
            else:
                unit_radius = float(radius)
                bounds = [(float(lo), float(hi)) for lo, hi in zip(self.l_bounds, self.u_bounds)]
            self._engine = _core.Engine(
                self.d, unit_radius, self.ncandidates, self._seed, algorithm, bounds
            )

    def _take(self, n: int) -> NDArray[np.float64]:
        assert self._engine is not None
        sample = self._engine.take(int(n))
        if self._cube:
            sample = sample * self._scale + self.l_bounds
        return sample

    def random(self, n: int = 1, *, workers: int = 1) -> NDArray[np.float64]:
        """Up to ``n`` more samples of the same set in ``[l_bounds, u_bounds]`` (fewer once
        the space is full), as an ``(m, d)`` array."""
        if not np.issubdtype(type(n), np.integer) or n < 0:
            raise ValueError(f"n must be a non-negative integer, got {n!r}")
        if n == 0 or self.d == 0:
            return np.empty((int(n), self.d))
        sample = self._take(n)
        if self.optimization_method is not None and len(sample):
            sample = self.optimization_method(sample)
        self.num_generated += len(sample)
        return sample

    def fill_space(self) -> NDArray[np.float64]:
        """Every remaining sample, until no point of the space can take one more."""
        if self.d == 0:
            return np.empty((0, 0))
        parts = []
        while True:
            part = self._take(1 << 16)
            parts.append(part)
            if len(part) < 1 << 16:
                break
        sample = np.concatenate(parts, axis=0)
        # As scipy's (its fill_space is random(inf)): the optimiser sees the whole set.
        if self.optimization_method is not None and len(sample):
            sample = self.optimization_method(sample)
        self.num_generated += len(sample)
        return sample

    def reset(self) -> PoissonDisk:
        """Back to the base state: the same samples again."""
        if self._engine is not None:
            self._engine.reset()
        self.num_generated = 0
        return self

    def fast_forward(self, n: int) -> PoissonDisk:
        """Skip ``n`` samples."""
        self.random(n)
        return self

    def integers(
        self,
        l_bounds: ArrayLike,
        *,
        u_bounds: Optional[ArrayLike] = None,
        n: int = 1,
        endpoint: bool = False,
        workers: int = 1,
    ) -> NDArray[np.int64]:
        """``n`` integer points from ``l_bounds`` (inclusive) to ``u_bounds`` (exclusive,
        inclusive with ``endpoint``), as scipy's ``QMCEngine.integers``: the unit sample
        scaled, then floored."""
        if u_bounds is None:
            u_bounds = l_bounds
            l_bounds = 0
        u_bounds = np.atleast_1d(u_bounds)
        l_bounds = np.atleast_1d(l_bounds)
        if endpoint:
            u_bounds = u_bounds + 1
        if not np.issubdtype(l_bounds.dtype, np.integer) or not np.issubdtype(
            u_bounds.dtype, np.integer
        ):
            raise ValueError(
                "'u_bounds' and 'l_bounds' must be integers or array-like of integers"
            )
        sample = self.random(n=n)
        # To the unit cube of the engine's bounds, then to the integer bounds.
        unit = (sample - self.l_bounds) / (self.u_bounds - self.l_bounds)
        lo, hi = _validate_bounds(l_bounds, u_bounds, self.d)
        return np.floor(unit * (hi - lo) + lo).astype(np.int64)

"""Stipples and tours for pen plotters (issue 47), as the CLI makes them (the same bytes):
``stipple`` (``poisson-lab stipple``), ``tour`` (``--order tour``) and ``pen_up_length``
(``stats --tour``)."""

from __future__ import annotations

from typing import Optional, Tuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core, _picture
from ._args import DensityArg, _picture_of

METHODS = ("capacity", "lloyd", "curve")
DEFAULT_ITERATIONS = 40


def stipple(
    picture: DensityArg,
    count: int,
    *,
    method: str = "capacity",
    iterations: int = DEFAULT_ITERATIONS,
    gamma: float = 1.0,
    bounds: Optional[Tuple[Tuple[float, float], Tuple[float, float]]] = None,
    threads: Optional[int] = None,
    return_tone: bool = False,
) -> "NDArray[np.float64] | Tuple[NDArray[np.float64], NDArray[np.float64]]":
    """Exactly ``count`` stipples whose ink follows ``picture``'s tone: an ``(count, 2)``
    array (y up, the picture's row 0 at the top), as ``poisson-lab stipple`` makes them.

    ``picture`` is what ``density=`` takes (a path, bytes, a PIL image or an array of values
    in [0, 1]); dark is ink. ``method``: ``"capacity"`` (every dot's cell holds about the
    same darkness), ``"lloyd"`` (weighted Voronoi stippling) or ``"curve"`` (the start
    alone). ``bounds`` default to the picture's aspect with the longer side ``(0, 1)``. With
    ``return_tone``, also each dot's darkness (for dot sizes)."""
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or count < 1:
        raise ValueError(f"count must be a whole number >= 1, got {count!r}")
    values = _picture.from_file(picture) if isinstance(picture, str) else _picture_of(picture)
    h, w = values.shape
    if bounds is None:
        side = max(w, h)
        bounds = ((0.0, w / side), (0.0, h / side))
    points, tone = _core.stipple(
        values, int(count), bounds, 0 if method == "curve" else int(iterations), float(gamma),
        0 if threads is None else int(threads), method == "capacity")
    return (points, tone) if return_tone else points


def tour(points: ArrayLike, *, threads: Optional[int] = None) -> NDArray[np.int64]:
    """The order of a short pen path through ``points`` (``(n, d)``): their indices, as
    ``--order tour`` writes them (``points[tour(points)]`` is the toured set)."""
    p = np.ascontiguousarray(points, dtype=np.float64)
    if p.ndim != 2:
        raise ValueError(f"points must be an (n, d) array, got shape {p.shape}")
    return _core.tour(p, 0 if threads is None else int(threads))


def pen_up_length(points: ArrayLike) -> float:
    """The length of the path through ``points`` in their order (each to the next): what a
    plotter travels with the pen up between dots, as ``stats --tour`` prints it."""
    p = np.ascontiguousarray(points, dtype=np.float64)
    if p.ndim != 2:
        raise ValueError(f"points must be an (n, d) array, got shape {p.shape}")
    return float(_core.pen_up_length(p))

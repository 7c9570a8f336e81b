"""Several classes at once (Wei's multi-class blue noise): ``generate(..., classes=[...])``
and ``stats(..., classes=ids)`` read their class arguments here, as the CLI's ``--classes``,
``--class-rule``, ``--class-count`` and ``--class-density`` flags."""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _args

ClassRule = Union[str, ArrayLike]


def spec(
    classes: Sequence[float],
    dim: int,
    box: List[Tuple[float, float]],
    rule: ClassRule = "optimal",
    count: Optional[Sequence[int]] = None,
    density: Optional[Sequence[Any]] = None,
    density_min: float = 0.5,
) -> Tuple[Dict[str, Any], List[Optional[NDArray[np.float64]]]]:
    """The dict ``_core`` reads the classes from, and each class's density picture."""
    if isinstance(classes, (str, bytes)) or not hasattr(classes, "__len__"):
        raise ValueError(f"classes must be a sequence of radii, one a class, got {classes!r}")
    radii = [_args.number(r, "classes") for r in classes]
    name: Optional[str] = None
    matrix: Optional[List[List[float]]] = None
    if isinstance(rule, str):
        name = rule
    else:
        m = np.asarray(rule, dtype=np.float64)
        if m.ndim != 2:
            raise ValueError(f"class_rule: a matrix must be 2D, got shape {m.shape}")
        matrix = m.tolist()
    counts = None
    if count is not None:
        counts = [_args.whole(n, "class_count", 1) for n in count]
    gradients: List[Optional[int]] = []
    pictures: List[Optional[NDArray[np.float64]]] = []
    if density is not None:
        lo = _args.number(density_min, "class_density_min")
        if not 0.0 < lo <= 1.0:
            raise ValueError(f"class_density_min must be in (0, 1], got {lo}")
        for one in density:
            if one is None:
                gradients.append(None)
                pictures.append(None)
                continue
            picture, gradient, _, _ = _args.density(one, dim, box, lo, 1.0)
            if picture is None and gradient is None:
                raise ValueError(f"class_density: each is a picture, 'gradient[:AXIS]' or "
                                 f"None, got {one!r}")
            gradients.append(gradient)
            pictures.append(picture)
    return {
        "radii": radii,
        "rule": name,
        "matrix": matrix,
        "counts": counts,
        "gradients": gradients,
        "density_min": float(density_min),
    }, pictures


def ids(value: ArrayLike, n: int) -> NDArray[np.uint32]:
    """One class id a point, whole numbers >= 0."""
    a = np.asarray(value)
    if a.ndim != 1 or len(a) != n:
        raise ValueError(f"classes must be one class id a point ({n}), got shape {a.shape}")
    if len(a) and (not np.all(np.isfinite(a)) or np.any(a < 0) or np.any(a != np.floor(a))):
        raise ValueError("classes must be whole numbers >= 0")
    return np.ascontiguousarray(a.astype(np.uint32))


def placed(initial: Any, dim: int) -> Optional[Tuple[NDArray[np.float64], NDArray[np.uint32]]]:
    """``initial`` with classes: ``None``, or a pair of ``(m, dim)`` points and their classes."""
    if initial is None:
        return None
    if not isinstance(initial, (tuple, list)) or len(initial) != 2:
        raise ValueError("initial with classes must be a pair: the (m, dim) points and their "
                         f"(m,) classes, got {type(initial).__name__}")
    points = _args.points(initial[0], "initial")
    if len(points) and points.shape[1] != dim:
        raise ValueError(f"initial must be an (m, {dim}) array for dim {dim}, got shape "
                         f"{points.shape}")
    return np.ascontiguousarray(points.reshape(-1, dim)), ids(initial[1], len(points))


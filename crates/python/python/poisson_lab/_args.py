"""The arguments of ``generate`` and ``stats`` checked and turned into what ``_core`` takes:
one dict for the set's description, a picture of values for a density, an array of points
already placed. Every bad value raises ``ValueError`` naming the argument."""

from __future__ import annotations

import json
import warnings
import math
import os
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, TypedDict, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core, _picture

Bounds = Union[Tuple[float, float], Sequence[Tuple[float, float]], ArrayLike]
Radius = Union[float, Sequence[float], ArrayLike]
# ``True`` (every axis), ``False`` (none) or one bool per axis.
Periodic = Union[bool, Sequence[bool]]
Field = Callable[[NDArray[np.float64]], ArrayLike]
DensityArg = Union[str, "os.PathLike[str]", bytes, ArrayLike, Field, Any]
# A measure's value, as `poisson-lab stats --json` writes it: numbers, flags, lists, objects.
Json = Union[None, bool, int, float, str, List["Json"], Dict[str, "Json"]]

# The defaults the signatures show, from the core (where the CLI's come from too).
DEFAULT_K: int = int(_core.DEFAULT_K)
DEFAULT_GAMMA: float = float(_core.DEFAULT_GAMMA)


class DomainSpec(TypedDict):
    """Where a set lies: ``shape`` (box, ball or polygon), per-axis ``bounds`` (None: 0 to 1),
    the ``periodic`` axes (numbered from 0), and the ``polygon`` as GeoJSON text."""

    shape: str
    bounds: Optional[List[Tuple[float, float]]]
    periodic: List[int]
    polygon: Optional[str]


class FieldSpec(TypedDict):
    """A radius field's map: the ``gradient`` axis (None: a picture or no field), the radii
    where the value is 0 and 1, the exponent and whether light is dense."""

    gradient: Optional[int]
    rmin: Optional[float]
    rmax: Optional[float]
    gamma: float
    invert: bool


class SurfaceSpec(TypedDict, total=False):
    """The densities of a surface that a run's spacing cannot say (``_core.sample_mesh``)."""

    curvature: bool
    picture: NDArray[np.float64]
    uvs: NDArray[np.float64]
    face_weights: NDArray[np.float64]


class RunSpec(TypedDict):
    """One run's description, as ``_core`` reads it (``src/sample.rs``'s ``Spec``): built by
    ``spec`` alone, which ``generate``, ``stats`` and ``dask.generate`` forward to."""

    dim: int
    radius: Optional[float]
    axis_radii: Optional[List[float]]
    count: Optional[int]
    k: int
    seed: int
    algorithm: Optional[str]
    progressive: bool
    stable: bool
    threads: int
    tile_size: Optional[int]
    domain: DomainSpec
    field: FieldSpec


# A callable density is sampled on a grid of pixel centres: this many pixels a axis at most,
# and at least two a radius (rmin / 2 apart), before the core reads it as a picture.
MAX_FIELD_PIXELS = 2048
# Points a call of a callable density: it is called in batches of at most this many rows.
FIELD_BATCH = 65536


def whole(value: Any, name: str, least: int = 0) -> int:
    """``value`` as an ``int`` >= ``least`` (bools refused)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"{name} must be a whole number >= {least}, got {value!r}")
    if value < least:
        raise ValueError(f"{name} must be a whole number >= {least}, got {value!r}")
    return int(value)


def number(value: Any, name: str) -> float:
    """``value`` as a ``float`` (any real number; the core checks its range)."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be a number, got {value!r}")
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None


def seed(value: Any) -> int:
    """A seed, a whole number from 0 to 2^64 - 1 (the CLI's ``--seed``)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"seed must be an integer, got {value!r}")
    if not 0 <= int(value) < (1 << 64):
        raise ValueError(f"seed must be from 0 to 2**64 - 1, got {int(value)}")
    return int(value)


def bounds(value: Optional[Bounds], dim: int) -> Optional[List[Tuple[float, float]]]:
    """``None``, one ``(min, max)`` pair for every axis, or one pair per axis."""
    if value is None:
        return None
    try:
        b = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"bounds must be (min, max) pairs of numbers, got {value!r}") from None
    if b.shape == (2,):
        b = np.broadcast_to(b, (dim, 2))
    if b.ndim != 2 or b.shape[1] != 2:
        raise ValueError(
            f"bounds must be one (min, max) pair or one per axis, got shape {b.shape}"
        )
    return [(float(lo), float(hi)) for lo, hi in b]


def periodic(value: Periodic, dim: int) -> List[int]:
    """The periodic axes: every one for ``True``, none for ``False``, or those whose bool is
    true in a sequence of one bool per axis (the CLI's ``--periodic`` and ``--periodic 0,2``)."""
    if isinstance(value, (bool, np.bool_)):
        return list(range(dim)) if value else []
    try:
        flags = np.asarray(value)
    except (TypeError, ValueError):
        flags = np.asarray(None)
    if flags.shape != (dim,) or flags.dtype != np.bool_:
        raise ValueError(
            f"periodic must be True, False or one bool per axis ({dim} for dim {dim}), "
            f"got {value!r}"
        )
    return [int(i) for i in np.flatnonzero(flags)]


def default_bounds(a: NDArray[np.float64]) -> List[Tuple[float, float]]:
    """``stats``' bounds when none are given, as the CLI's ``stats`` of a ``.npy`` file: the
    unit box when every point lies in it, else the points' bounding box, with a warning."""
    lo, hi = a.min(axis=0), a.max(axis=0)
    if np.all(lo >= 0.0) and np.all(hi <= 1.0):
        return [(0.0, 1.0)] * a.shape[1]
    widest = float(np.max(hi - lo))
    grow = widest if widest > 0.0 else 1.0
    box = [(float(l), float(h) if h > l else float(l) + grow) for l, h in zip(lo, hi)]
    span = ",".join(f"{l:g}:{h:g}" for l, h in zip(lo, hi))
    warnings.warn(
        f"the points lie outside 0:1 (they span {span}) and no bounds were given; measuring "
        "in their bounding box (give bounds= to choose)", stacklevel=3)
    return box


def points(value: ArrayLike, name: str = "points") -> NDArray[np.float64]:
    """A C-contiguous, aligned ``(n, d)`` float64 array of finite numbers (a 1-D array is one
    column): what the core reads in place (an unpickled array may be unaligned)."""
    try:
        a = np.require(np.asarray(value, dtype=np.float64), requirements=["C", "A"])
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be an (n, dim) array of numbers") from None
    if a.ndim == 1:
        a = a.reshape(-1, 1)
    if a.ndim != 2:
        raise ValueError(f"{name} must be an (n, dim) array, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite numbers")
    return a


def polygon(value: Any) -> Optional[str]:
    """GeoJSON text from a mapping, an object with ``__geo_interface__`` or GeoJSON text."""
    if value is None:
        return None
    if hasattr(value, "__geo_interface__"):
        value = value.__geo_interface__
    if isinstance(value, str):
        return value
    if isinstance(value, Mapping):
        try:
            return json.dumps(value, default=_plain)
        except (TypeError, ValueError) as e:
            raise ValueError(f"polygon: not a GeoJSON mapping: {e}") from None
    raise ValueError(
        "polygon must be a GeoJSON mapping (Polygon, MultiPolygon, Feature or "
        f"FeatureCollection), an object with __geo_interface__, or GeoJSON text; got {value!r}"
    )


def _plain(x: Any) -> Any:
    """numpy scalars and arrays inside a GeoJSON mapping, as JSON numbers and lists."""
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, np.generic):
        return x.item()
    raise TypeError(f"{type(x).__name__} is not a GeoJSON value")


def polygon_bounds(text: str) -> List[Tuple[float, float]]:
    """The bounding box of every position in GeoJSON text (the box a picture stretches over)."""
    try:
        data = json.loads(text)
    except ValueError as e:
        raise ValueError(f"polygon: is not valid GeoJSON: {e}") from None
    xs: List[float] = []
    ys: List[float] = []

    def walk(node: Any) -> None:
        if isinstance(node, dict):
            for key in ("coordinates", "geometry", "features", "geometries"):
                if key in node and node[key] is not None:
                    walk(node[key])
        elif isinstance(node, list):
            if len(node) >= 2 and all(isinstance(c, (int, float)) for c in node[:2]):
                xs.append(float(node[0]))
                ys.append(float(node[1]))
            else:
                for child in node:
                    walk(child)

    walk(data)
    if not xs:
        raise ValueError("polygon: has no positions")
    return [(min(xs), max(xs)), (min(ys), max(ys))]


def radius(value: Optional[Radius]) -> Tuple[Optional[float], Optional[List[float]]]:
    """One radius, or one per axis from a sequence (a sequence of one is one radius)."""
    if value is None:
        return None, None
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"radius must be a number or one per axis, got {value!r}")
    if isinstance(value, (int, float, np.integer, np.floating)):
        return float(value), None
    try:
        v = np.asarray(value, dtype=np.float64).ravel()
    except (TypeError, ValueError):
        raise ValueError(f"radius must be a number or one per axis, got {value!r}") from None
    if v.size == 0:
        raise ValueError("radius must be a number or one per axis, got an empty sequence")
    if v.size == 1:
        return float(v[0]), None
    return None, [float(x) for x in v]


def density(
    value: Optional[DensityArg],
    dim: int,
    box: List[Tuple[float, float]],
    rmin: Optional[float],
    rmax: Optional[float],
) -> Tuple[Optional[NDArray[np.float64]], Optional[int], Optional[float], Optional[float]]:
    """``(picture, gradient axis, rmin, rmax)`` for ``density=``: a picture of values in
    [0, 1] (row 0 at the top), a gradient's axis, and the radii (a callable's default to the
    smallest and largest it gives)."""
    if value is None:
        return None, None, rmin, rmax
    if isinstance(value, str):
        if value == "gradient":
            return None, 0, rmin, rmax
        if value.startswith("gradient:"):
            try:
                return None, whole(int(value[9:]), "density's gradient axis"), rmin, rmax
            except ValueError:
                pass
        if os.path.exists(value):
            return _picture.from_file(value), None, rmin, rmax
        raise ValueError(f"density must be a picture (a file's path, bytes, a PIL image or an "
                         f"array), a callable, 'gradient' or 'gradient:AXIS', got {value!r} "
                         f"(no such file)")
    if callable(value):
        if dim != 2:
            raise ValueError(
                f"density: a callable sets the density in 2D only, got dim {dim}; use "
                "density='gradient:AXIS' in other dimensions"
            )
        return _sampled(value, box, rmin, rmax)
    return _picture_of(value), None, rmin, rmax


def _picture_of(value: Any) -> NDArray[np.float64]:
    """A picture's values from a path, bytes, a PIL image or an array (``_picture``)."""
    if isinstance(value, (bytes, bytearray)):
        return _picture.from_bytes(bytes(value))
    if isinstance(value, os.PathLike):
        return _picture.from_file(value)
    if _picture.is_pil(value):
        return _picture.from_pil(value)
    return _picture.from_array(np.asarray(value))


def _sampled(
    f: Field, box: List[Tuple[float, float]], rmin: Optional[float], rmax: Optional[float]
) -> Tuple[NDArray[np.float64], None, float, float]:
    """A callable's radii at pixel centres over ``box``, as values through ``rmin..rmax``."""
    if rmin is None or rmax is None:
        coarse = _evaluate(f, box, 256, 256)
        lo, hi = float(coarse.min()), float(coarse.max())
        rmin = lo if rmin is None else rmin
        rmax = hi if rmax is None else rmax
    if not (math.isfinite(rmin) and rmin > 0):
        raise ValueError(f"rmin must be a finite number > 0, got {rmin}")
    (x0, x1), (y0, y1) = box
    w = min(MAX_FIELD_PIXELS, max(2, math.ceil(2 * (x1 - x0) / rmin)))
    h = min(MAX_FIELD_PIXELS, max(2, math.ceil(2 * (y1 - y0) / rmin)))
    r = _evaluate(f, box, w, h)
    span = rmax - rmin
    v = np.zeros_like(r) if span <= 0 else np.clip((r - rmin) / span, 0.0, 1.0)
    return np.ascontiguousarray(v), None, rmin, rmax


def _evaluate(f: Field, box: List[Tuple[float, float]], w: int, h: int) -> NDArray[np.float64]:
    """``f`` at the centres of a ``w x h`` picture over ``box`` (row 0 at the top), in batches."""
    (x0, x1), (y0, y1) = box
    xs = x0 + (np.arange(w) + 0.5) / w * (x1 - x0)
    ys = y1 - (np.arange(h) + 0.5) / h * (y1 - y0)
    gx, gy = np.meshgrid(xs, ys)
    p = np.stack([gx.ravel(), gy.ravel()], axis=1)
    out = np.empty(len(p))
    for i in range(0, len(p), FIELD_BATCH):
        batch = p[i:i + FIELD_BATCH]
        try:
            r = np.asarray(f(batch), dtype=np.float64).reshape(-1)
        except (TypeError, ValueError) as e:
            raise ValueError(f"density: the callable must return one radius a row: {e}") from None
        if r.shape != (len(batch),):
            raise ValueError(f"density: the callable must return an (m,) array of radii for "
                             f"an (m, 2) array, got {r.size} values for {len(batch)} rows")
        if not np.all(np.isfinite(r)) or np.any(r <= 0):
            raise ValueError("density: the callable must return finite radii > 0")
        out[i:i + len(batch)] = r
    return out.reshape(h, w)


def spec(
    dim: int,
    *,
    radius_: Optional[Radius] = None,
    count: Optional[int] = None,
    k: int = DEFAULT_K,
    seed_: int = 0,
    shape: str = "box",
    bounds_: Optional[Bounds] = None,
    periodic_: Periodic = False,
    algorithm: Optional[str] = None,
    progressive: bool = False,
    stable: bool = False,
    threads: Optional[int] = None,
    tile_size: Optional[int] = None,
    density_: Optional[DensityArg] = None,
    rmin: Optional[float] = None,
    rmax: Optional[float] = None,
    gamma: float = DEFAULT_GAMMA,
    invert: bool = False,
    polygon_: Any = None,
) -> Tuple[RunSpec, Optional[NDArray[np.float64]]]:
    """The dict ``_core`` reads a set's description from, and the density's picture."""
    dim = whole(dim, "dim")
    if dim < 1:
        raise ValueError(f"dimension must be between 1 and {_max_dim()}, got {dim}")
    r, axis_radii = radius(radius_)
    if count is not None:
        count = whole(count, "count", 1)
    if threads is not None:
        threads = whole(threads, "threads")
    if tile_size is not None:
        tile_size = whole(tile_size, "tile_size", 1)
    if algorithm is not None and not isinstance(algorithm, str):
        raise ValueError(f"algorithm must be a name, got {algorithm!r}")
    if not isinstance(shape, str):
        raise ValueError(f"shape must be box, ball or polygon, got {shape!r}")
    poly = polygon(polygon_)
    b = bounds(bounds_, dim)
    # The box a callable's picture covers (a polygon's bounding box replaces the bounds);
    # only a callable needs it.
    box = b or [(0.0, 1.0)] * dim
    if poly is not None and callable(density_):
        box = polygon_bounds(poly)
    lo = None if rmin is None else number(rmin, "rmin")
    hi = None if rmax is None else number(rmax, "rmax")
    picture, gradient, lo, hi = density(density_, dim, box, lo, hi)
    return {
        "dim": dim,
        "radius": r,
        "axis_radii": axis_radii,
        "count": count,
        "k": whole(k, "k", 1),
        "seed": seed(seed_),
        "algorithm": algorithm,
        "progressive": bool(progressive),
        "stable": bool(stable),
        "threads": 0 if threads is None else threads,
        "tile_size": tile_size,
        "domain": {"shape": shape, "bounds": b, "periodic": periodic(periodic_, dim),
                   "polygon": poly},
        "field": {
            "gradient": gradient,
            "rmin": lo,
            "rmax": hi,
            "gamma": number(gamma, "gamma"),
            "invert": bool(invert),
        },
    }, picture


def _max_dim() -> int:
    return int(_core.MAX_DIM)

"""Blue-noise (Poisson-disk) sampling in any dimension, over the poisson-lab Rust core.

>>> import poisson_lab
>>> pts = poisson_lab.generate(2, radius=0.05, seed=1)
>>> pts.shape[1], pts.dtype
(2, dtype('float64'))

``generate`` returns an ``(n, dim)`` float64 array; ``stats`` and ``spectrum`` return dicts
with the keys of ``poisson-lab stats --json`` and ``poisson-lab spectrum --json``;
``sample_mesh`` scatters on a triangle mesh (``read_mesh`` reads one, ``mesh_stats`` measures it);
``poisson_lab.qmc.PoissonDisk`` is a drop-in for ``scipy.stats.qmc.PoissonDisk``. Every call
releases the GIL while it works, raises ``ValueError`` with the library's message for bad
input, and stops on Ctrl-C (``KeyboardInterrupt``).
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _args, _classes, _core, mri, qmc
from ._args import DEFAULT_GAMMA, DEFAULT_K, Bounds, DensityArg, Json, Periodic, Radius, RunSpec
from .mesh import MeshData, mesh_stats, read_mesh, sample_mesh
from .plot import pen_up_length, stipple, tour

__all__ = [
    "generate", "relax", "stats", "spectrum", "blue_noise", "mask_spectrum", "sample_mesh",
    "mesh_stats", "read_mesh", "MeshData", "stipple", "tour", "pen_up_length",
    "mri", "qmc", "MAX_DIM", "__version__",
]

MAX_DIM: int = _core.MAX_DIM
__version__: str = _core.__version__


def generate(
    dim: int,
    radius: Optional[Radius] = None,
    *,
    count: Optional[int] = None,
    k: int = DEFAULT_K,
    seed: int = 0,
    shape: str = "box",
    bounds: Optional[Bounds] = None,
    periodic: Periodic = False,
    algorithm: Optional[str] = None,
    threads: Optional[int] = None,
    tile_size: Optional[int] = None,
    progressive: bool = False,
    density: Optional[DensityArg] = None,
    rmin: Optional[float] = None,
    rmax: Optional[float] = None,
    gamma: float = DEFAULT_GAMMA,
    invert: bool = False,
    initial: Optional[ArrayLike] = None,
    polygon: Any = None,
    device: str = "cpu",
    adapter: Optional[str] = None,
    iterations: Optional[int] = None,
    keep_radius: Union[None, bool, float] = None,
    classes: Optional[Sequence[float]] = None,
    class_rule: Any = "optimal",
    class_count: Optional[Sequence[int]] = None,
    class_density: Optional[Sequence[Any]] = None,
    class_density_min: float = 0.5,
    stable: bool = False,
) -> Any:
    """A Poisson-disk set: no two points closer than ``radius``.

    The same options give the same points as ``poisson-lab generate`` with the same flags.

    Parameters
    ----------
    dim : int
        Dimension, 1 to ``MAX_DIM``.
    radius : float or sequence of float
        The minimum distance; one value per axis makes the exclusion region an axis-aligned
        ellipsoid (the CLI's ``--radius 0.01,0.04``).
    count : int, optional
        Exactly this many points (``initial`` included), in place of ``radius``: the radius
        is searched and the surplus removed by weighted sample elimination (the CLI's
        ``--count``). With ``density`` or per-axis radii, their shape is kept and their
        scale searched.
    k : int
        Candidates per active sample (Bridson's k).
    seed : int
        The same seed gives the same points on every platform.
    shape : {"box", "ball", "polygon"}
        The box of the bounds, the ball inscribed in it, or ``polygon``'s domain.
    bounds : (min, max) or sequence of them, optional
        Per axis; default ``(0, 1)`` on every axis.
    periodic : bool or sequence of bool
        ``True``: every axis periodic; one bool per axis: those axes alone (boxes only; the
        CLI's ``--periodic`` and ``--periodic 0,2``).
    algorithm : {"bridson", "surface", "dart", "maximal", "phases", "gbn"}, optional
        The candidate scheme (maximal: up to 4D, no gap left; phases: exact and maximal on an
        integer lattice, boxes in 1 to 3D, the GPU's algorithm; gbn: the default set relaxed
        to Gaussian blue noise, boxes, the CLI's ``--algorithm gbn``); default
        ``"bridson"``, or ``"surface"`` with ``count``.
    threads : int, optional
        Threads (0 or None: every core); the points do not depend on it.
    tile_size : int, optional
        Expected samples per tile of a tiled run (default 4096; the CLI's ``--tile-size``):
        a parameter of the set, like the seed.
    progressive : bool
        Order the points so that every prefix is well spread.
    density : picture, callable or str, optional
        A radius field in place of ``radius``, mapped through
        ``r = rmin + (rmax - rmin) * v**gamma`` (``1 - v`` when ``invert``), so 0 is dense:
        a picture stretched over the bounds, row 0 at the top: a file's path or bytes (PNG,
        JPEG, TIFF, WebP, BMP, OpenEXR, decoded as the CLI's ``--density FILE``), a PIL
        image, or an array: ``(h, w)`` grey, ``(h, w, 3)`` RGB or ``(h, w, 4)`` RGBA in uint8
        (``v = value / 255``), uint16 (``value / 65535``) or float ``v`` in [0, 1]; colour
        through Rec. 709's weights and alpha over white, as the CLI; a callable
        of an ``(m, 2)`` array returning ``(m,)`` radii, evaluated in batches at the centres
        of a picture with pixels ``rmin / 2`` wide (at most 2048 a side) and read as one
        (``rmin`` and ``rmax`` default to the smallest and largest radius it gives); or
        ``"gradient"`` / ``"gradient:AXIS"``, ``rmin`` at the lower face of AXIS to ``rmax``
        at the upper one, in any dimension. Pictures and callables are 2D.
    rmin, rmax : float
        The radii where the field's value is 0 and 1 (needed with a picture or gradient).
    gamma : float
        The exponent on the field's value.
    invert : bool
        Use ``1 - v``: light is dense.
    initial : (m, dim) array, optional
        Points already placed: first in the output, unchanged, and kept at the radius from
        every new sample (the CLI's ``--initial``). With ``classes``, a pair: the points and
        an ``(m,)`` array of their classes (the CLI's ``--initial`` file with a class
        column); they count in their class's ``class_count``.
    polygon : mapping, optional
        A GeoJSON Polygon or MultiPolygon (bare, a Feature or a FeatureCollection; holes
        honoured), any object with ``__geo_interface__`` (shapely geometries), or GeoJSON
        text: the domain (2D; implies ``shape="polygon"``; its bounding box replaces
        ``bounds``).
    device : {"cpu", "gpu"}
        ``"gpu"`` runs the phases algorithm on a GPU (implied), the same points as
        ``algorithm="phases"`` on the CPU; it needs a build with the ``gpu`` feature
        (``maturin develop --features gpu``).
    adapter : str, optional
        With ``device="gpu"``: the first adapter whose name contains it.
    iterations : int, optional
        With ``algorithm="gbn"``: iterations of the relaxation (default 100).
    keep_radius : bool or float, optional
        With ``algorithm="gbn"``: afterwards no pair nearer than this; ``True`` keeps the
        run's ``radius`` (the CLI's ``--keep-radius`` alone).
    classes : sequence of float, optional
        Several classes at once (Wei's multi-class blue noise, the CLI's ``--classes``): each
        class's own radius; every pair of samples keeps the radius ``r_ij`` of its two
        classes. In place of ``radius``, ``count`` and ``density``; returns the points and
        their classes.
    class_rule : {"uniform", "geometric", "optimal"} or (c, c) array
        The radii between classes (the CLI's ``--class-rule``): a rule, or the whole
        symmetric matrix whose diagonal is ``classes``.
    class_count : sequence of int, optional
        Exactly this many samples of each class: the radii are searched (``--class-count``).
    class_density : sequence, optional
        A density per class (a picture as for ``density``, ``"gradient[:AXIS]"``, or None):
        the class's radii scaled from ``class_density_min`` (value 0) to 1 (value 1).
    class_density_min : float
        The scale of a class's radii where its density is 0, in (0, 1].
    stable : bool
        A locally stable set (the CLI's ``--stable``): a point's existence depends only on
        the input within a few radii of it, so an edit of the density, the polygon or the
        bounds changes the points only near the edit. Takes ``radius``, ``density`` and
        ``count``; slower than the default algorithm, and exact.

    Returns
    -------
    numpy.ndarray
        ``(n, dim)`` float64, in the order the samples were accepted (relaxed with gbn);
        with ``classes``, a pair: the points and an ``(n,)`` uint32 array of their classes.
    """
    if stable and (classes is not None or algorithm is not None):
        raise ValueError("stable is its own sampler: not with "
                         f"{'classes' if classes is not None else 'algorithm'}")
    if classes is not None:
        given = [name for name, v in [("radius", radius), ("count", count),
                                      ("density", density), ("algorithm", algorithm)]
                 if v is not None]
        if given or progressive or device != "cpu":
            raise ValueError("classes sets each class's radius and runs on the CPU: not with "
                             f"{', '.join(given) or 'progressive or device'} (use class_count "
                             "or class_density)")
        d, _, _ = _request(
            dim, radius=min(classes) if len(classes) else None, count=None, k=k, seed=seed,
            shape=shape, bounds=bounds, periodic=periodic, algorithm=None, progressive=False,
            threads=threads, tile_size=tile_size, density=None, rmin=None, rmax=None,
            gamma=gamma, invert=False, polygon=polygon,
        )
        box = d["domain"]["bounds"] or [(0.0, 1.0)] * d["dim"]
        c, pictures = _classes.spec(classes, d["dim"], box, class_rule, class_count,
                                    class_density, class_density_min)
        return _core.scatter(d, c, pictures, _classes.placed(initial, d["dim"]))
    if algorithm == "gbn":
        if shape != "box" or polygon is not None:
            raise ValueError("algorithm=\"gbn\" relaxes sets in a box: shape \"box\" and no "
                             "polygon")
        if density is not None:
            if count is not None or (keep_radius is not None and keep_radius is not True
                                     and keep_radius is not False):
                raise ValueError("density with algorithm=\"gbn\": the field's own radii are "
                                 "kept (keep_radius=True), and its scale is not searched (no "
                                 "count)")
            if device != "cpu":
                raise ValueError("device: a radius field relaxes on the CPU")
            made = generate(
                dim, k=k, seed=seed, bounds=bounds, periodic=periodic, threads=threads,
                tile_size=tile_size, progressive=progressive, initial=initial,
                density=density, rmin=rmin, rmax=rmax, gamma=gamma, invert=invert,
            )
            return relax(made, bounds=bounds, periodic=periodic,
                         iterations=100 if iterations is None else iterations,
                         threads=threads, density=density, rmin=rmin, rmax=rmax, gamma=gamma,
                         invert=invert, keep_field=keep_radius is True)
        if device != "cpu":
            raise ValueError("device: algorithm=\"gbn\" relaxes on the CPU from Python "
                             "(poisson-lab generate --algorithm gbn --device gpu relaxes on a GPU)")
        if keep_radius is True:
            if not isinstance(radius, (int, float)) or isinstance(radius, bool):
                raise ValueError("keep_radius=True keeps the run's radius, which needs one "
                                 "radius=; give keep_radius a number (with count, say)")
            keep: Optional[float] = float(radius)
        else:
            keep = None if keep_radius is None or keep_radius is False else float(keep_radius)
        made = generate(
            dim, radius, count=count, k=k, seed=seed, bounds=bounds, periodic=periodic,
            threads=threads, tile_size=tile_size, progressive=progressive, initial=initial,
        )
        return relax(made, bounds=bounds, periodic=periodic,
                     iterations=100 if iterations is None else iterations,
                     keep_radius=keep, threads=threads)
    if iterations is not None or keep_radius is not None:
        raise ValueError("iterations and keep_radius apply with algorithm=\"gbn\"")
    # count with radius, and no spacing at all, are refused by _core with the same messages.
    d, picture, start = _request(
        dim, radius=radius, count=count, k=k, seed=seed, shape=shape, bounds=bounds,
        periodic=periodic, algorithm=algorithm, progressive=progressive, threads=threads,
        tile_size=tile_size, density=density, rmin=rmin, rmax=rmax, gamma=gamma, invert=invert,
        polygon=polygon, initial=initial, stable=stable,
    )
    if not isinstance(device, str):
        raise ValueError(f"device must be \"cpu\" or \"gpu\", got {device!r}")
    out: NDArray[np.float64] = _core.generate(
        d, picture, start, device, None if adapter is None else str(adapter)
    )
    return out


def _request(
    dim: int, *, initial: Optional[ArrayLike] = None, **options: Any
) -> Tuple[RunSpec, Optional[NDArray[np.float64]], Optional[NDArray[np.float64]]]:
    """``generate``'s arguments checked and read: the spec dict ``_core`` reads, the density's
    picture and the initial points (shared with ``poisson_lab.dask.generate``)."""
    d, picture = _args.spec(
        dim, radius_=options.pop("radius"), seed_=options.pop("seed"),
        bounds_=options.pop("bounds"), density_=options.pop("density"),
        polygon_=options.pop("polygon"), periodic_=options.pop("periodic"), **options,
    )
    start = None
    if initial is not None:
        start = _args.points(initial, "initial")
        if start.shape[1] != d["dim"] and len(start):
            raise ValueError(f"initial must be an (m, {d['dim']}) array for dim {d['dim']}, got "
                             f"shape {start.shape}")
        start = start.reshape(-1, d["dim"])
    return d, picture, start


def stats(
    points: ArrayLike,
    radius: Optional[Radius] = None,
    *,
    density: Optional[DensityArg] = None,
    rmin: Optional[float] = None,
    rmax: Optional[float] = None,
    gamma: float = DEFAULT_GAMMA,
    invert: bool = False,
    bounds: Optional[Bounds] = None,
    shape: str = "box",
    periodic: bool = False,
    polygon: Any = None,
    probes: int = 1_000_000,
    classes: Optional[ArrayLike] = None,
    class_radii: Optional[Sequence[float]] = None,
    class_rule: Any = "optimal",
) -> Dict[str, Any]:
    """The measures of ``poisson-lab stats --json`` for any ``(n, dim)`` point array, as a
    dict with the same keys: ``count``, ``dim``, ``min_distance`` (exact),
    ``pairs_closer_than_radius``, ``rho``, ``uncovered_fraction``, ``uncovered_std_error``,
    ``probes``, in 2D ``covering_radius`` (exact) and ``maximal``, and under a density
    ``density_fidelity`` (a dict). Missing numbers are ``None``. ``radius``, ``density``
    (with ``rmin``, ``rmax``, ``gamma``, ``invert``) and ``polygon`` are read as by
    ``generate``; per-axis radii measure in the space where each axis is divided by its
    radius.

    With ``classes`` (one class id a point), the measures of ``poisson-lab stats
    --classes --json`` instead: ``count``, ``dim``, ``classes``, ``counts``, ``window``,
    ``pairs`` (for each ``i <= j``: ``min_distance``, and with ``class_radii`` and
    ``class_rule`` as ``generate``'s ``classes`` and ``class_rule``, ``radius`` and
    ``violations``) and ``violations``; with ``periodic``, on the torus of ``bounds``.
    """
    a = _args.points(points)
    if len(a) == 0:
        raise ValueError("points is empty: stats measures a set of at least one point")
    if classes is not None:
        ids = _classes.ids(classes, len(a))
        c = None
        if class_radii is not None:
            c, _ = _classes.spec(class_radii, a.shape[1], [(0.0, 1.0)] * a.shape[1], class_rule)
        box = _args.bounds(bounds, a.shape[1]) or [(0.0, 1.0)] * a.shape[1]
        got: Dict[str, Any] = _core.class_stats(a, ids, c, box if periodic else None)
        return got
    probes = _args.whole(probes, "probes")
    if radius is None and density is None:
        raise ValueError("radius is required: the radius to test against (or density with "
                         "rmin and rmax)")
    d, picture = _args.spec(
        a.shape[1], radius_=radius, shape=shape, bounds_=bounds, periodic_=periodic,
        density_=density, rmin=rmin, rmax=rmax, gamma=gamma, invert=invert, polygon_=polygon,
    )
    if d["domain"]["bounds"] is None:
        d["domain"]["bounds"] = _args.default_bounds(a)
    out: Dict[str, Any] = _core.stats(a, d, picture, probes)
    return out


def spectrum(
    points: Union[ArrayLike, Sequence[ArrayLike]],
    radius: Optional[float] = None,
    *,
    bounds: Optional[Bounds] = None,
    shape: str = "box",
    periodic: bool = False,
    frequencies: Optional[int] = None,
    gpu: bool = False,
) -> Dict[str, Any]:
    """The measures of ``poisson-lab spectrum --json`` for one ``(n, 2)`` array or a list of
    them (averaged), as a dict with the same keys: ``frequencies``, ``radial`` (white noise =
    1) and ``anisotropy_db`` as float64 arrays of one length, ``effective_nyquist``,
    ``oscillation``, ``n``, ``sets``, ``squares``, ``side``, ``radius``, ``windowed`` and
    ``frequencies_per_axis``; frequencies in cycles per unit length. Bounded domains are
    analysed in Hann-windowed crops inside them. ``gpu=True`` uses the GPU (CPU twin by
    default; the numbers agree), in a package built with the ``gpu`` feature
    (``maturin develop --features gpu``); other builds raise ValueError for it.
    """
    sets: List[Any] = list(points) if isinstance(points, (list, tuple)) else [points]
    arrays = [_args.points(s) for s in sets]
    if shape not in ("box", "ball"):
        raise ValueError(f"shape must be box or ball, got {shape!r}")
    b = _args.bounds(bounds, 2)
    if b is not None and len(b) != 2:
        raise ValueError(f"bounds must give 2 axes for a spectrum, got {len(b)}")
    if frequencies is not None:
        frequencies = _args.whole(frequencies, "frequencies")
    out: Dict[str, Any] = _core.spectrum(
        arrays,
        None if radius is None else _args.number(radius, "radius"),
        None if b is None else (b[0], b[1]),
        shape == "ball",
        bool(periodic),
        frequencies,
        bool(gpu),
    )
    return out


def blue_noise(
    shape: Union[int, Sequence[int]],
    *,
    kind: str = "void-cluster",
    sigma: Optional[float] = None,
    time_sigma: Optional[float] = None,
    seed: int = 0,
    output: str = "float",
    threads: int = 1,
    values: str = "scalar",
    sweeps: int = 16,
    device: str = "cpu",
    adapter: Optional[str] = None,
) -> NDArray[Any]:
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

    ``device="gpu"`` makes a scalar mask in a compute shader (the first adapter whose name
    contains ``adapter``), the same ranks as on the CPU; it needs a build with the ``gpu``
    feature and raises ValueError naming ``device`` otherwise.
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
    if device not in ("cpu", "gpu"):
        raise ValueError(f"device must be 'cpu' or 'gpu', got {device!r}")
    if values != "scalar":
        if device != "cpu":
            raise ValueError(f"device 'gpu' makes scalar masks; values {values!r} runs on the cpu")
        if not isinstance(sweeps, (int, np.integer)) or sweeps < 0:
            raise ValueError(f"sweeps must be a whole number >= 0, got {sweeps!r}")
        return _core.blue_noise_vectors(
            list(dims), str(kind),
            None if sigma is None else float(sigma),
            None if time_sigma is None else float(time_sigma),
            _args.seed(seed), 2 if values == "unit2" else 3, int(sweeps),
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
        _args.seed(seed),
        int(threads),
        device,
        None if adapter is None else str(adapter),
    )
    if output == "ranks":
        return ranks
    return (ranks.astype(np.float64) / ranks.size).astype(np.float32)


def mask_spectrum(
    mask: ArrayLike, levels: Sequence[float] = (0.05, 0.25, 0.5)
) -> List[Dict[str, Any]]:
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


def relax(
    points: ArrayLike,
    *,
    bounds: Optional[Bounds] = None,
    periodic: Periodic = False,
    method: str = "gbn",
    iterations: int = 100,
    sigma: float = 1.0,
    step: float = 0.3,
    keep_radius: Optional[float] = None,
    threads: Optional[int] = None,
    device: str = "cpu",
    adapter: Optional[str] = None,
    density: Optional[DensityArg] = None,
    rmin: Optional[float] = None,
    rmax: Optional[float] = None,
    gamma: float = DEFAULT_GAMMA,
    invert: bool = False,
    keep_field: bool = False,
) -> NDArray[np.float64]:
    """``points`` relaxed, as ``poisson-lab relax`` does it (the same bytes): an ``(n, d)``
    float64 array, the input left as it was.

    Parameters
    ----------
    points : (n, d) array
        Every point inside the bounds.
    bounds : (min, max) or sequence of them, optional
        Per axis; default ``(0, 1)`` on every axis.
    periodic : bool or sequence of bool
        ``True``: every axis wraps; one bool per axis: those alone. Other axes are walls.
    method : {"gbn", "lloyd"}
        Gaussian blue noise (any dimension, CPU or GPU), or Lloyd's relaxation (each point to
        its Voronoi cell's centroid; 2 or 3 axes, the CPU; ``sigma`` and ``step`` do not apply).
    iterations, sigma, step
        Iterations (at least 1), the kernel's width in mean spacings ``(V / n)^(1/d)``, and
        the step (as in 2D; scaled for the dimension).
    keep_radius : float, optional
        Afterwards no pair nearer than this (pairs are pushed apart until none is).
    threads : int, optional
        Threads (default every core); the result does not depend on it.
    device : {"cpu", "gpu"}
        ``"gpu"``: gbn's iterations as a compute shader, the CPU's bytes (a build with the
        ``gpu`` feature).
    adapter : str, optional
        With ``device="gpu"``: the first adapter whose name contains it.
    density, rmin, rmax, gamma, invert
        A radius field, as ``generate`` takes it: the kernel follows it (adaptive Gaussian
        blue noise, the CPU), so the set keeps its density (``relax --density``).
    keep_field : bool
        With ``density``: afterwards no pair nearer than the larger of the field's radii at
        its points (``relax --keep-field``).
    """
    if density is not None:
        if method != "gbn" or device != "cpu" or keep_radius is not None:
            raise ValueError("density: a radius field relaxes by method=\"gbn\" on the CPU, "
                             "its spacing kept by keep_field=True (not keep_radius)")
        pts = _args.points(points)
        d, picture = _args.spec(
            pts.shape[1], bounds_=bounds, periodic_=periodic, density_=density, rmin=rmin,
            rmax=rmax, gamma=gamma, invert=invert,
        )
        field_out: NDArray[np.float64] = _core.relax_field(
            pts, d, picture, _args.whole(iterations, "iterations", 1),
            _args.number(sigma, "sigma"), _args.number(step, "step"), bool(keep_field),
            0 if threads is None else _args.whole(threads, "threads"),
        )
        return field_out
    if keep_field:
        raise ValueError("keep_field keeps a radius field's spacing: it needs density=")
    a = _args.points(points)
    dim = a.shape[1]
    b = _args.bounds(bounds, dim) or [(0.0, 1.0)] * dim
    if not isinstance(method, str):
        raise ValueError(f"method must be \"gbn\" or \"lloyd\", got {method!r}")
    if not isinstance(device, str):
        raise ValueError(f"device must be \"cpu\" or \"gpu\", got {device!r}")
    out: NDArray[np.float64] = _core.relax(
        a, b, _args.periodic(periodic, dim), method, _args.whole(iterations, "iterations", 1),
        _args.number(sigma, "sigma"), _args.number(step, "step"),
        None if keep_radius is None else _args.number(keep_radius, "keep_radius"),
        0 if threads is None else _args.whole(threads, "threads"), device,
        None if adapter is None else str(adapter),
    )
    return out

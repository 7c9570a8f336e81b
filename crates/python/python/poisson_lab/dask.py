"""Past one machine: ``poisson_lab.generate`` as a Dask graph, one task per tile.

A tiled run's tiles are pure steps: a tile's samples are a function of the set's parameters,
its id and the outputs of the earlier tiles it reads (``_core.TileGraph``, the core's
``poisson_core::tiles``, the same function the in-process scheduler runs). This module hands
that graph to Dask, so the set computed on any cluster is the array ``poisson_lab.generate``
returns, row for row and byte for byte.

>>> import poisson_lab.dask as pld
>>> frame = pld.generate(2, radius=0.004, seed=1)          # lazy: nothing runs yet
>>> pts = frame.compute().to_numpy()                       # the default scheduler, or a Client
>>> import numpy as np, poisson_lab
>>> bool(np.array_equal(pts, poisson_lab.generate(2, radius=0.004, seed=1)))
True

Install with ``pip install ./crates/python[dask]`` (dask, distributed, pandas).
"""

from __future__ import annotations

import os
import shutil
import time
import uuid
from collections import OrderedDict
from typing import Any, Dict, List, Optional, Sequence, Tuple, cast

import dask.dataframe as dd
import numpy as np
import pandas as pd  # type: ignore[import-untyped]
from dask.base import compute as _compute
from dask.base import tokenize
from dask.delayed import Delayed, delayed
from dask.highlevelgraph import HighLevelGraph
from numpy.typing import ArrayLike, NDArray

from . import _args, _classes, _core, _request
from ._args import DEFAULT_GAMMA, DEFAULT_K, Bounds, DensityArg, Periodic, Radius, RunSpec

__all__ = ["generate", "to_npy", "stats", "Plan"]

# A tile's output as the tasks pass it: (points (m, dim) float64, front (m,) bool, given).
TileOut = Tuple[NDArray[np.float64], NDArray[np.bool_], int]

# dask.dataframe and Delayed's constructor are untyped.
_from_delayed: Any = dd.from_delayed
_Delayed: Any = Delayed

# Per process, the tile graphs of the last few sets, so each worker builds a set's graph
# once however many of its tiles it runs (the graph is read-only and shared by threads).
_GRAPHS: "OrderedDict[str, Any]" = OrderedDict()
_KEEP_GRAPHS = 4


def _aligned(a: Any) -> NDArray[np.float64]:
    """``a`` as a C-ordered, aligned float64 array, the form the core reads in place
    (copied only when it is not one already)."""
    return np.require(a, np.float64, ["C", "A"])


class Plan:
    """What every task of one set reads: the checked arguments of ``generate`` (the spec
    dict, the density's picture, the initial points) and a token naming the set. Pickled to
    the workers; each builds the tile graph from it once (``Plan.graph``)."""

    def __init__(
        self,
        spec: RunSpec,
        picture: Optional[NDArray[np.float64]],
        initial: Optional[NDArray[np.float64]],
    ) -> None:
        self.spec = spec
        self.picture = picture
        self.initial = initial
        self.token: str = tokenize(repr(sorted(spec.items())), picture, initial)

    def __dask_tokenize__(self) -> str:
        return self.token

    @property
    def dim(self) -> int:
        """The dimension."""
        return int(self.spec["dim"])

    def arrays(self) -> Tuple[Optional[NDArray[np.float64]], Optional[NDArray[np.float64]]]:
        """The picture and the initial points as the core reads them in place (unpickled
        arrays may be unaligned)."""
        return (None if self.picture is None else _aligned(self.picture),
                None if self.initial is None else _aligned(self.initial))

    def graph(self) -> Any:
        """The set's ``_core.TileGraph`` (``None`` for a run that is not tiled), built once
        per process."""
        if self.token in _GRAPHS:
            _GRAPHS.move_to_end(self.token)
            return _GRAPHS[self.token]
        graph = _core.tile_graph(self.spec, *self.arrays())
        _GRAPHS[self.token] = graph
        while len(_GRAPHS) > _KEEP_GRAPHS:
            _GRAPHS.popitem(last=False)
        return graph


def _same(plan: Plan) -> Plan:
    return plan


def _tile(plan: Plan, tile: int, gate: None, *before: TileOut) -> TileOut:
    """One tile over the outputs of the tiles it reads (as arrays the core reads in place:
    a transport may hand them over unaligned); `gate` only orders it."""
    ready = [(_aligned(p), np.require(f, np.bool_, ["C", "A"]), g)
             for p, f, g in before]
    out: TileOut = plan.graph().run(tile, ready)
    return out


def _frame(points: NDArray[np.float64], row: int) -> pd.DataFrame:
    """``points`` as a partition: columns ``x0..``, the tile row as the index."""
    cols = {f"x{i}": points[:, i] for i in range(points.shape[1])}
    index = pd.Index(np.full(len(points), row, dtype=np.int64), name="tile_row")
    return pd.DataFrame(cols, index=index)


def _row(plan: Plan, row: int, *outs: TileOut) -> pd.DataFrame:
    """A row of tiles' samples in the fixed order (row 0 led by the initial points)."""
    pieces = [points[given:] for points, _front, given in outs]
    if row == 0:
        pieces.insert(0, plan.graph().initial())
    pieces = [p for p in pieces if len(p)]
    pts = np.concatenate(pieces) if pieces else np.empty((0, plan.dim))
    return _frame(pts, row)


def _whole(plan: Plan) -> pd.DataFrame:
    """A run that is not tiled (one grid, a count, a progressive order): one task."""
    pts = _core.generate(plan.spec, *plan.arrays(), "cpu", None)
    return _frame(pts, 0)


def _classes_whole(dim: int, options: Dict[str, Any]) -> pd.DataFrame:
    """A multi-class set in one task: the points, then their classes."""
    from . import generate as _generate

    points, classes = _generate(dim, **options)
    return _frame(points, 0).assign(**{"class": classes})


def _meta(dim: int) -> pd.DataFrame:
    return _frame(np.empty((0, dim)), 0)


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
    tile_size: Optional[int] = None,
    density: Optional[DensityArg] = None,
    rmin: Optional[float] = None,
    rmax: Optional[float] = None,
    gamma: float = DEFAULT_GAMMA,
    invert: bool = False,
    initial: Optional[ArrayLike] = None,
    polygon: Any = None,
    client: Any = None,
    rows_in_flight: int = 4,
    classes: Optional[Sequence[float]] = None,
    class_rule: Any = "optimal",
    class_count: Optional[Sequence[int]] = None,
    class_density: Optional[Sequence[Any]] = None,
    class_density_min: float = 0.5,
    stable: bool = False,
) -> dd.DataFrame:
    """``poisson_lab.generate`` as a Dask DataFrame: columns ``x0..x{dim-1}``, one partition
    per row of tiles (along the last axis), indexed by that row, with known divisions. It
    ``.compute()``s to exactly the array ``poisson_lab.generate`` returns with the same
    arguments (``frame.compute().to_numpy()``), on any scheduler and any number of workers.

    The arguments are ``poisson_lab.generate``'s, checked before any task exists (the same
    ``ValueError``); ``threads`` is the cluster's. A run that is tiled (a domain of more than
    about two tiles a side) becomes one task per tile, each reading the outputs of the
    earlier tiles beside it, and one per row; a run that is not (a small domain, ``count``,
    a progressive order) is one task.

    Without ``client`` the frame is lazy (``dask.delayed``): it runs where it is computed.
    With a ``distributed.Client`` the tasks are submitted at once, futures passed to futures
    (no task waits on another), and the frame holds the row futures: tiles are freed as soon
    as the tiles and rows that read them are done, and a lost worker's tiles are recomputed
    from the same inputs, so the output does not change.

    ``rows_in_flight`` bounds the rows of tiles at work at once (the tiles of row r + n wait
    until row r is built), so a worker's memory is a band of rows: enough rows for every
    worker to have tiles (a row of w tiles offers about w / 2^(dim-1) at a time), few enough
    for memory. It does not change the set.

    With ``classes`` (and ``class_rule``, ``class_count``, ``class_density``,
    ``class_density_min``, as ``poisson_lab.generate``), one task makes the multi-class set
    and the frame gains a ``class`` column (uint32): the points and classes
    ``poisson_lab.generate`` returns, on any scheduler.

    With ``stable`` (``poisson_lab.generate``'s locally stable set), one task.
    """
    if stable and classes is not None:
        raise ValueError("stable is its own sampler: not with classes")
    if classes is not None:
        options = dict(classes=classes, class_rule=class_rule, class_count=class_count,
                       class_density=class_density, class_density_min=class_density_min,
                       radius=radius, count=count, k=k, seed=seed, shape=shape, bounds=bounds,
                       periodic=periodic, algorithm=algorithm, tile_size=tile_size,
                       density=density, initial=initial, polygon=polygon)
        # The lists' checks before any task (the radii's and the matrix's come from the
        # core, at compute).
        _classes.spec(classes, _args.whole(dim, "dim"), [(0.0, 1.0)] * _args.whole(dim, "dim"),
                      class_rule, class_count, None, class_density_min)
        token = tokenize(dim, options)
        call = (_classes_whole, dim, options)
        part = (delayed(call[0], pure=True)(dim, options, dask_key_name=f"poisson-lazy-classes-{token}")
                if client is None else client.submit(*call, key=f"poisson-classes-{token}"))
        meta = _meta(_args.whole(dim, "dim")).assign(**{"class": np.empty(0, dtype=np.uint32)})
        labelled: dd.DataFrame = _from_delayed([part], meta=meta, divisions=(0, 0),
                                               verify_meta=False)
        return labelled
    spec, picture, start = _request(
        dim, radius=radius, count=count, k=k, seed=seed, shape=shape, bounds=bounds,
        periodic=periodic, algorithm=algorithm, progressive=False, threads=1,
        tile_size=tile_size, density=density, rmin=rmin, rmax=rmax, gamma=gamma, invert=invert,
        polygon=polygon, initial=initial, stable=stable,
    )
    window = _args.whole(rows_in_flight, "rows_in_flight", 1)
    plan = Plan(spec, picture, start)
    graph = plan.graph()  # every check the core makes before a tile, here, before any task
    d = plan.dim
    if graph is None:
        whole: dd.DataFrame = _from_delayed(
            _submit_whole(plan, client), meta=_meta(d), divisions=(0, 0), verify_meta=False
        )
        return whole
    rows = graph.counts[-1]
    by_row: List[List[int]] = [[] for _ in range(rows)]
    for t in range(len(graph)):
        by_row[graph.coords(t)[-1]].append(t)
    parts = _submit_tiles(plan, graph, by_row, client, window)
    frame: dd.DataFrame = _from_delayed(
        parts, meta=_meta(d), divisions=tuple(range(rows)) + (rows - 1,), verify_meta=False
    )
    return frame


def _submit_whole(plan: Plan, client: Any) -> List[Any]:
    if client is None:
        return [delayed(_whole, pure=True)(plan, dask_key_name=f"poisson-lazy-whole-{plan.token}")]
    return [client.submit(_whole, plan, key=f"poisson-whole-{plan.token}")]


def _gate(row: pd.DataFrame) -> None:
    """Nothing: the tiles of a later row wait on it, so a row is built before the tiles
    `rows_in_flight` rows on start, and memory stays a band of rows."""
    return None


def _submit_tiles(
    plan: Plan, graph: Any, by_row: List[List[int]], client: Any, window: int
) -> List[Any]:
    """One task per tile (in id order, so each reads tasks already made), one per row, and
    one gate per row (the tiles of row r + `window` wait on row r's)."""
    token = plan.token
    lazy = client is None
    # Keys of their own: a lazy graph's tasks are not the futures'.
    name = f"poisson-lazy-{token}" if lazy else f"poisson-{token}"
    # One graph of plain tasks, when lazy (each Delayed call would carry its own copy of
    # every ancestor's graph: quadratic in the tiles).
    dsk: Dict[str, Any] = {}

    def task(key: str, *call: Any) -> Any:
        if lazy:
            dsk[key] = call
            return key
        return client.submit(*call, key=key)

    # The plan as a task (not scattered data, which the cluster could not recompute once
    # the caller drops its future): every tile reads it, each worker fetches it once.
    p = task(f"{name}-plan", _same, plan)
    tiles: Dict[int, Any] = {}
    rows: List[Any] = []
    gates: List[Any] = []
    for r, ids in enumerate(by_row):
        gate = gates[r - window] if r >= window else None
        for t in ids:
            before = [tiles[j] for j in graph.before(t)]
            tiles[t] = task(f"{name}-tile-{t}", _tile, p, t, gate, *before)
        rows.append(task(f"{name}-row-{r}", _row, p, r, *[tiles[t] for t in ids]))
        gates.append(task(f"{name}-gate-{r}", _gate, rows[-1]))
    if not lazy:
        return rows
    layers = HighLevelGraph.from_collections(name, cast(Any, dsk), dependencies=())
    return [_Delayed(key, layers, layer=name) for key in rows]


def _write_part(frame: pd.DataFrame, folder: str, i: int) -> int:
    """Writes a partition's coordinates (float64, C order) to its part file, atomically
    (a task run twice writes the same bytes); returns its number of points."""
    a = np.ascontiguousarray(frame.to_numpy(dtype=np.float64))
    final = os.path.join(folder, f"{i:09d}.part")
    tmp = f"{final}.{uuid.uuid4().hex}.tmp"
    with open(tmp, "wb") as f:
        f.write(a.tobytes())
    os.replace(tmp, final)
    return int(a.shape[0])


def to_npy(frame: dd.DataFrame, path: "os.PathLike[str] | str", *, client: Any = None) -> int:
    """Writes ``frame`` (``generate``'s, or any frame of float columns) to one ``.npy`` file,
    byte for byte the file ``poisson-lab generate --out`` writes with the same options, and
    returns the number of points.

    Each partition is written by its own task to a part file in a folder beside ``path``
    (which the workers must see: a local cluster, or a shared file system) and returns only
    its length, so the set is never gathered on one machine; then the header is written and
    the parts joined in order into a temporary file renamed onto ``path``. An error or a
    cancelled computation leaves no ``path`` and no parts.
    """
    path = os.fspath(path)
    folder = f"{path}.parts-{uuid.uuid4().hex[:12]}"
    tmp = f"{path}.{uuid.uuid4().hex[:12]}.tmp"
    os.makedirs(folder)
    futures: List[Any] = []
    try:
        write = delayed(_write_part, pure=False)
        writes = [write(part, folder, i) for i, part in enumerate(cast(Any, frame).to_delayed())]
        if client is None:
            counts: Sequence[int] = cast(Any, _compute)(*writes)
        else:
            futures = client.compute(writes)
            counts = client.gather(futures)
        n = int(sum(counts))
        dim = len(frame.columns)
        with open(tmp, "wb") as out:
            out.write(_core.npy_header(n, dim))
            for i in range(len(writes)):
                with open(os.path.join(folder, f"{i:09d}.part"), "rb") as part:
                    shutil.copyfileobj(part, out, 1 << 22)
        os.replace(tmp, path)
        return n
    except BaseException:
        if futures:
            # Stop the writes still running before their folder goes.
            client.cancel(futures, force=True)
        raise
    finally:
        for _ in range(3):  # a write that ends while the folder goes may leave a file
            shutil.rmtree(folder, ignore_errors=True)
            if not os.path.exists(folder):
                break
            time.sleep(0.05)
        if os.path.exists(tmp):
            os.remove(tmp)


# Rows a task reads of a .npy file handed to ``stats`` (32 MiB of 2D points).
_READ_ROWS = 1 << 21


def _read_rows(path: str, start: int, stop: int) -> NDArray[np.float64]:
    """Rows ``start..stop`` of the ``.npy`` at ``path`` (the workers read the file)."""
    a = np.load(path, mmap_mode="r")
    return _aligned(a[start:stop])


def _as_points(frame: pd.DataFrame) -> NDArray[np.float64]:
    return _aligned(frame.to_numpy(dtype=np.float64))


def _split(points: NDArray[np.float64], edges: List[float], halo: float) -> List[Any]:
    """Per band, this part's own points and its halo's left and right of the band (the
    neighbours' points within ``halo`` of its edges), each in the part's order: how
    ``stats FILE`` splits a file into bands."""
    x = points[:, 0]
    inner = np.asarray(edges[1:-1], dtype=np.float64)
    band = np.searchsorted(inner, x, side="right")
    out: List[Any] = []
    bands = len(edges) - 1
    for b in range(bands):
        own = points[band == b]
        # From the band below: its points within the halo of this band's lower edge, and
        # from the band above those within the halo of its upper edge.
        left = points[(band == b - 1) & (x >= edges[b] - halo)] if b > 0 else points[:0]
        right = (points[(band == b + 1) & (x < edges[b + 1] + halo)]
                 if b + 1 < bands else points[:0])
        out.append((own, left, right))
    return out


def _pick(split: List[Any], b: int) -> Any:
    return split[b]


def _band(spec: RunSpec, edges: List[float], b: int, probes: int,
          *pieces: Any) -> Tuple[int, Optional[float], int, int, Optional[float]]:
    """Band ``b``'s share of the measures from its pieces, one per part in order."""
    dim = int(spec["dim"])

    def join(i: int) -> NDArray[np.float64]:
        parts = [p[i] for p in pieces if len(p[i])]
        if not parts:
            return np.empty((0, dim))
        return _aligned(np.concatenate(parts))

    part: Tuple[int, Optional[float], int, int, Optional[float]] = _core.stats_band(
        join(0), join(1), join(2), spec, edges, b, probes)
    return part


def _whole_stats(spec: RunSpec, probes: int, *parts: NDArray[np.float64]) -> Any:
    """A set that fits the budget: read whole and measured in one task, as ``stats FILE``."""
    pts = np.concatenate(parts) if parts else np.empty((0, int(spec["dim"])))
    return _core.stats(_aligned(pts), spec, None, probes)


def stats(
    points: Any,
    radius: float,
    *,
    bounds: Optional[Bounds] = None,
    shape: str = "box",
    polygon: Any = None,
    probes: int = 1_000_000,
    memory_mib: int = 4096,
    client: Any = None,
) -> Dict[str, Any]:
    """The measures of ``poisson-lab stats FILE --json`` (the same dict as
    ``poisson_lab.stats``) for ``points``, a ``.npy`` path the workers can read or a Dask
    DataFrame of float columns (``generate``'s; computed twice, once to count its rows), as
    tasks: where the set needs more than ``memory_mib`` (as ``--memory-mib``), in the CLI's
    bands along the first axis, each band a task over its points and its neighbours' within
    2r, their parts added up on the caller; else one task over the whole set. The result is
    the CLI's on the same file with the same ``--memory-mib``, byte for byte as JSON.

    Bands measure boxes, balls and polygons with one radius (no periodic sets, radius fields
    or per-axis radii, refused with the CLI's message).
    """
    probes_n = _args.whole(probes, "probes")
    mib = _args.whole(memory_mib, "memory_mib", 1)
    if isinstance(points, (str, os.PathLike)):
        path = os.fspath(points)
        head = np.load(path, mmap_mode="r")
        if head.ndim != 2:
            raise ValueError(f"points: {path!r} must hold an (n, dim) array, got shape "
                             f"{head.shape}")
        rows, dim = (int(v) for v in head.shape)
        del head
        read = delayed(_read_rows, pure=True)
        parts = [read(path, a, min(a + _READ_ROWS, rows)) for a in range(0, rows, _READ_ROWS)]
    else:
        frame = cast(Any, points)
        dim = len(frame.columns)
        as_points = delayed(_as_points, pure=True)
        parts = [as_points(p) for p in frame.to_delayed()]
        rows = -1
    spec, _picture = _args.spec(dim, radius_=radius, shape=shape, bounds_=bounds,
                                polygon_=polygon)
    if spec["domain"]["bounds"] is None:
        spec["domain"]["bounds"] = [(0.0, 1.0)] * dim
    _core.stats_band_edges(spec, 2, dim, mib)  # the arguments checked before any task

    def run(tasks: List[Any]) -> List[Any]:
        if client is None:
            return list(cast(Any, _compute)(*tasks))
        return list(client.gather(client.compute(tasks)))

    if rows < 0:
        rows = int(sum(run([delayed(len, pure=True)(p) for p in parts])))
    cut = _core.stats_band_edges(spec, rows, dim, mib)
    if cut is None:
        whole = delayed(_whole_stats, pure=True)(spec, probes_n, *parts)
        out: Dict[str, Any] = run([whole])[0]
        return out
    edges, halo = cut
    while True:
        split = delayed(_split, pure=True)
        pick = delayed(_pick, pure=True)
        splits = [split(p, edges, halo) for p in parts]
        band = delayed(_band, pure=True)
        tasks = [band(spec, edges, b, probes_n, *[pick(s, b) for s in splits])
                 for b in range(len(edges) - 1)]
        shares = run(tasks)
        merged, wider = _core.stats_merge(shares, spec, rows, edges, halo)
        if wider is None:
            result: Dict[str, Any] = merged
            return result
        halo = wider

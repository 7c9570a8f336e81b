"""Poisson-disk sets on triangle meshes: no two samples closer than ``radius`` in 3D.

>>> import numpy as np, poisson_lab
>>> v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
>>> f = np.array([[0, 1, 2], [0, 2, 3]])
>>> pts, faces, uv = poisson_lab.sample_mesh(v, f, 0.05, seed=1, return_faces=True)
>>> pts.shape[1], faces.shape == (len(pts),), uv.shape == (len(pts), 2)
(3, True, True)

``vertices`` and ``faces`` are what ``trimesh.Trimesh.vertices`` and ``.faces`` hold (or
Open3D's ``np.asarray(mesh.vertices)`` and ``np.asarray(mesh.triangles)``); trimesh is not a
dependency. Degenerate (zero-area) triangles are never sampled.
"""

from __future__ import annotations

import os
from typing import Any, Dict, Literal, NamedTuple, Optional, Tuple, Union, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _args, _core

__all__ = ["sample_mesh", "mesh_stats", "read_mesh", "MeshData"]

Surface = Tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.float64]]


class MeshData(NamedTuple):
    """A mesh file's contents: ``(n, 3)`` vertices, ``(m, 3)`` triangles (as the README
    numbers them for each format) and, when the file has them, ``(m, 3, 2)`` UVs per corner."""

    vertices: NDArray[np.float64]
    faces: NDArray[np.int64]
    uvs: Optional[NDArray[np.float64]]


def read_mesh(path: Union[str, "os.PathLike[str]"]) -> MeshData:
    """Reads a mesh file (OBJ, PLY with faces or triangle strips, STL, glTF 2.0, GLB) as
    ``poisson-lab generate --mesh`` does."""
    v, f, uv = _core.read_mesh(os.fspath(path))
    return MeshData(v, f, uv)


def _mesh(vertices: ArrayLike, faces: ArrayLike) -> Tuple[NDArray[np.float64], NDArray[np.int64]]:
    v = _args.points(getattr(vertices, "vertices", vertices), "vertices")
    try:
        f = np.require(np.asarray(getattr(faces, "faces", faces)), requirements=["C", "A"])
    except (TypeError, ValueError):
        raise ValueError("faces must be an (m, 3) array of vertex indices") from None
    if f.size and not np.issubdtype(f.dtype, np.integer):
        raise ValueError(f"faces must be whole vertex indices, got dtype {f.dtype}")
    f = np.require(f.astype(np.int64, copy=False), requirements=["C", "A"]).reshape(-1, 3) \
        if f.size else np.zeros((0, 3), dtype=np.int64)
    return v, f


@overload
def sample_mesh(
    vertices: Union[ArrayLike, str, "os.PathLike[str]"], faces: Optional[ArrayLike] = None,
    radius: Optional[float] = None, *,
    count: Optional[int] = None, seed: int = 0, return_faces: Literal[False] = False,
    k: Optional[int] = None, threads: Optional[int] = None,
    vertex_radii: Optional[ArrayLike] = None, initial: Optional[ArrayLike] = None,
    algorithm: Optional[str] = None, face_weights: Optional[ArrayLike] = None,
    density: Optional[Union[str, ArrayLike]] = None, rmin: Optional[float] = None,
    rmax: Optional[float] = None, gamma: float = _args.DEFAULT_GAMMA, invert: bool = False,
    uvs: Optional[ArrayLike] = None,
) -> NDArray[np.float64]: ...


@overload
def sample_mesh(
    vertices: Union[ArrayLike, str, "os.PathLike[str]"], faces: Optional[ArrayLike] = None,
    radius: Optional[float] = None, *,
    count: Optional[int] = None, seed: int = 0, return_faces: Literal[True],
    k: Optional[int] = None, threads: Optional[int] = None,
    vertex_radii: Optional[ArrayLike] = None, initial: Optional[ArrayLike] = None,
    algorithm: Optional[str] = None, face_weights: Optional[ArrayLike] = None,
    density: Optional[Union[str, ArrayLike]] = None, rmin: Optional[float] = None,
    rmax: Optional[float] = None, gamma: float = _args.DEFAULT_GAMMA, invert: bool = False,
    uvs: Optional[ArrayLike] = None,
) -> Surface: ...


def sample_mesh(
    vertices: Union[ArrayLike, str, "os.PathLike[str]"],
    faces: Optional[ArrayLike] = None,
    radius: Optional[float] = None,
    *,
    count: Optional[int] = None,
    seed: int = 0,
    return_faces: bool = False,
    k: Optional[int] = None,
    threads: Optional[int] = None,
    vertex_radii: Optional[ArrayLike] = None,
    initial: Optional[ArrayLike] = None,
    algorithm: Optional[str] = None,
    face_weights: Optional[ArrayLike] = None,
    density: Optional[Union[str, ArrayLike]] = None,
    rmin: Optional[float] = None,
    rmax: Optional[float] = None,
    gamma: float = _args.DEFAULT_GAMMA,
    invert: bool = False,
    uvs: Optional[ArrayLike] = None,
) -> Union[NDArray[np.float64], Surface]:
    """A Poisson-disk set on the surface of a triangle mesh, the same as ``poisson-lab
    generate --mesh`` with the same options.

    Parameters
    ----------
    vertices, faces
        An ``(n, 3)`` float array and an ``(m, 3)`` integer array of vertex indices; or a
        mesh file's path (OBJ, PLY, STL, glTF, GLB; ``faces`` left out), read by
        :func:`read_mesh`.
    radius
        The minimum distance between samples, measured in 3D (both sides of a thin fold keep
        it). Give it, ``count`` or ``vertex_radii``.
    count
        Exactly this many samples: the radius is searched.
    seed
        The same mesh, options and seed give the same points everywhere.
    return_faces
        Also return each sample's triangle index and barycentric ``(u, v)``: the sample is
        ``a + u (b - a) + v (c - a)`` for its triangle's vertices ``a, b, c``.
    k
        Darts thrown per sample placed before the run stops (default 10); more fills the
        surface further.
    threads
        Threads (default every core); the set does not depend on it.
    vertex_radii
        A radius per vertex, interpolated over each triangle (denser where smaller).
    initial
        ``(m, 3)`` points on the surface that are part of the set before any is placed.
    algorithm
        ``"dart"`` (the default) or ``"maximal"``: every gap filled, so no point of the
        surface is farther than the radius from a sample (with ``count``, exactly that many).
    face_weights
        A weight per triangle, with ``radius`` (the radius on the heaviest faces): a face's
        share of the samples follows its weight times its area; none on weight 0.
    density, rmin, rmax, gamma, invert
        ``"curvature"`` (the mean curvature: the most curved places take ``rmin``, flat ones
        ``rmax``), or a picture (an ``(h, w)`` array in [0, 1] or uint8, row 0 at the top)
        through the mesh's UVs, mapped as ``generate``'s pictures are (dark is dense).
    uvs
        Per triangle its corners' UVs, ``(m, 3, 2)``, ``v`` up the picture (OBJ's way); a
        file's own when ``vertices`` is a path.

    Returns
    -------
    The ``(n, 3)`` float64 points; with ``return_faces``, ``(points, face_index, uv)``.
    """
    if isinstance(vertices, (str, os.PathLike)):
        if faces is not None:
            raise ValueError("faces: give a mesh file's path alone, or vertices and faces")
        read = read_mesh(vertices)
        vertices, faces = read.vertices, read.faces
        if uvs is None:
            uvs = read.uvs
    if faces is None:
        raise ValueError("faces is required with a vertex array (or give a mesh file's path)")
    v, f = _mesh(vertices, faces)
    if radius is not None:
        radius = _args.number(radius, "radius")
    if algorithm is not None and algorithm not in ("dart", "maximal"):
        raise ValueError(f"algorithm must be dart or maximal on a mesh, got {algorithm!r}")
    curvature = isinstance(density, str) and density == "curvature"
    picture_arg = None if density is None or curvature else density
    # The one description of a run, as generate builds it; a surface's k is darts per sample.
    spec, picture = _args.spec(
        2 if picture_arg is not None else 3, radius_=radius, count=count, seed_=seed,
        threads=threads, k=_core.DEFAULT_DARTS_PER_SAMPLE if k is None else k,
        algorithm=algorithm, density_=picture_arg, rmin=rmin, rmax=rmax, gamma=gamma,
        invert=invert,
    )
    spec["dim"] = 3
    surface: _args.SurfaceSpec = {"curvature": curvature}
    if curvature and (rmin is None or rmax is None):
        raise ValueError("density='curvature' needs rmin and rmax: the radii where the "
                         "surface bends most and where it is flat")
    if picture is not None:
        surface["picture"] = picture
        if uvs is not None:
            surface["uvs"] = np.require(np.asarray(uvs, dtype=np.float64),
                                        requirements=["C", "A"])
    if face_weights is not None:
        surface["face_weights"] = np.require(
            np.asarray(face_weights, dtype=np.float64).reshape(-1), requirements=["C", "A"])
    radii = None
    if vertex_radii is not None:
        radii = np.require(np.asarray(vertex_radii, dtype=np.float64).reshape(-1),
                           requirements=["C", "A"])
    start = None if initial is None else _args.points(initial, "initial")
    pts, face, uv, _ = _core.sample_mesh(v, f, spec, radii, start, surface)
    if return_faces:
        return pts, face, uv
    return pts


def mesh_stats(
    points: ArrayLike,
    vertices: ArrayLike,
    faces: ArrayLike,
    radius: float,
    *,
    probes: int = 1_000_000,
) -> Dict[str, Any]:
    """The measures of ``poisson-lab stats --mesh --json`` for an ``(n, 3)`` set on a mesh:
    ``count``, ``area``, ``triangles``, ``degenerate_triangles``, ``min_distance`` (exact,
    3D), ``pairs_closer_than_radius``, ``rho`` (normalised with the area), ``largest_gap``
    (the farthest a surface probe is from its nearest sample) and ``probes``."""
    v, f = _mesh(vertices, faces)
    a = _args.points(points)
    out: Dict[str, Any] = _core.mesh_stats(
        a, v, f, _args.number(radius, "radius"), _args.whole(probes, "probes"))
    return out

"""Any array that reaches ``_core``, aligned or not, contiguous or not, gives a result or a
``ValueError``, never a panic; and the defaults the signatures show are the core's."""

import inspect

import numpy as np
import pytest

import poisson_lab
from poisson_lab import _args, _core, dask as pld


def misaligned(a):
    """``a``'s values in an array whose data starts one byte into its buffer."""
    a = np.asarray(a)
    buf = bytearray(a.nbytes + 1)
    out = np.frombuffer(buf, dtype=a.dtype, offset=1, count=a.size).reshape(a.shape)
    out[...] = a
    # A byte is aligned wherever it lies: only wider elements can be misaligned.
    assert out.flags.aligned == (a.dtype.itemsize == 1)
    return out


def layouts(a):
    """``a`` as it is, misaligned, strided (every other column of a wider array) and in
    Fortran order: every layout numpy can hand to ``_core``."""
    a = np.ascontiguousarray(a)
    wide = np.zeros(a.shape[:-1] + (2 * a.shape[-1],), dtype=a.dtype)
    wide[..., ::2] = a
    strided = wide[..., ::2]
    assert not strided.flags.c_contiguous
    return {"c": a, "misaligned": misaligned(a), "strided": strided,
            "fortran": np.asfortranarray(a)}


def assert_same(got, want, where):
    """Equal results: arrays element by element, dicts and lists item by item."""
    if isinstance(want, dict):
        assert isinstance(got, dict) and got.keys() == want.keys(), where
        for k in want:
            assert_same(got[k], want[k], f"{where}[{k!r}]")
    elif isinstance(want, (list, tuple)):
        assert len(got) == len(want), where
        for i, (g, w) in enumerate(zip(got, want)):
            assert_same(g, w, f"{where}[{i}]")
    elif isinstance(want, np.ndarray):
        np.testing.assert_array_equal(got, want, err_msg=where)
    else:
        assert got == want, where


def same_for_every_layout(a, call):
    results = {name: call(x) for name, x in layouts(a).items()}
    first = results.pop("c")
    for name, got in results.items():
        assert_same(got, first, name)


def test_initial_points_in_every_layout():
    start = np.array([[0.5, 0.5], [0.2, 0.8], [0.9, 0.1]])
    same_for_every_layout(start, lambda a: poisson_lab.generate(2, 0.05, initial=a, seed=1))
    spec, _ = _args.spec(2, radius_=0.05)
    same_for_every_layout(start, lambda a: _core.generate(spec, None, a, "cpu", None))


def test_stats_and_spectrum_in_every_layout():
    pts = poisson_lab.generate(2, 0.03, seed=2)
    same_for_every_layout(pts, lambda a: poisson_lab.stats(a, 0.03, probes=2000))
    spec, _ = _args.spec(2, radius_=0.03)
    spec["domain"]["bounds"] = [(0.0, 1.0), (0.0, 1.0)]
    same_for_every_layout(pts, lambda a: _core.stats(a, spec, None, 2000))
    same_for_every_layout(pts, lambda a: poisson_lab.spectrum(a, 0.03, frequencies=16))


def test_pictures_in_every_layout():
    grey = np.linspace(0.0, 1.0, 48 * 40).reshape(48, 40)
    same_for_every_layout(grey, lambda a: poisson_lab.generate(
        2, density=a, rmin=0.01, rmax=0.04, seed=3))
    rgb = (np.arange(32 * 24 * 3) % 251).astype(np.uint8).reshape(32, 24, 3)
    same_for_every_layout(rgb, _core.rec709)
    same_for_every_layout(rgb, lambda a: poisson_lab.generate(
        2, density=a, rmin=0.01, rmax=0.04, seed=3))


def test_rec709_is_the_cores_weights_and_refuses_other_shapes():
    rgb = np.array([[[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 255]]], dtype=np.uint8)
    np.testing.assert_allclose(_core.rec709(rgb), [[0.2126, 0.7152, 0.0722, 1.0]], atol=1e-12)
    with pytest.raises(ValueError, match="3 channels"):
        _core.rec709(np.zeros((2, 2, 4), dtype=np.uint8))
    with pytest.raises(ValueError, match="pixel"):
        _core.rec709(np.zeros((0, 2, 3), dtype=np.uint8))


def test_meshes_in_every_layout():
    corners = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.5]])
    tris = np.array([[0, 1, 2], [1, 3, 2]], dtype=np.int64)
    for name, v in layouts(corners).items():
        for fname, f in layouts(tris).items():
            got = poisson_lab.sample_mesh(v, f, 0.1, seed=4)
            want = poisson_lab.sample_mesh(corners, tris, 0.1, seed=4)
            np.testing.assert_array_equal(got, want, err_msg=f"{name} vertices, {fname} faces")
    pts = poisson_lab.sample_mesh(corners, tris, 0.1, seed=4)
    same_for_every_layout(pts, lambda a: poisson_lab.mesh_stats(a, corners, tris, 0.1,
                                                                 probes=500))
    radii = np.array([0.05, 0.1, 0.08, 0.12])
    by_vertex = poisson_lab.sample_mesh(corners, tris, vertex_radii=radii, seed=4)
    for name, r in {"misaligned": misaligned(radii), "strided": np.repeat(radii, 2)[::2]}.items():
        got = poisson_lab.sample_mesh(corners, tris, vertex_radii=r, seed=4)
        np.testing.assert_array_equal(got, by_vertex, err_msg=name)


def test_tiles_read_outputs_in_every_layout():
    spec, _ = _args.spec(2, radius_=0.004, tile_size=500)
    graph = _core.tile_graph(spec, None, None)
    assert graph is not None and len(graph) > 1
    first = graph.run(0, [])
    later = next(i for i in range(len(graph)) if graph.before(i) == [0])
    want = graph.run(later, [first])
    for name, pts in layouts(first[0]).items():
        front = first[1]
        fronts = {"c": front, "misaligned": misaligned(front), "strided": np.repeat(front, 2)[::2]}
        for fname, f in fronts.items():
            got = graph.run(later, [(pts, f, first[2])])
            np.testing.assert_array_equal(got[0], want[0], err_msg=f"{name} points, {fname}")


def test_a_bad_array_is_a_value_error_not_a_panic():
    spec, _ = _args.spec(2, radius_=0.05)
    with pytest.raises(ValueError):
        _core.generate(spec, None, misaligned(np.zeros((3, 3))), "cpu", None)
    with pytest.raises(ValueError):
        _core.stats(misaligned(np.zeros((4, 3))), spec, None, 10)
    with pytest.raises(ValueError):
        poisson_lab.sample_mesh(misaligned(np.zeros((3, 2))), np.array([[0, 1, 2]]), 0.1)


def test_the_defaults_shown_are_the_cores():
    for f in (poisson_lab.generate, pld.generate, _args.spec):
        params = inspect.signature(f).parameters
        assert params["k"].default == _core.DEFAULT_K == 30
        assert params["gamma"].default == _core.DEFAULT_GAMMA == 1.0

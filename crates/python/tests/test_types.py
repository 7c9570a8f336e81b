"""Every public function with its documented types: ``mypy --strict`` checks this file
(``scripts/python.sh``), and pytest runs it, so the types and the behaviour agree."""

from __future__ import annotations

from typing import Any, Dict, List

import numpy as np
from numpy.typing import NDArray

import poisson_lab
from poisson_lab import mri
from poisson_lab.qmc import PoissonDisk


def test_every_function_with_its_types() -> None:
    pts: NDArray[np.float64] = poisson_lab.generate(2, 0.05, seed=1, threads=1)
    corners = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float64)
    tri = np.array([[0, 1, 2]])
    on_mesh: NDArray[np.float64] = poisson_lab.sample_mesh(corners, tri, 0.1, seed=1)
    faced, face, uv = poisson_lab.sample_mesh(corners, tri, count=20, return_faces=True)
    face_ids: NDArray[np.int64] = face
    mesh_measures: Dict[str, Any] = poisson_lab.mesh_stats(on_mesh, corners, tri, 0.1)
    assert len(faced) == len(face_ids) == len(uv) == 20 and mesh_measures["count"] > 5
    axes: NDArray[np.float64] = poisson_lab.generate(2, [0.03, 0.06], seed=1)
    counted: NDArray[np.float64] = poisson_lab.generate(3, count=100, progressive=True)
    picture = np.full((16, 16), 128, dtype=np.uint8)
    field: NDArray[np.float64] = poisson_lab.generate(
        2, density=picture, rmin=0.02, rmax=0.05, gamma=1.5, invert=True
    )

    def radii(p: NDArray[np.float64]) -> NDArray[np.float64]:
        out: NDArray[np.float64] = 0.02 + 0.02 * p[:, 0]
        return out

    called: NDArray[np.float64] = poisson_lab.generate(2, density=radii, rmin=0.02, rmax=0.04)
    ramp: NDArray[np.float64] = poisson_lab.generate(
        3, density="gradient:2", rmin=0.08, rmax=0.2
    )
    square: Dict[str, Any] = {
        "type": "Polygon",
        "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]],
    }
    inside: NDArray[np.float64] = poisson_lab.generate(
        2, 0.05, polygon=square, initial=np.array([[0.5, 0.5]])
    )
    for a in (pts, axes, counted, field, called, ramp, inside):
        assert a.dtype == np.float64 and len(a) > 0
    relaxed: NDArray[np.float64] = poisson_lab.relax(
        pts, periodic=[True, False], iterations=3, sigma=1.0, step=0.3, keep_radius=0.04,
        threads=1,
    )
    assert relaxed.shape == pts.shape
    s: Dict[str, Any] = poisson_lab.stats(pts, 0.05, probes=100)
    assert s["pairs_closer_than_radius"] == 0
    sp: Dict[str, Any] = poisson_lab.spectrum([pts, pts], radius=0.05, frequencies=32)
    assert len(sp["radial"]) > 0
    mask: NDArray[Any] = poisson_lab.blue_noise((16, 16), output="ranks")
    levels: List[Dict[str, Any]] = poisson_lab.mask_spectrum(mask, levels=[0.5])
    assert levels[0]["ones"] == 128
    m = mri.poisson((64, 64), 4.0, calib=(8, 8), seed=2)
    assert not isinstance(m, tuple) and m.shape == (64, 64)
    engine = PoissonDisk(2, radius=0.1, rng=3)
    more: NDArray[np.float64] = engine.random(10)
    assert more.shape == (10, 2) and poisson_lab.MAX_DIM >= 3

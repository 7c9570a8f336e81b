"""Several classes at once (issue 48): ``generate(classes=...)`` gives the CLI's points and
classes, exact counts, every radius kept by ``stats(classes=...)``; bad input raises
ValueError naming the argument."""

import subprocess

import numpy as np
import pytest

import poisson_lab as pl


RADII = [0.03, 0.02, 0.015]


def test_points_and_classes_match_the_cli_and_keep_every_radius(cli_exe):
    points, classes = pl.generate(2, classes=RADII, seed=3)
    assert points.shape[1] == 2 and classes.dtype == np.uint32 and len(classes) == len(points)
    assert set(np.unique(classes)) == {0, 1, 2}
    out = subprocess.run([cli_exe, "generate", "--classes", "0.03,0.02,0.015", "--seed", "3",
                          "--format", "npy"], capture_output=True, check=True).stdout
    import io
    cli = np.load(io.BytesIO(out))
    assert np.array_equal(cli[:, :2], points) and np.array_equal(cli[:, 2], classes)
    st = pl.stats(points, classes=classes, class_radii=RADII)
    assert st["violations"] == 0 and st["classes"] == 3
    st = pl.stats(points, classes=classes, class_radii=[0.05, 0.02, 0.015])
    assert st["violations"] > 0


def test_counts_domains_and_densities():
    points, classes = pl.generate(2, classes=RADII, class_count=[120, 240, 480], shape="ball",
                                  class_density=[None, "gradient", None], seed=1)
    assert list(np.bincount(classes)) == [120, 240, 480]
    assert np.all(np.hypot(points[:, 0] - 0.5, points[:, 1] - 0.5) < 0.5)
    left = np.sum((classes == 1) & (points[:, 0] < 0.5))
    assert left > 1.3 * np.sum((classes == 1) & (points[:, 0] >= 0.5))
    m = [[0.03, 0.02], [0.02, 0.02]]
    points, classes = pl.generate(2, classes=[0.03, 0.02], class_rule=m)
    assert pl.stats(points, classes=classes, class_radii=[0.03, 0.02], class_rule=m)["violations"] == 0


@pytest.mark.parametrize("kw, name", [
    (dict(classes=[0.03, -1.0]), "classes"),
    (dict(classes=[0.03, float("nan")]), "classes"),
    (dict(classes=[0.03, 0.02], class_rule=[[0.03, 0.01], [0.02, 0.02]]), "symmetric"),
    (dict(classes=[0.03, 0.02], class_count=[10]), "class_count"),
    (dict(classes=[0.03, 0.02], class_count=[10, 0]), "class_count"),
    (dict(classes=[0.03, 0.02], class_rule="nope"), "class_rule"),
    (dict(classes=[0.03, 0.02], radius=0.1), "classes"),
    (dict(classes=[0.6, 0.2], periodic=True), "periodic"),
    (dict(radius=[0.02, 0.03], stable=True), "stable"),
    (dict(radius=0.02, stable=True, algorithm="dart"), "stable"),
    (dict(radius=0.02, stable=True, progressive=True), "stable"),
    (dict(radius=0.02, seed=-1), "seed"),
    (dict(radius=0.02, seed=1 << 64), "seed"),
])
def test_bad_input_names_its_argument(kw, name):
    with pytest.raises(ValueError, match=name):
        pl.generate(2, **kw)


def test_dask_generate_gives_the_points_and_classes():
    pytest.importorskip("dask")
    from poisson_lab import dask as pld
    frame = pld.generate(2, classes=RADII, class_count=[50, 100, 200], seed=2)
    got = frame.compute()
    points, classes = pl.generate(2, classes=RADII, class_count=[50, 100, 200], seed=2)
    assert np.array_equal(got[["x0", "x1"]].to_numpy(), points)
    assert np.array_equal(got["class"].to_numpy(), classes)
    with pytest.raises(ValueError, match="class_count"):
        pld.generate(2, classes=RADII, class_count=[5, 0, 1])


def test_periodic_classes_keep_their_radii_across_the_seams():
    points, classes = pl.generate(2, classes=RADII, periodic=True, seed=5)
    torus = pl.stats(points, classes=classes, class_radii=RADII, periodic=True)
    assert torus["violations"] == 0
    points, classes = pl.generate(2, classes=RADII, seed=5)
    assert pl.stats(points, classes=classes, class_radii=RADII, periodic=True)["violations"] > 0


def test_a_stable_set_matches_the_cli_and_dask(cli_exe):
    import io
    points = pl.generate(2, 0.01, stable=True, seed=4)
    assert points.ndim == 2 and points.shape[1] == 2 and len(points) > 4000
    out = subprocess.run([cli_exe, "generate", "--stable", "--radius", "0.01", "--seed", "4",
                          "--format", "npy"], capture_output=True, check=True).stdout
    assert np.array_equal(np.load(io.BytesIO(out)), points)
    assert pl.stats(points, 0.01)["pairs_closer_than_radius"] == 0
    assert len(pl.generate(2, count=600, stable=True)) == 600
    pytest.importorskip("dask")
    from poisson_lab import dask as pld
    got = pld.generate(2, 0.01, stable=True, seed=4).compute()
    assert np.array_equal(got[["x0", "x1"]].to_numpy(), points)


def test_placed_points_of_each_class_lead_the_set():
    start = np.array([[0.5, 0.5], [0.25, 0.75]])
    points, classes = pl.generate(2, classes=RADII, class_count=[40, 80, 160],
                                  initial=(start, [0, 2]))
    assert np.array_equal(points[:2], start) and list(classes[:2]) == [0, 2]
    assert list(np.bincount(classes)) == [40, 80, 160]
    assert pl.stats(points, classes=classes, class_radii=RADII)["violations"] == 0
    with pytest.raises(ValueError, match="initial"):
        pl.generate(2, classes=RADII, initial=start)
    stable = pl.generate(2, 0.02, stable=True, initial=start)
    assert np.array_equal(stable[:2], start)

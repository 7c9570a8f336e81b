"""Every argument of the front end against the CLI: the same options give the same points
(``np.array_equal`` with ``poisson-lab generate --out x.npy``) and the same measures
(``stats`` equals ``poisson-lab stats --json``); every bad value is a ``ValueError`` naming
its argument.

The CLI is ``$POISSON_LAB_BIN``, else the workspace's ``target/debug/poisson-lab`` (built by
``cargo test`` before ``scripts/python.sh`` runs in CI); a missing binary fails the tests
with how to build it.
"""

import json
import struct
import subprocess
import zlib

import numpy as np
import pytest

import poisson_lab

@pytest.fixture(scope="module")
def cli(cli_exe):
    exe = cli_exe

    def run(*args):
        out = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
        assert out.returncode == 0, out.stderr
        return out.stdout

    return run


def cli_points(cli, tmp_path, *flags):
    out = tmp_path / "cli.npy"
    cli("generate", *flags, "--out", out)
    return np.load(out)


def png_grey(path, pixels):
    """A grey 8-bit PNG (the CLI's picture format), written with zlib alone."""
    h, w = pixels.shape
    raw = b"".join(b"\x00" + bytes(row) for row in pixels.astype(np.uint8))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    header = struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
                     + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def picture():
    """A 48x64 grey ramp with a dark disc: dense on the left and in the disc."""
    y, x = np.mgrid[:48, :64]
    v = (x * 4).clip(0, 255)
    v[(x - 40) ** 2 + (y - 20) ** 2 < 100] = 0
    return v.astype(np.uint8)


def test_density_picture_equals_the_cli(cli, tmp_path):
    img = picture()
    png_grey(tmp_path / "d.png", img)
    for gamma, invert in [(1.0, False), (2.0, True)]:
        ours = poisson_lab.generate(2, density=img, rmin=0.01, rmax=0.05, gamma=gamma,
                                    invert=invert, seed=3)
        flags = ["--density", tmp_path / "d.png", "--rmin", 0.01, "--rmax", 0.05,
                 "--gamma", gamma, "--seed", 3] + (["--invert"] if invert else [])
        assert np.array_equal(ours, cli_points(cli, tmp_path, *flags))
        assert len(ours) > 300
    # An exact count over the picture: its shape kept, its scale searched (--count N).
    counted = poisson_lab.generate(2, count=500, density=img, rmin=0.01, rmax=0.05, seed=3)
    assert counted.shape == (500, 2)
    flags = ["--count", 500, "--density", tmp_path / "d.png", "--rmin", 0.01, "--rmax", 0.05,
             "--seed", 3]
    assert np.array_equal(counted, cli_points(cli, tmp_path, *flags))
    # A float picture holds v itself: value / 255 is the same field.
    as_float = poisson_lab.generate(2, density=img / 255.0, rmin=0.01, rmax=0.05, seed=3)
    assert np.array_equal(as_float, poisson_lab.generate(2, density=img, rmin=0.01,
                                                         rmax=0.05, seed=3))
    s = poisson_lab.stats(as_float, density=img, rmin=0.01, rmax=0.05, probes=2000)
    assert s["pairs_closer_than_radius"] == 0 and s["density_fidelity"] is not None


def test_a_callable_density_is_its_picture(tmp_path):
    def field(p):
        return 0.01 + 0.03 * p[:, 0]

    calls = []

    def counted(p):
        calls.append(len(p))
        return field(p)

    pts = poisson_lab.generate(2, density=counted, rmin=0.01, rmax=0.04, seed=5)
    # Sampled at the centres of a picture with pixels rmin / 2 wide, row 0 at the top.
    w = h = 200
    xs = (np.arange(w) + 0.5) / w
    v = np.tile((field(np.stack([xs, xs], 1)) - 0.01) / 0.03, (h, 1))
    assert np.array_equal(pts, poisson_lab.generate(2, density=v, rmin=0.01, rmax=0.04,
                                                    seed=5))
    assert max(calls) <= 65536 and sum(calls) == w * h
    s = poisson_lab.stats(pts, density=v, rmin=0.01, rmax=0.04, probes=1000)
    assert s["pairs_closer_than_radius"] == 0
    left = (pts[:, 0] < 0.5).sum()
    assert left > 1.5 * (len(pts) - left)
    # rmin and rmax default to the smallest and largest radius the callable gives.
    assert len(poisson_lab.generate(2, density=field, seed=5)) > 100


def test_gradient_in_3d_equals_the_cli(cli, tmp_path):
    ours = poisson_lab.generate(3, density="gradient:1", rmin=0.05, rmax=0.15, seed=2)
    theirs = cli_points(cli, tmp_path, "--dim", 3, "--density", "gradient:1", "--rmin", 0.05,
                        "--rmax", 0.15, "--seed", 2)
    assert np.array_equal(ours, theirs)


def test_initial_points_equal_the_cli(cli, tmp_path):
    start = np.array([[0.5, 0.5], [0.1, 0.9], [0.8, 0.2]])
    np.save(tmp_path / "init.npy", start)
    ours = poisson_lab.generate(2, radius=0.04, initial=start, seed=4)
    assert np.array_equal(ours[:3], start)
    theirs = cli_points(cli, tmp_path, "--radius", 0.04, "--initial", tmp_path / "init.npy",
                        "--seed", 4)
    assert np.array_equal(ours, theirs)
    # Any (m, d) array-like; an exact count includes the initial points.
    assert poisson_lab.generate(2, count=200, initial=start.tolist(), seed=1).shape == (200, 2)


SQUARE_WITH_HOLE = {
    "type": "Polygon",
    "coordinates": [
        [[0, 0], [2, 0], [2, 1], [0, 1], [0, 0]],
        [[0.5, 0.25], [0.5, 0.75], [1.5, 0.75], [1.5, 0.25], [0.5, 0.25]],
    ],
}


class Shape:
    """Anything with ``__geo_interface__`` (as shapely's geometries), tuples included."""

    @property
    def __geo_interface__(self):
        rings = SQUARE_WITH_HOLE["coordinates"]
        return {"type": "Polygon", "coordinates": tuple(tuple(map(tuple, r)) for r in rings)}


def test_polygon_equals_the_cli(cli, tmp_path):
    (tmp_path / "p.geojson").write_text(json.dumps(SQUARE_WITH_HOLE))
    ours = poisson_lab.generate(2, radius=0.03, polygon=SQUARE_WITH_HOLE, seed=6)
    theirs = cli_points(cli, tmp_path, "--radius", 0.03, "--polygon", tmp_path / "p.geojson",
                        "--seed", 6)
    assert np.array_equal(ours, theirs)
    inside_hole = ((ours[:, 0] > 0.5) & (ours[:, 0] < 1.5) & (ours[:, 1] > 0.25)
                   & (ours[:, 1] < 0.75))
    assert not inside_hole.any() and ours[:, 0].max() > 1.5
    assert np.array_equal(ours, poisson_lab.generate(2, radius=0.03, polygon=Shape(), seed=6))
    feature = {"type": "Feature", "properties": {}, "geometry": SQUARE_WITH_HOLE}
    assert np.array_equal(ours, poisson_lab.generate(2, radius=0.03, polygon=feature, seed=6))
    s = poisson_lab.stats(ours, 0.03, polygon=SQUARE_WITH_HOLE, probes=1000)
    assert s["pairs_closer_than_radius"] == 0


def test_per_axis_radii_equal_the_cli(cli, tmp_path):
    ours = poisson_lab.generate(2, radius=[0.02, 0.05], seed=7)
    theirs = cli_points(cli, tmp_path, "--radius", "0.02,0.05", "--seed", 7)
    assert np.array_equal(ours, theirs)
    assert np.array_equal(ours, poisson_lab.generate(2, radius=np.array([0.02, 0.05]), seed=7))
    s = poisson_lab.stats(ours, [0.02, 0.05], probes=1000)
    assert s["pairs_closer_than_radius"] == 0
    # A count keeps the ellipse's shape and searches its scale.
    assert poisson_lab.generate(2, radius=None, count=300, seed=1).shape == (300, 2)


def test_threads_are_forwarded_and_change_nothing(cli, tmp_path):
    one = poisson_lab.generate(2, radius=0.004, threads=1, seed=8)
    two = poisson_lab.generate(2, radius=0.004, threads=2, seed=8)
    every = poisson_lab.generate(2, radius=0.004, seed=8)
    assert np.array_equal(one, two) and np.array_equal(one, every)
    assert np.array_equal(one, cli_points(cli, tmp_path, "--radius", 0.004, "--seed", 8,
                                          "--threads", 1))


def test_stats_is_the_cli_json_as_a_dict(cli, tmp_path):
    pts = poisson_lab.generate(2, radius=0.03, seed=9)
    np.save(tmp_path / "s.npy", pts)
    theirs = json.loads(cli("stats", tmp_path / "s.npy", "--radius", 0.03, "--json",
                            "--probes", 5000))
    ours = poisson_lab.stats(pts, 0.03, probes=5000)
    assert isinstance(ours, dict) and ours == theirs
    img = picture()
    pts = poisson_lab.generate(2, density=img, rmin=0.01, rmax=0.05, seed=3)
    np.save(tmp_path / "f.npy", pts)
    png_grey(tmp_path / "d.png", img)
    theirs = json.loads(cli("stats", tmp_path / "f.npy", "--density", tmp_path / "d.png",
                            "--rmin", 0.01, "--rmax", 0.05, "--json", "--probes", 3000))
    assert poisson_lab.stats(pts, density=img, rmin=0.01, rmax=0.05, probes=3000) == theirs


def test_spectrum_returns_arrays():
    sets = [poisson_lab.generate(2, radius=0.02, periodic=True, seed=s) for s in range(2)]
    sp = poisson_lab.spectrum(sets, radius=0.02, periodic=True)
    for key in ["frequencies", "radial", "anisotropy_db"]:
        assert isinstance(sp[key], np.ndarray) and sp[key].dtype == np.float64
    assert len(sp["frequencies"]) == len(sp["radial"]) == len(sp["anisotropy_db"]) > 10
    assert isinstance(sp["effective_nyquist"], float) and isinstance(sp["windowed"], bool)


def bad(word, call):
    with pytest.raises(ValueError) as e:
        call()
    assert word in str(e.value), str(e.value)


def test_bad_new_arguments_name_themselves():
    img = picture()
    g = poisson_lab.generate
    bad("density", lambda: g(2, density=img.astype(np.int32), rmin=0.01, rmax=0.05))
    bad("density", lambda: g(2, density=img / 100.0, rmin=0.01, rmax=0.05))
    bad("density", lambda: g(2, density=np.zeros((2, 2, 2)), rmin=0.01, rmax=0.05))
    bad("density", lambda: g(2, density=np.zeros((0, 4)), rmin=0.01, rmax=0.05))
    bad("density", lambda: g(2, density="gradient:x", rmin=0.01, rmax=0.05))
    bad("density", lambda: g(2, density="gradient:2", rmin=0.01, rmax=0.05))
    bad("density", lambda: g(3, density=img, rmin=0.01, rmax=0.05))
    bad("density", lambda: g(2, density=lambda p: p[:10, 0], rmin=0.01, rmax=0.05))
    bad("density", lambda: g(2, density=lambda p: -p[:, 0], rmin=0.01, rmax=0.05))
    bad("rmin", lambda: g(2, density=img))
    bad("rmin", lambda: g(2, density=img, rmin=-1, rmax=0.05))
    bad("rmax", lambda: g(2, density=img, rmin=0.01, rmax=float("nan")))
    bad("gamma", lambda: g(2, density=img, rmin=0.01, rmax=0.05, gamma=0))
    bad("exclusive", lambda: g(2, radius=0.1, density=img, rmin=0.01, rmax=0.05))
    bad("initial", lambda: g(2, radius=0.1, initial=np.zeros((3, 3))))
    bad("initial", lambda: g(2, radius=0.1, initial=[[0.1, np.nan]]))
    bad("initial", lambda: g(2, radius=0.1, initial="points.csv"))
    bad("polygon", lambda: g(2, radius=0.1, polygon=42))
    bad("polygon", lambda: g(2, radius=0.1, polygon="{not json"))
    bad("polygon", lambda: g(2, radius=0.1, polygon={"type": "Point", "coordinates": [0, 0]}))
    bad("polygon", lambda: g(3, radius=0.1, polygon=SQUARE_WITH_HOLE))
    bad("polygon", lambda: g(2, radius=0.1, polygon=SQUARE_WITH_HOLE, shape="ball"))
    bad("polygon", lambda: g(2, radius=0.1, shape="polygon"))
    bad("radius", lambda: g(2, radius=[]))
    bad("radius", lambda: g(2, radius=[0.1, 0.1, 0.1]))
    bad("radius", lambda: g(2, radius=[0.1, -0.1]))
    bad("radius", lambda: g(2, radius="wide"))
    bad("threads", lambda: g(2, radius=0.1, threads=1.5))

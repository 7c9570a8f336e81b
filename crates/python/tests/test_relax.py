"""poisson_lab.relax: the CLI's bytes, a low band far below the Poisson start's by numpy's own
FFT-free periodogram, the spacing guarantee, and errors that name the keyword."""

import subprocess

import numpy as np
import pytest

import poisson_lab


def low_band(p):
    n = len(p)
    top = 0.4 * np.sqrt(n)
    m = int(np.ceil(top))
    k = np.array([(x, y) for x in range(-m, m + 1) for y in range(-m, m + 1)
                  if 0 < x * x + y * y < top * top], float)
    s = np.abs(np.exp(2j * np.pi * p @ k.T).sum(0)) ** 2 / n
    return s.mean()


def test_relax_gives_the_clis_bytes_and_keeps_its_radius(cli_exe, tmp_path):
    start = poisson_lab.generate(2, count=1024, periodic=True, seed=3)
    src = tmp_path / "start.npy"
    np.save(src, start)
    out = tmp_path / "relaxed.npy"
    subprocess.run([cli_exe, "relax", str(src), "--periodic", "--keep-radius", "0.025",
                    "--out", str(out)], check=True, capture_output=True)
    ours = poisson_lab.relax(start, periodic=True, keep_radius=0.025)
    assert np.array_equal(ours, np.load(out))
    assert np.array_equal(start, np.load(src)), "the input is left as it was"
    assert low_band(ours) < 0.02 * low_band(start)
    d = ours[:, None, :] - ours[None, :, :]
    d -= np.round(d)
    dist = np.sqrt((d ** 2).sum(-1)) + np.eye(len(ours))
    assert dist.min() >= 0.025
    # One bool per axis: x wraps, y is walled.
    walled = poisson_lab.relax(start, periodic=[True, False], iterations=10, threads=1)
    assert np.array_equal(walled, poisson_lab.relax(start, periodic=[True, False],
                                                    iterations=10, threads=2))


def test_bad_keywords_are_named():
    pts = np.random.default_rng(0).random((50, 2))
    for kw, name in [(dict(iterations=0), "iterations"), (dict(sigma=float("nan")), "sigma"),
                     (dict(keep_radius=-1.0), "keep_radius"), (dict(periodic=[True]), "periodic"),
                     (dict(bounds=(0.0, 0.5)), "outside")]:
        with pytest.raises(ValueError, match=name):
            poisson_lab.relax(pts, **kw)


def test_generate_gbn_gives_the_clis_bytes(cli_exe, tmp_path):
    out = tmp_path / "gbn.npy"
    subprocess.run([cli_exe, "generate", "--radius", "0.03", "--periodic", "--seed", "5",
                    "--algorithm", "gbn", "--iterations", "30", "--keep-radius",
                    "--out", str(out)], check=True, capture_output=True)
    ours = poisson_lab.generate(2, 0.03, periodic=True, seed=5, algorithm="gbn",
                                iterations=30, keep_radius=True)
    assert np.array_equal(ours, np.load(out))
    d = ours[:, None, :] - ours[None, :, :]
    d -= np.round(d)
    dist = np.sqrt((d ** 2).sum(-1)) + np.eye(len(ours))
    assert dist.min() >= 0.03
    plain = poisson_lab.generate(2, 0.03, periodic=True, seed=5)
    assert low_band(ours) < 0.2 * low_band(plain)
    for kw, name in [(dict(shape="ball"), "box"), (dict(keep_radius=True, count=100), "keep_radius"),
                     (dict(device="gpu"), "device")]:
        args = dict(algorithm="gbn")
        args.update(kw)
        if "count" not in args:
            args["radius"] = 0.05
        with pytest.raises(ValueError, match=name):
            poisson_lab.generate(2, **args)
    with pytest.raises(ValueError, match="iterations"):
        poisson_lab.generate(2, 0.05, iterations=5)


def test_lloyd_gives_the_clis_bytes_and_spreads_white_noise(cli_exe, tmp_path):
    start = np.random.default_rng(4).random((800, 2))
    src = tmp_path / "white.npy"
    np.save(src, start)
    out = tmp_path / "lloyd.npy"
    subprocess.run([cli_exe, "relax", str(src), "--method", "lloyd", "--iterations", "20",
                    "--out", str(out)], check=True, capture_output=True)
    ours = poisson_lab.relax(start, method="lloyd", iterations=20)
    assert np.array_equal(ours, np.load(out))
    dist = lambda p: (np.sqrt(((p[:, None, :] - p[None, :, :]) ** 2).sum(-1))
                      + np.eye(len(p))).min()
    assert dist(ours) > 10 * dist(start)
    assert ours.min() >= 0.0 and ours.max() < 1.0
    three = poisson_lab.relax(np.random.default_rng(5).random((300, 3)), method="lloyd",
                              iterations=5, periodic=True)
    assert three.shape == (300, 3)
    for kw, name in [(dict(method="cvt"), "method"), (dict(method=3), "method"),
                     (dict(device="tpu"), "device")]:
        with pytest.raises(ValueError, match=name):
            poisson_lab.relax(start, **kw)
    with pytest.raises(ValueError, match="2 or 3 axes"):
        poisson_lab.relax(np.random.default_rng(6).random((30, 4)), method="lloyd")


def test_device_gpu_is_the_gpu_build_or_a_clear_error():
    pts = poisson_lab.generate(2, count=256, periodic=True, seed=1)
    try:
        on_gpu = poisson_lab.relax(pts, periodic=True, iterations=5, device="gpu")
    except ValueError as e:
        assert "gpu" in str(e) and ("maturin develop --features gpu" in str(e) or "device" in str(e))
        return
    assert np.array_equal(on_gpu, poisson_lab.relax(pts, periodic=True, iterations=5))


def test_a_radius_field_relaxes_as_the_cli_does(cli_exe, tmp_path):
    field = ["--density", "gradient", "--rmin", "0.01", "--rmax", "0.03"]
    out = tmp_path / "field-gbn.npy"
    subprocess.run([cli_exe, "generate", "--seed", "5", "--algorithm", "gbn", "--iterations",
                    "20", "--keep-radius", *field, "--out", str(out)], check=True,
                   capture_output=True)
    ours = poisson_lab.generate(2, density="gradient", rmin=0.01, rmax=0.03, seed=5,
                                algorithm="gbn", iterations=20, keep_radius=True)
    assert np.array_equal(ours, np.load(out))
    start = poisson_lab.generate(2, density="gradient", rmin=0.01, rmax=0.03, seed=6)
    src = tmp_path / "field-start.npy"
    np.save(src, start)
    rel = tmp_path / "field-relaxed.npy"
    subprocess.run([cli_exe, "relax", str(src), "--iterations", "15", "--keep-field", *field,
                    "--out", str(rel)], check=True, capture_output=True)
    relaxed = poisson_lab.relax(start, iterations=15, density="gradient", rmin=0.01, rmax=0.03,
                                keep_field=True)
    assert np.array_equal(relaxed, np.load(rel))
    r = 0.01 + 0.02 * relaxed[:, 0]
    d = np.sqrt(((relaxed[:, None, :] - relaxed[None, :, :]) ** 2).sum(-1)) + np.eye(len(r))
    assert (d >= np.maximum(r[:, None], r[None, :])).all(), "the field's rule holds"
    for kw, name in [(dict(method="lloyd"), "density"), (dict(keep_radius=0.01), "density"),
                     (dict(density=None, keep_field=True), "keep_field")]:
        args = dict(density="gradient", rmin=0.01, rmax=0.03)
        args.update(kw)
        with pytest.raises(ValueError, match=name):
            poisson_lab.relax(start, **args)

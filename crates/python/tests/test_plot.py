"""Stipples and tours from Python (issue 47): the CLI's bytes, exact counts, the tour's
order, the pen-up length, bad arguments named."""

import subprocess

import numpy as np
import pytest

import poisson_lab


def ramp():
    return np.tile(np.linspace(0.0, 1.0, 48), (32, 1))


def cli(cli_exe, *args):
    r = subprocess.run([cli_exe, *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r


def test_stipple_gives_the_cli_dots(cli_exe, tmp_path):
    pic = tmp_path / "ramp.png"
    from PIL import Image
    Image.fromarray((ramp() * 255).round().astype(np.uint8)).save(pic)
    for method in ["capacity", "lloyd", "curve"]:
        out = tmp_path / f"{method}.npy"
        cli(cli_exe, "stipple", pic, "--count", 800, "--method", method, "--out", out)
        got = poisson_lab.stipple(pic, 800, method=method)
        assert got.shape == (800, 2)
        assert np.array_equal(got, np.load(out)), method
    pts, tone = poisson_lab.stipple(str(pic), 800, return_tone=True)
    assert tone.shape == (800,) and (tone >= 0).all() and (tone <= 1).all()
    # Dark is ink: more dots on the dark (left) half.
    assert (pts[:, 0] < 0.5).sum() > 2 * (pts[:, 0] > 0.5).sum()


def test_tour_and_pen_up_length_match_the_cli(cli_exe, tmp_path):
    out = tmp_path / "tour.npy"
    cli(cli_exe, "generate", "--count", 3000, "--seed", 5, "--order", "tour", "--out", out)
    plain = poisson_lab.generate(2, count=3000, seed=5)
    order = poisson_lab.tour(plain)
    assert sorted(order.tolist()) == list(range(3000))
    assert np.array_equal(plain[order], np.load(out))
    st = json_stats(cli_exe, out)
    assert poisson_lab.pen_up_length(plain[order]) == pytest.approx(st["pen_up_length"], rel=1e-12)
    assert poisson_lab.pen_up_length(plain[order]) < 0.1 * poisson_lab.pen_up_length(plain)


def json_stats(cli_exe, path):
    import json
    return json.loads(cli(cli_exe, "stats", path, "--tour", "--json").stdout)


def test_bad_arguments_are_named():
    with pytest.raises(ValueError, match="count"):
        poisson_lab.stipple(ramp(), 0)
    with pytest.raises(ValueError, match="method"):
        poisson_lab.stipple(ramp(), 10, method="voronoi")
    with pytest.raises(ValueError, match="gamma"):
        poisson_lab.stipple(ramp(), 10, gamma=-1.0)
    with pytest.raises(ValueError, match="points"):
        poisson_lab.tour(np.zeros(5))

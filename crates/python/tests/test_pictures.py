"""Pictures as people have them (issue 47): a file's path or bytes in any format, a PIL image,
and grey, RGB, RGBA and 16-bit arrays give the set the CLI gives for the same picture."""

import subprocess

import numpy as np
import pytest

import poisson_lab

PIL = pytest.importorskip("PIL.Image", reason="pillow is installed by scripts/python.sh")

FIELD = dict(dim=2, rmin=0.01, rmax=0.05, seed=2)


def photo():
    """A colour picture with smooth tones and a hard-edged square."""
    y, x = np.mgrid[0:48, 0:80]
    rgb = np.stack([x * 3, y * 5, 255 - x * 3], axis=2).astype(np.uint8)
    rgb[10:30, 20:40] = (200, 30, 30)
    return rgb


def cli_set(cli_exe, tmp_path, picture):
    out = tmp_path / "cli.npy"
    r = subprocess.run([cli_exe, "generate", "--density", str(picture), "--rmin", "0.01",
                        "--rmax", "0.05", "--seed", "2", "--out", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return np.load(out)


@pytest.mark.parametrize("ext", ["png", "jpg", "tif", "webp", "bmp"])
def test_a_path_bytes_and_a_pil_image_give_the_cli_set(cli_exe, tmp_path, ext):
    path = tmp_path / f"photo.{ext}"
    kwargs = {"lossless": True} if ext == "webp" else {}
    PIL.fromarray(photo()).save(path, **kwargs)
    want = cli_set(cli_exe, tmp_path, path)
    assert np.array_equal(poisson_lab.generate(density=path, **FIELD), want)
    assert np.array_equal(poisson_lab.generate(density=str(path), **FIELD), want)
    assert np.array_equal(poisson_lab.generate(density=path.read_bytes(), **FIELD), want)
    if ext != "jpg":  # PIL's JPEG decoder rounds unlike the image crate's.
        with PIL.open(path) as img:
            assert np.array_equal(poisson_lab.generate(density=img, **FIELD), want)


def test_arrays_of_every_depth_and_alpha(cli_exe, tmp_path):
    rgb = photo()
    path = tmp_path / "photo.png"
    PIL.fromarray(rgb).save(path)
    want = cli_set(cli_exe, tmp_path, path)
    assert np.array_equal(poisson_lab.generate(density=rgb, **FIELD), want)
    opaque = np.concatenate([rgb, np.full(rgb.shape[:2] + (1,), 255, np.uint8)], axis=2)
    assert np.array_equal(poisson_lab.generate(density=opaque, **FIELD), want)
    # 16 bits keep their depth: 257 v16 is the 8-bit value exactly.
    grey16 = (rgb[:, :, 1].astype(np.uint16) * 257)
    grey8 = rgb[:, :, 1]
    assert np.array_equal(poisson_lab.generate(density=grey16, **FIELD),
                          poisson_lab.generate(density=grey8, **FIELD))
    # A transparent black picture is white paper: the sparsest set.
    clear = np.zeros((8, 8, 4), np.uint8)
    white = np.full((8, 8), 255, np.uint8)
    assert np.array_equal(poisson_lab.generate(density=clear, **FIELD),
                          poisson_lab.generate(density=white, **FIELD))


def test_bad_pictures_name_density(tmp_path):
    cut = tmp_path / "cut.jpg"
    PIL.fromarray(photo()).save(cut)
    cut.write_bytes(cut.read_bytes()[:200])
    with pytest.raises(ValueError, match="density"):
        poisson_lab.generate(density=cut, **FIELD)
    with pytest.raises(ValueError, match="no such file"):
        poisson_lab.generate(density=str(tmp_path / "missing.png"), **FIELD)
    with pytest.raises(ValueError, match="density"):
        poisson_lab.generate(density=np.zeros((4, 4, 2), np.uint8), **FIELD)

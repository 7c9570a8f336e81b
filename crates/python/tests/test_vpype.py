"""The vpype plug-in (issue 47, crates/python/vpype-poisson): `poisson`, `stipple IMAGE` and
`tour` registered under `vpype.plugins`, run through vpype itself, give the dots the CLI
writes for the same arguments (positions within the CLI's 0.001 mm rounding, the same order,
the same pen-up length). scripts/python.sh installs vpype and the plug-in."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import vpype as vp  # noqa: E402  (scripts/python.sh installs it: no skip)
import vpype_cli  # noqa: E402

MM = 96.0 / 25.4


def dots(doc):
    """Every path's first point of a vpype document, in mm, in order."""
    out = []
    for layer in doc.layers.values():
        for line in layer:
            out.append([line[0].real / MM, line[0].imag / MM])
    return np.array(out)


def cli_svg(cli_exe, tmp_path, *args):
    out = tmp_path / "cli.svg"
    r = subprocess.run([cli_exe, *map(str, args), "--dot-style", "point", "--out", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return dots(vp.read_multilayer_svg(str(out), quantization=0.01))


def test_the_plugin_registers_its_commands():
    exe = Path(sys.executable).parent / "vpype"
    r = subprocess.run([str(exe), "--help"], capture_output=True, text=True, check=True)
    for name in ["poisson", "stipple", "tour"]:
        assert f"    {name} " in r.stdout, r.stdout


def test_stipple_and_tour_give_the_cli_dots(cli_exe, tmp_path):
    from PIL import Image
    pic = tmp_path / "ramp.png"
    ramp = np.tile(np.linspace(0, 255, 60), (40, 1)).round().astype(np.uint8)
    Image.fromarray(ramp).save(pic)
    doc = vpype_cli.execute(f"stipple -n 700 --page-size a4 --margin 15mm {pic} tour")
    ours = dots(doc)
    cli = cli_svg(cli_exe, tmp_path, "stipple", pic, "--count", 700, "--page", "a4", "--margin",
                  15, "--order", "tour")
    assert ours.shape == cli.shape == (700, 2)
    assert np.abs(ours - cli).max() < 2e-3
    assert doc.length() < 1e-6  # dots: no pen-down travel


def test_poisson_fills_the_margins_like_generate(cli_exe, tmp_path):
    doc = vpype_cli.execute("poisson -n 500 -s 3 --page-size 100mmx100mm --margin 5mm")
    ours = dots(doc)
    cli = cli_svg(cli_exe, tmp_path, "generate", "--count", 500, "--seed", 3, "--page",
                  "100x100mm", "--margin", 5)
    assert np.abs(ours - cli).max() < 2e-3
    assert (ours >= 5 - 1e-9).all() and (ours <= 95 + 1e-9).all()
    # tour over any layer shortens the pen-up travel.
    toured = vpype_cli.execute("poisson -n 500 -s 3 --page-size 100mmx100mm tour")
    assert toured.pen_up_length() < 0.3 * doc.pen_up_length()

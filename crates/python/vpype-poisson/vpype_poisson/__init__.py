"""vpype commands from poisson-lab (registered under the ``vpype.plugins`` entry point):

- ``poisson``: a blue-noise set of dots over the page's margins, as ``poisson-lab generate
  --page ... --dot-style point`` places it;
- ``stipple IMAGE``: exactly N dots whose ink follows the picture's tone, as ``poisson-lab
  stipple IMAGE --page ... --dot-style point`` places them;
- ``tour``: each layer's paths in the order of poisson-lab's tour through their first points.

A dot is a path of one point twice (vpype keeps it; the pen goes down and up). Lengths take
vpype's units (``10mm``, ``1in``; bare numbers are CSS pixels).
"""

from __future__ import annotations

from typing import Optional, Tuple

import click
import numpy as np
import vpype as vp
import vpype_cli

import poisson_lab

# vpype's unit, the CSS pixel, a millimetre.
MM = 96.0 / 25.4


def _page_options(f):
    """The page options `poisson` and `stipple` share: `--page-size` and `--margin`."""
    f = click.option("-m", "--margin", type=vpype_cli.LengthType(), default=10 * MM,
                     help="The blank margin on each side (default 10mm).")(f)
    return click.option("-p", "--page-size", type=vpype_cli.PageSizeType(), default=None,
                        help="The page (default: the document's, else A4).")(f)


def _page(state: vpype_cli.State, size: Optional[Tuple[float, float]]) -> Tuple[float, float]:
    """The page (width, height) in px: given, else the document's, else A4."""
    if size is not None:
        return size
    doc = state.document.page_size
    return doc if doc is not None else (210.0 * MM, 297.0 * MM)


def _fit(page, margin, bounds):
    """poisson-lab's fit (``poisson_plot::page::fit``): the bounds in the margins, centred,
    y up: (scale, x offset, y offset) in px."""
    (x0, x1), (y0, y1) = bounds
    ex, ey = x1 - x0, y1 - y0
    room_w, room_h = page[0] - 2 * margin, page[1] - 2 * margin
    if room_w <= 0 or room_h <= 0:
        raise click.BadParameter(f"a margin of {margin / MM:g} mm leaves no room on the page")
    scale = min(room_w / ex, room_h / ey)
    return scale, margin + (room_w - scale * ex) / 2, margin + (room_h - scale * ey) / 2 + scale * ey


def _dots(points, page, margin, bounds) -> vp.LineCollection:
    scale, ox, oy = _fit(page, margin, bounds)
    x = ox + scale * (points[:, 0] - bounds[0][0])
    y = oy - scale * (points[:, 1] - bounds[1][0])
    z = x + 1j * y
    lc = vp.LineCollection()
    for c in z:
        lc.append(np.array([c, c]))
    return lc


@click.command()
@click.option("-n", "--count", type=vpype_cli.IntegerType(), required=True, help="Dots, exactly.")
@click.option("-s", "--seed", type=vpype_cli.IntegerType(), default=0, help="Random seed.")
@_page_options
@vpype_cli.generator
@vpype_cli.pass_state
def poisson(state, count, seed, page_size, margin) -> vp.LineCollection:
    """A Poisson-disk set of COUNT dots over the page's margins."""
    pts = poisson_lab.generate(2, count=count, seed=seed)
    return _dots(pts, _page(state, page_size), margin, ((0.0, 1.0), (0.0, 1.0)))


@click.command()
@click.argument("image", type=vpype_cli.PathType(exists=True, dir_okay=False))
@click.option("-n", "--count", type=vpype_cli.IntegerType(), required=True, help="Dots, exactly.")
@click.option("--method", type=click.Choice(["capacity", "lloyd", "curve"]), default="capacity",
              help="The relaxation (poisson-lab stipple --method).")
@click.option("--iterations", type=vpype_cli.IntegerType(), default=40, help="Iterations.")
@click.option("--gamma", type=vpype_cli.FloatType(), default=1.0, help="Exponent on darkness.")
@_page_options
@vpype_cli.generator
@vpype_cli.pass_state
def stipple(state, image, count, method, iterations, gamma, page_size, margin) -> vp.LineCollection:
    """COUNT stipples of IMAGE (PNG, JPEG, TIFF, WebP, BMP, OpenEXR) fitted in the margins."""
    try:
        pts = poisson_lab.stipple(str(image), count, method=method, iterations=iterations,
                                  gamma=gamma)
    except ValueError as e:
        raise click.BadParameter(str(e)) from None
    values_h_w = _aspect(str(image))
    return _dots(pts, _page(state, page_size), margin, values_h_w)


def _aspect(path: str):
    """The bounds poisson-lab stretches a picture over: the longer side 0..1."""
    from poisson_lab import _picture
    h, w = _picture.from_file(path).shape
    side = max(w, h)
    return ((0.0, w / side), (0.0, h / side))


@click.command()
@vpype_cli.layer_processor
def tour(lines: vp.LineCollection) -> vp.LineCollection:
    """Orders the layer's paths along poisson-lab's tour through their first points."""
    if len(lines) < 2:
        return lines
    # y up, as poisson-lab tours a set before it is drawn on a page (the same order as
    # `--order tour` for dots placed by `poisson` or `stipple`).
    starts = np.array([[line[0].real, -line[0].imag] for line in lines])
    order = poisson_lab.tour(starts)
    out = vp.LineCollection()
    for i in order:
        out.append(lines[int(i)])
    return out


poisson.help_group = stipple.help_group = tour.help_group = "Plugins"

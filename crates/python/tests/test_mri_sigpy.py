"""``poisson_lab.mri.poisson`` against ``sigpy.mri.poisson`` 0.1.27 (issue 50): the same
variable density. sigpy's measures for each case and seed are the fixture
``fixtures/sigpy_mri.json``, written by ``scripts/mri_compare.py --reference`` in a venv with
sigpy (which this suite's venv does not install); the measures here are that script's.

Each side is the mean over the fixture's two seeds (sigpy's own two seeds differ by up to
0.09 in a ring and 15% in the side lobe).
"""

import json
import sys
from pathlib import Path

import numpy as np
import pytest

from poisson_lab import mri

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT / "scripts"))
import mri_compare  # noqa: E402

FIXTURE = json.loads((Path(__file__).parent / "fixtures" / "sigpy_mri.json").read_text())


def cases():
    by_case = {}
    for c in FIXTURE["cases"]:
        key = (tuple(c["shape"]), c["accel_asked"], tuple(c["calib"]))
        by_case.setdefault(key, []).append(c)
    return sorted(by_case.items())


@pytest.mark.parametrize("case", cases(), ids=lambda c: f"{c[0]}")
def test_the_density_is_sigpys(case):
    (shape, accel, calib), theirs = case
    ours = [mri_compare.measure(mri.poisson(shape, accel, calib=calib, seed=c["seed"]), calib)
            for c in theirs]
    for o in ours:
        assert o["calib_full"]
        assert abs(o["accel"] - accel) <= max(0.1, 0.015 * accel), o["accel"]
    mean = lambda ms, key: np.mean([m[key] for m in ms], axis=0)  # noqa: E731
    gap = np.abs(mean(ours, "rings") - mean(theirs, "rings"))
    assert gap.max() <= 0.06, (mean(ours, "rings"), mean(theirs, "rings"))
    lobe_ours, lobe_theirs = mean(ours, "side_lobe"), mean(theirs, "side_lobe")
    assert abs(lobe_ours - lobe_theirs) <= 0.10 * lobe_theirs, (lobe_ours, lobe_theirs)


@pytest.mark.parametrize("shape,accel,calib", [((256, 256), 4, (24, 24)), ((192, 96), 5, (16, 16))])
def test_the_density_returned_is_what_is_sampled(shape, accel, calib):
    mask, density = mri.poisson(shape, accel, calib=calib, seed=3, return_density=True)
    sampled = np.abs(mask) > 0
    assert abs(density.sum() - sampled.sum()) < 1
    assert np.all(density[mri_compare.calib_region(shape, calib)] == 1)
    r = mri_compare.k_radius(shape, calib)
    outside = ~mri_compare.calib_region(shape, calib)
    for i in range(mri_compare.RINGS):
        sel = outside & (r >= i / 8) & (r < (i + 1) / 8)
        assert abs(density[sel].mean() - sampled[sel].mean()) < 0.05, i

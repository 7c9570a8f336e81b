"""``poisson_lab.mri.poisson`` as a drop-in for ``sigpy.mri.poisson``.

sigpy's wheel ships no tests, so the three of its ``tests/mri/test_samp.py`` (mikgroup/sigpy,
``TestPoisson``: the global random state is untouched, a seed reproduces the mask whatever
that state, and the acceleration is within ``tol`` for 60/120-pixel shapes, tol 0.1 and 0.2,
accel 4 to 8) are restated first; then the targets of our own: within 1% of the acceleration
for accel 2..12 on 256x256 and 320x320 with calib (0, 0), (20, 20) and (24, 24), and the inputs
of sigpy's issues #61, #102 and #111.
"""

import numpy as np
import pytest

from poisson_lab import mri


def accel_of(mask):
    return mask.size / np.abs(mask).sum()


# --- sigpy's TestPoisson, restated ---------------------------------------------------------

def test_numpy_random_state_is_unchanged():
    np.random.seed(0)
    before = np.random.get_state()
    mri.poisson((120, 120), accel=6, seed=80)
    assert (before[1] == np.random.get_state()[1]).all()


def test_reproducibility_whatever_the_global_state():
    np.random.seed(45)
    a = mri.poisson((120, 120), accel=6, seed=80)
    np.random.seed(20)
    b = mri.poisson((120, 120), accel=6, seed=80)
    np.testing.assert_allclose(a, b)


def test_poisson_accel_within_tol():
    for x in [60, 120]:
        for y in [60, 120]:
            for tol in [0.1, 0.2]:
                for accel in [4, 5, 6, 7, 8]:
                    mask = mri.poisson((x, y), accel=accel, seed=80, tol=tol)
                    assert abs(accel_of(mask) - accel) < tol


# --- our targets ----------------------------------------------------------------------------

@pytest.mark.parametrize("shape", [(256, 256), (320, 320)])
@pytest.mark.parametrize("calib", [(0, 0), (20, 20), (24, 24)])
def test_accel_within_one_percent(shape, calib):
    for accel in range(2, 13):
        mask = mri.poisson(shape, accel=accel, calib=calib, seed=1)
        assert abs(accel_of(mask) / accel - 1) < 0.01, (shape, calib, accel, accel_of(mask))
        # In fact exact: the nearest whole number of pixels (the README's claim).
        assert np.abs(mask).sum() == round(mask.size / accel)
        ny, nx = shape
        rows = slice(int(ny / 2 - calib[0] / 2), int(ny / 2 + calib[0] / 2))
        cols = slice(int(nx / 2 - calib[1] / 2), int(nx / 2 + calib[1] / 2))
        assert np.all(mask[rows, cols] == 1)


def test_mask_semantics():
    mask = mri.poisson((256, 256), accel=6, calib=(24, 24), seed=3)
    assert mask.shape == (256, 256) and mask.dtype == complex
    assert set(np.unique(mask.real)) == {0.0, 1.0} and not mask.imag.any()
    # The corners outside |k| < 1 are empty; the density falls away from the centre.
    assert mask[:20, :20].sum() == 0 and mask[-20:, -20:].sum() == 0
    centre = np.abs(mask[96:160, 96:160]).mean()
    ring = np.abs(mask[:, :40]).mean()
    assert centre > 3 * ring
    full = mri.poisson((256, 256), accel=6, crop_corner=False, seed=3, dtype=bool)
    assert full.dtype == bool and full[:20, :20].sum() > 0
    # Another seed, another mask; the same seed, the same one.
    other = mri.poisson((256, 256), accel=6, calib=(24, 24), seed=4)
    assert not np.array_equal(mask, other)
    assert np.array_equal(mask, mri.poisson((256, 256), accel=6, calib=(24, 24), seed=3))
    mask, density = mri.poisson((128, 96), accel=5, calib=(8, 8), seed=1, return_density=True)
    assert density.shape == (128, 96) and abs(density.sum() - np.abs(mask).sum()) < 1
    assert density.max() <= 1 and density[64, 48] == 1


def test_sigpy_issue_61_inputs():
    # (512, 80), calib (16, 16), crop_corner False: accel 1 is every pixel (sigpy gave 7.38),
    # 4 and 6 as asked.
    for accel in [1.0, 4.0, 6.0]:
        mask = mri.poisson((512, 80), accel=accel, calib=(16, 16), dtype=bool,
                           crop_corner=False)
        assert abs(accel_of(mask) / accel - 1) < 0.01, (accel, accel_of(mask))
    for accel in [4.0, 6.0]:
        mask = mri.poisson((512, 80), accel=accel, calib=(16, 16), crop_corner=True)
        assert abs(accel_of(mask) / accel - 1) < 0.01
    # With the corners cropped accel 1 cannot be reached: said, not a wrong mask.
    with pytest.raises(ValueError, match="accel must be at least"):
        mri.poisson((512, 80), accel=1.0, calib=(16, 16), crop_corner=True)


def test_sigpy_issue_111_and_102_inputs():
    # #111: (640, 320), accel 4, calib (20, 20), crop_corner False aborted sigpy.
    mask = mri.poisson((640, 320), accel=4, calib=(20, 20), crop_corner=False)
    assert abs(accel_of(mask) / 4 - 1) < 0.01
    # #102: a seed and a calibration region together hung sigpy.
    for seed in [0, 1, 1234, 2**40]:
        mask = mri.poisson((320, 256), accel=8, calib=(24, 24), seed=seed)
        assert abs(accel_of(mask) / 8 - 1) < 0.01
    assert mri.poisson((64, 64), accel=4, seed=None).shape == (64, 64)


def test_bad_input_names_the_argument():
    cases = [
        (lambda: mri.poisson((256,), 4), "img_shape"),
        (lambda: mri.poisson((256, 0), 4), "img_shape"),
        (lambda: mri.poisson((256, 256.5), 4), "img_shape"),
        (lambda: mri.poisson((64, 64), 0.5), "accel"),
        (lambda: mri.poisson((64, 64), float("nan")), "accel"),
        (lambda: mri.poisson((64, 64), 4, calib=(80, 8)), "calib"),
        (lambda: mri.poisson((64, 64), 4, calib=(-1, 8)), "calib"),
        (lambda: mri.poisson((64, 64), 4, max_attempts=0), "max_attempts"),
        (lambda: mri.poisson((64, 64), 4, tol=0), "tol"),
        (lambda: mri.poisson((64, 64), 4, seed=1.5), "seed"),
        (lambda: mri.poisson((64, 64), 100, calib=(32, 32)), "accel"),
    ]
    for call, word in cases:
        with pytest.raises(ValueError) as e:
            call()
        assert word in str(e.value), str(e.value)

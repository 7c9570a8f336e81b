"""poisson_lab from Python: shapes and dtypes, determinism, the minimum distance by brute
force in 1-8D, stats against numpy, the drop-in's behaviour, every error, and Ctrl-C."""

import _thread
import itertools
import signal
import threading
import time

import numpy as np
import pytest

import poisson_lab
from poisson_lab.qmc import PoissonDisk


def min_dist(p):
    """The exact minimum pairwise distance, by brute force (numpy)."""
    if len(p) < 2:
        return np.inf
    d2 = ((p[:, None, :] - p[None, :, :]) ** 2).sum(-1)
    d2[np.diag_indices(len(p))] = np.inf
    return float(np.sqrt(d2.min()))


def test_shape_dtype_and_no_copy_layout():
    p = poisson_lab.generate(3, radius=0.1, seed=2)
    assert p.ndim == 2 and p.shape[1] == 3 and len(p) > 100
    assert p.dtype == np.float64 and p.flags["C_CONTIGUOUS"] and p.flags["OWNDATA"] is not None
    assert np.all((p >= 0) & (p < 1))


def test_determinism_by_seed():
    a = poisson_lab.generate(2, radius=0.03, seed=7)
    b = poisson_lab.generate(2, radius=0.03, seed=7)
    c = poisson_lab.generate(2, radius=0.03, seed=8)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


@pytest.mark.parametrize("dim,radius", [(1, 0.01), (2, 0.04), (3, 0.12), (4, 0.25),
                                        (5, 0.35), (6, 0.4), (7, 0.45), (8, 0.5)])
@pytest.mark.parametrize("algorithm", ["bridson", "surface", "dart"])
def test_minimum_distance_in_every_dimension(dim, radius, algorithm):
    p = poisson_lab.generate(dim, radius=radius, seed=dim, algorithm=algorithm)
    assert len(p) > 10
    assert min_dist(p) >= radius
    try:
        from scipy.spatial import cKDTree
    except ImportError:
        return
    assert not cKDTree(p).query_pairs(radius * (1 - 1e-12))


def test_shapes_bounds_and_periodic():
    ball = poisson_lab.generate(2, radius=0.02, shape="ball", bounds=(-1, 1))
    assert np.all(np.hypot(ball[:, 0], ball[:, 1]) < 1)
    box = poisson_lab.generate(2, radius=0.05, bounds=[(-2, 3), (0, 1)])
    assert box[:, 0].min() >= -2 and box[:, 0].max() < 3
    per = poisson_lab.generate(2, radius=0.05, periodic=True, seed=3)
    s = poisson_lab.stats(per, 0.05, periodic=True, probes=1000)
    assert s["pairs_closer_than_radius"] == 0
    maximal = poisson_lab.generate(2, radius=0.05, algorithm="maximal", seed=1)
    assert poisson_lab.stats(maximal, 0.05, probes=1000)["maximal"] is True


def test_stats_against_numpy():
    p = poisson_lab.generate(2, radius=0.05, seed=4)
    s = poisson_lab.stats(p, 0.05, probes=20_000)
    assert set(s) == {
        "count", "covering_radius", "maximal", "dim", "min_distance",
        "pairs_closer_than_radius", "rho", "uncovered_fraction", "uncovered_std_error",
        "probes", "density_fidelity",
    }
    assert s["density_fidelity"] is None  # measured only under a density
    assert s["count"] == len(p) and s["dim"] == 2
    assert s["min_distance"] == pytest.approx(min_dist(p), rel=1e-12)
    # Pairs closer than a larger radius, counted by numpy.
    d = np.sqrt(((p[:, None] - p[None]) ** 2).sum(-1))
    closer = int(((d < 0.07) & (d > 0)).sum() // 2)
    assert poisson_lab.stats(p, 0.07, probes=10)["pairs_closer_than_radius"] == closer
    # rho after Lagae and Dutre: r / r_max, r_max = sqrt(2 / (sqrt(3) N)) in the unit square.
    assert s["rho"] == pytest.approx(0.05 / np.sqrt(2 / (np.sqrt(3) * len(p))), rel=1e-9)
    # The uncovered fraction from numpy probes agrees within its error.
    q = np.random.default_rng(0).random((20_000, 2))
    near = np.sqrt(((q[:, None] - p[None]) ** 2).sum(-1)).min(1)
    assert abs((near > 0.05).mean() - s["uncovered_fraction"]) < 5 * s["uncovered_std_error"] + 1e-3


def test_spectrum_keys_and_blue_noise():
    sets = [poisson_lab.generate(2, radius=0.02, periodic=True, seed=s) for s in range(4)]
    sp = poisson_lab.spectrum(sets, radius=0.02, periodic=True)
    for key in ["n", "sets", "frequencies", "radial", "anisotropy_db",
                "effective_nyquist", "oscillation"]:
        assert key in sp
    assert len(sp["frequencies"]) == len(sp["radial"]) == len(sp["anisotropy_db"])
    f, radial = np.array(sp["frequencies"]), np.array(sp["radial"])
    low = radial[(f >= 0.03 / 0.02) & (f <= 0.3 / 0.02)].mean()
    assert low < 0.1 and radial.max() > 1.2
    white = poisson_lab.spectrum(np.random.default_rng(1).random((20_000, 2)), frequencies=64)
    assert abs(np.mean(white["radial"]) - 1) < 0.05


def test_errors_are_value_errors_with_the_message():
    cases = [
        (lambda: poisson_lab.generate(2, radius=-1), "radius"),
        (lambda: poisson_lab.generate(2, radius=float("nan")), "radius"),
        (lambda: poisson_lab.generate(0, radius=0.1), "dimension"),
        (lambda: poisson_lab.generate(13, radius=0.1), "dimension"),
        (lambda: poisson_lab.generate(2, radius=0.1, k=0), "k"),
        (lambda: poisson_lab.generate(2, radius=0.1, shape="cube"), "shape"),
        (lambda: poisson_lab.generate(2, radius=0.1, algorithm="magic"), "algorithm"),
        (lambda: poisson_lab.generate(2, radius=0.1, bounds=[(1, 0), (0, 1)]), "bounds"),
        (lambda: poisson_lab.generate(2, radius=0.1, bounds=[(0, 1)] * 3), "bounds"),
        (lambda: poisson_lab.generate(2, radius=0.1, shape="ball", periodic=True), "periodic"),
        (lambda: poisson_lab.generate(5, radius=0.3, algorithm="maximal"), "algorithm"),
        (lambda: poisson_lab.generate(2, radius=1e-9), "radius"),
        (lambda: poisson_lab.generate(2), "radius"),
        (lambda: poisson_lab.generate(2, radius=0.1, threads=-1), "threads"),
        (lambda: poisson_lab.stats(np.zeros((3, 2)), 0), "radius"),
        (lambda: poisson_lab.stats([[0.1, np.nan]], 0.1), "finite"),
        (lambda: poisson_lab.spectrum(np.zeros((1, 2))), "points"),
        (lambda: poisson_lab.spectrum(np.zeros((10, 3))), "(n, 2)"),
        (lambda: poisson_lab.spectrum(np.random.default_rng(0).random((50, 2)), frequencies=33),
         "frequencies"),
    ]
    for call, word in cases:
        with pytest.raises(ValueError, match=None) as e:
            call()
        assert word in str(e.value), str(e.value)
    for bad in [0, -3, 2.5, True]:
        with pytest.raises(ValueError, match="count"):
            poisson_lab.generate(2, count=bad)
    with pytest.raises(ValueError, match="exclusive"):
        poisson_lab.generate(2, radius=0.1, count=10)


def test_exact_counts_and_progressive_order():
    for dim, n in [(1, 7), (2, 1), (2, 1000), (3, 500)]:
        p = poisson_lab.generate(dim, count=n, seed=3)
        assert p.shape == (n, dim)
    p = poisson_lab.generate(2, count=4000, progressive=True, seed=1)
    assert p.shape == (4000, 2)
    # The first quarter is itself spread over the whole square.
    q = p[:1000]
    assert q.min(axis=0).max() < 0.05 and q.max(axis=0).min() > 0.95
    d = np.sqrt(((q[:, None, :] - q[None, :, :]) ** 2).sum(-1))
    d[np.arange(len(q)), np.arange(len(q))] = np.inf
    whole = poisson_lab.stats(p, 0.005)["min_distance"]
    assert d.min() > 1.5 * whole


def test_ctrl_c_cancels_a_long_run():
    # About 7 million samples, several seconds: a KeyboardInterrupt from 0.3 s on stops it.
    # The interrupt is repeated every 0.2 s until the call ends; a normal end fails with how
    # long it took and how many points it made.
    done = threading.Event()
    sent = []

    def interrupt():
        if done.wait(0.3):
            return
        while not done.is_set() and len(sent) < 50:
            sent.append(time.perf_counter())
            _thread.interrupt_main()
            done.wait(0.2)

    # A process started in the background by a shell without job control inherits SIGINT
    # ignored, and then interrupt_main does nothing (Python 3.10+): the CI scripts run so, so
    # the test installs Python's own handler for its duration.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    start = time.perf_counter()
    thread = threading.Thread(target=interrupt, daemon=True)
    thread.start()
    try:
        pts = poisson_lab.generate(2, radius=0.0003)
    except KeyboardInterrupt:
        elapsed = time.perf_counter() - start
        assert elapsed < 0.3 + 0.2 * len(sent) + 2.0, (elapsed, len(sent))
    else:
        pytest.fail(f"the run ended normally after {time.perf_counter() - start:.2f} s with "
                    f"{len(pts)} points ({len(sent)} interrupts sent)")
    finally:
        done.set()
        thread.join()
        signal.signal(signal.SIGINT, previous)


class TestDropIn:
    def test_random_continues_and_reset_repeats(self):
        e = PoissonDisk(2, radius=0.05, rng=11)
        a = e.random(40)
        b = e.random(40)
        assert a.shape == (40, 2) and b.shape == (40, 2)
        assert e.num_generated == 80
        both = np.concatenate([a, b])
        assert min_dist(both) >= 0.05
        e.reset()
        assert e.num_generated == 0
        assert np.array_equal(e.random(80), both)

    def test_fill_space_fills_and_stops(self):
        e = PoissonDisk(2, radius=0.1, rng=2)
        full = e.fill_space()
        assert min_dist(full) >= 0.1
        assert len(e.random(10)) == 0
        assert poisson_lab.stats(full, 0.1, probes=20_000)["uncovered_fraction"] < 0.02

    def test_bounds_scale_and_shift_as_scipy(self):
        ref = PoissonDisk(2, radius=0.2, rng=5).fill_space()
        res = PoissonDisk(2, radius=0.2 * 2.6, rng=5, l_bounds=[-2.1, 3.4],
                          u_bounds=[0.5, 6.0]).fill_space()
        assert np.allclose(res, ref * 2.6 + [-2.1, 3.4])
        box = PoissonDisk(2, radius=0.2, rng=5, l_bounds=[0, 0], u_bounds=[4, 1]).fill_space()
        assert box[:, 0].max() < 4 and box[:, 1].max() < 1 and min_dist(box) >= 0.2

    def test_surface_is_denser(self):
        vol = PoissonDisk(2, radius=0.05, rng=1).fill_space()
        surf = PoissonDisk(2, radius=0.05, hypersphere="surface", rng=1).fill_space()
        assert len(surf) > len(vol) and min_dist(surf) >= 0.05

    def test_integers_and_zero_dims(self):
        e = PoissonDisk(2, radius=0.05, rng=3)
        ints = e.integers(10, n=20)
        assert ints.dtype == np.int64 and ints.shape == (20, 2)
        assert ints.min() >= 0 and ints.max() < 10
        assert PoissonDisk(0).random(4).shape == (4, 0)
        assert PoissonDisk(3).random(0).shape == (0, 3)

    def test_rng_kinds(self):
        g = np.random.default_rng(4)
        a = PoissonDisk(2, rng=g).random(5)
        b = PoissonDisk(2, rng=g).random(5)
        assert not np.array_equal(a, b), "a generator's draws are consumed"
        c = PoissonDisk(2, seed=9).random(5)
        assert np.array_equal(c, PoissonDisk(2, rng=9).random(5))

    def test_scipy_messages(self):
        with pytest.raises(ValueError, match="'toto' is not a valid hypersphere sampling"):
            PoissonDisk(1, hypersphere="toto")
        with pytest.raises(ValueError, match="'toto' is not a valid optimization method"):
            PoissonDisk(1, optimization="toto")
        with pytest.raises(ValueError, match="d must be a non-negative integer value"):
            PoissonDisk(-1)
        with pytest.raises(ValueError, match="Bounds are not consistent"):
            PoissonDisk(2, l_bounds=[1, 1], u_bounds=[0, 0])
        with pytest.raises(ValueError, match="must be broadcastable"):
            PoissonDisk(3, l_bounds=[0, 0], u_bounds=[1, 1])

    @pytest.mark.parametrize("d,radius", [(5, 0.25), (6, 0.25)])
    def test_exact_where_scipy_is_not(self, d, radius):
        # scipy 1.17.1 returns pairs at 0.992 r (5D) and 0.982 r (6D) here.
        for rng in range(3):
            s = PoissonDisk(d, radius=radius, rng=rng).fill_space()
            assert min_dist(s) >= radius


# ---- blue-noise masks (issue 27) -------------------------------------------------------


def _numpy_low_band(ranks, level):
    """An independent periodogram of the pattern below ``level``, normalised so white noise
    is 1, averaged over 0 < |f| < 0.35 sqrt(min(t, 1 - t)) cycles per pixel (2D)."""
    n = ranks.size
    ones = int(round(level * n))
    p = ones / n
    b = (ranks < ones).astype(np.float64) - p
    power = np.abs(np.fft.fftn(b)) ** 2 / (n * p * (1 - p))
    fy = np.fft.fftfreq(ranks.shape[0])[:, None]
    fx = np.fft.fftfreq(ranks.shape[1])[None, :]
    f = np.sqrt(fx ** 2 + fy ** 2)
    cut = 0.35 * (min(ones, n - ones) / n) ** 0.5
    band = (f > 0) & (f < cut)
    return power[band].mean()


def test_blue_noise_is_a_permutation_the_same_on_any_thread_count():
    ranks = poisson_lab.blue_noise((32, 48), output="ranks", seed=4)
    assert ranks.shape == (32, 48) and ranks.dtype == np.uint32
    assert np.array_equal(np.sort(ranks.ravel()), np.arange(32 * 48))
    assert np.array_equal(ranks, poisson_lab.blue_noise((32, 48), output="ranks", seed=4, threads=2))
    f = poisson_lab.blue_noise((32, 48), seed=4)
    assert f.dtype == np.float32 and f.min() == 0.0 and f.max() < 1.0
    assert np.array_equal(np.argsort(f.ravel()), np.argsort(ranks.ravel()))


def test_blue_noise_levels_are_blue_and_numpy_agrees():
    ranks = poisson_lab.blue_noise((64, 64), output="ranks", seed=1)
    ours = poisson_lab.mask_spectrum(ranks, levels=[0.05, 0.25, 0.5, 0.75, 0.95])
    for s in ours:
        theirs = _numpy_low_band(ranks, s["level"])
        assert abs(s["low_band"] - theirs) < 1e-9 * max(1.0, theirs), (s["level"], s["low_band"], theirs)
        assert s["low_band"] < 0.12, s
    white = np.random.default_rng(3).permutation(64 * 64).reshape(64, 64)
    assert 0.7 < poisson_lab.mask_spectrum(white, levels=[0.5])[0]["low_band"] < 1.3


def test_blue_noise_stbn_and_bad_input():
    st = poisson_lab.blue_noise((4, 16, 16), kind="stbn", output="ranks")
    assert st.shape == (4, 16, 16)
    for bad in [dict(shape=(0, 8)), dict(shape=(8, 8), sigma=float("nan")),
                dict(shape=(8, 8), sigma=-1.0), dict(shape=(8, 8), kind="stbn"),
                dict(shape=(8, 8), kind="bayer"), dict(shape=(8, 8), output="png"),
                dict(shape=(1 << 13, 1 << 13))]:
        with pytest.raises(ValueError):
            poisson_lab.blue_noise(**bad)


def test_blue_noise_unit_vectors():
    v = poisson_lab.blue_noise((32, 32), values="unit2", seed=2)
    assert v.shape == (32, 32, 2) and v.dtype == np.float32
    assert np.allclose(np.linalg.norm(v, axis=-1), 1.0, atol=1e-6)
    assert np.array_equal(v, poisson_lab.blue_noise((32, 32), values="unit2", seed=2))
    st = poisson_lab.blue_noise((4, 16, 16), kind="stbn", values="unit3")
    assert st.shape == (4, 16, 16, 3)
    with pytest.raises(ValueError):
        poisson_lab.blue_noise((8, 8), values="unit4")


def test_phases_is_exact_and_maximal_and_ignores_threads():
    for dim, radius, periodic in [(2, 0.03, False), (2, 0.04, True), (3, 0.15, False)]:
        p = poisson_lab.generate(dim, radius=radius, algorithm="phases", seed=3,
                                 periodic=periodic)
        if not periodic:
            assert min_dist(p) >= radius
        s = poisson_lab.stats(p, radius, periodic=periodic, probes=1000)
        assert s["pairs_closer_than_radius"] == 0
        for t in (1, 2, 3):
            q = poisson_lab.generate(dim, radius=radius, algorithm="phases", seed=3,
                                     periodic=periodic, threads=t)
            assert np.array_equal(p, q)
    p = poisson_lab.generate(2, radius=0.02, algorithm="phases", seed=1)
    assert poisson_lab.stats(p, 0.02 * (1 + 1 / 4096), probes=1000)["maximal"] is True


def test_blue_noise_on_the_gpu_is_the_cpus_or_a_clear_error():
    cpu = poisson_lab.blue_noise((20, 28), seed=4, output="ranks")
    try:
        gpu = poisson_lab.blue_noise((20, 28), seed=4, output="ranks", device="gpu")
    except ValueError as e:
        # A build without the gpu feature (the test venv's) says so, naming the argument.
        assert "device" in str(e) and "--features gpu" in str(e)
    else:
        assert np.array_equal(cpu, gpu)
    with pytest.raises(ValueError, match="device"):
        poisson_lab.blue_noise((8, 8), device="tpu")
    with pytest.raises(ValueError, match="device"):
        poisson_lab.blue_noise((8, 8), device="gpu", values="unit2")


def test_device_gpu_is_the_cpu_set_or_a_clear_error():
    cpu = poisson_lab.generate(2, radius=0.03, algorithm="phases", seed=5)
    try:
        gpu = poisson_lab.generate(2, radius=0.03, seed=5, device="gpu")
    except ValueError as e:
        # A build without the gpu feature (the test venv's) says so, naming the argument.
        assert "device" in str(e) and "--features gpu" in str(e)
    else:
        assert np.array_equal(cpu, gpu)
    with pytest.raises(ValueError, match="device"):
        poisson_lab.generate(2, radius=0.03, device="tpu")
    with pytest.raises(ValueError, match="algorithm"):
        poisson_lab.generate(2, radius=0.03, device="gpu", algorithm="bridson")
    with pytest.raises(ValueError, match="algorithm"):
        poisson_lab.generate(4, radius=0.3, algorithm="phases")

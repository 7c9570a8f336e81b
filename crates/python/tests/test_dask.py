"""``poisson_lab.dask`` on a local cluster: the computed set is ``poisson_lab.generate``'s
(``np.array_equal``) for dims 2 and 3, boxes and periodic boxes, a uniform radius and a
radius field, on 1, 2 and 4 worker processes; ``to_npy`` writes the CLI's ``--out`` bytes;
a worker killed mid-run changes nothing; a task's error reaches the caller; an error or a
cancel leaves no file; every bad argument is ``generate``'s ``ValueError`` before any task.
"""

import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import poisson_lab

# Installed by scripts/python.sh (`pip install ./crates/python[dask]`): missing, they fail.
import dask  # noqa: E402
import dask.dataframe  # noqa: E402
import distributed  # noqa: E402

import poisson_lab.dask as pld  # noqa: E402

CASES = [
    dict(dim=2, radius=0.004, seed=1, tile_size=600),
    dict(dim=2, radius=0.005, periodic=True, seed=2, tile_size=500),
    dict(dim=2, density="gradient:1", rmin=0.003, rmax=0.012, seed=3, tile_size=400),
    dict(dim=3, radius=0.03, seed=4, tile_size=300),
    dict(dim=3, radius=0.035, periodic=True, seed=5, tile_size=300),
    dict(dim=3, density="gradient:0", rmin=0.012, rmax=0.024, seed=6, tile_size=300),
    dict(dim=2, radius=0.004, initial=[[0.5, 0.5], [0.25, 0.75]], tile_size=700),
]


def cluster(workers):
    return distributed.LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
        silence_logs=40,
    )


@pytest.fixture(scope="module")
def client():
    with cluster(2) as c, distributed.Client(c) as cl:
        yield cl


@pytest.mark.parametrize("case", range(len(CASES)))
def test_the_set_on_two_workers_is_generates(client, case):
    kw = CASES[case]
    want = poisson_lab.generate(**kw)
    lazy = pld.generate(**kw)
    assert lazy.npartitions > 1, "not tiled: the case tests nothing distributed"
    assert lazy.known_divisions
    assert np.array_equal(lazy.compute().to_numpy(), want)
    eager = pld.generate(**kw, client=client)
    got = client.compute(eager).result().to_numpy()
    assert got.dtype == np.float64 and np.array_equal(got, want)


@pytest.mark.parametrize("workers", [1, 4])
def test_the_set_on_one_and_four_workers_is_generates(workers):
    kw = CASES[0]
    with cluster(workers) as c, distributed.Client(c) as cl:
        got = cl.compute(pld.generate(**kw, client=cl)).result().to_numpy()
    assert np.array_equal(got, poisson_lab.generate(**kw))


def test_runs_that_are_not_tiled_are_one_task(client):
    for kw in [dict(dim=2, radius=0.1), dict(dim=2, count=500)]:
        frame = pld.generate(**kw, client=client)
        assert frame.npartitions == 1
        assert np.array_equal(frame.compute().to_numpy(), poisson_lab.generate(**kw))


def test_to_npy_writes_the_clis_bytes(client, cli_exe, tmp_path):
    cli = cli_exe
    for dim, r, periodic in [(2, 0.004, False), (3, 0.035, True)]:
        ours = tmp_path / f"dask-{dim}.npy"
        theirs = tmp_path / f"cli-{dim}.npy"
        frame = pld.generate(dim, r, seed=8, periodic=periodic, tile_size=500, client=client)
        n = pld.to_npy(frame, ours, client=client)
        args = [cli, "generate", "--dim", dim, "--radius", r, "--seed", 8, "--tile-size", 500,
                "--out", theirs]
        if periodic:
            args.append("--periodic")
        subprocess.run(list(map(str, args)), check=True, capture_output=True)
        assert ours.read_bytes() == theirs.read_bytes()
        assert n == len(np.load(ours))
        assert sorted(p.name for p in tmp_path.iterdir() if "parts" in p.name) == []
    # The default scheduler (no client) too.
    lazy = tmp_path / "lazy.npy"
    pld.to_npy(pld.generate(2, 0.004, seed=8, tile_size=500), lazy)
    assert lazy.read_bytes() == (tmp_path / "cli-2.npy").read_bytes()


def test_a_worker_killed_mid_run_changes_nothing(tmp_path):
    kw = dict(dim=2, radius=0.0007, seed=11, tile_size=2000)
    want = poisson_lab.generate(**kw)
    with cluster(2) as c, distributed.Client(c) as cl:
        frame = pld.generate(**kw, client=cl)
        future = cl.compute(frame)
        pids = cl.run(os.getpid)
        # Wait until a tile is done and more run, then kill one worker's process.
        deadline = time.time() + 60
        while time.time() < deadline and cl.run_on_scheduler(_tiles_in_memory) < 1:
            time.sleep(0.01)
        assert not future.done(), "the run ended before the kill: make the set larger"
        os.kill(pids[sorted(pids)[0]], signal.SIGKILL)
        got = future.result(timeout=120).to_numpy()
    assert np.array_equal(got, want)


def _tiles_in_memory(dask_scheduler=None):
    return sum(1 for k, ts in dask_scheduler.tasks.items()
               if "-tile-" in str(k) and ts.state == "memory")


def test_a_tasks_error_reaches_the_caller(client):
    graph = poisson_lab.dask.Plan(*poisson_lab._request(
        2, radius=0.004, count=None, k=30, seed=0, shape="box", bounds=None, periodic=False,
        algorithm=None, progressive=False, threads=1, tile_size=600, density=None, rmin=None,
        rmax=None, gamma=1.0, invert=False, polygon=None))
    late = next(t for t in range(len(graph.graph())) if graph.graph().before(t))
    future = client.submit(pld._tile, graph, late, None)
    with pytest.raises(ValueError, match="earlier tiles, got 0 outputs"):
        future.result()


def test_an_error_or_a_cancel_leaves_no_file(tmp_path):
    # A cluster of its own: a forced cancel can leave the scheduler's state broken (distributed
    # once failed `assert ts.who_wants` in stimulus_cancel here), and the module's shared
    # client then lost the next test's tasks ("lost dependencies").
    with cluster(2) as c, distributed.Client(c) as client:
        _error_or_cancel_leaves_no_file(client, tmp_path)


def _error_or_cancel_leaves_no_file(client, tmp_path):
    import pandas as pd

    def broken():
        raise ValueError("radius: a part that fails")

    meta = pd.DataFrame({"x0": np.empty(0), "x1": np.empty(0)})
    good = dask.delayed(lambda: meta.assign(x0=[0.5], x1=[0.5]))()
    frame = dask.dataframe.from_delayed([good, dask.delayed(broken)()], meta=meta)
    out = tmp_path / "never.npy"
    with pytest.raises(ValueError, match="a part that fails"):
        pld.to_npy(frame, out, client=client)
    assert list(tmp_path.iterdir()) == []
    # A cancel while the parts are being written.
    big = pld.generate(2, 0.0008, seed=1, tile_size=4000, client=client)
    errors = []

    def write():
        try:
            pld.to_npy(big, out, client=client)
        except BaseException as e:  # noqa: BLE001 - the cancel's error is what we expect
            errors.append(e)

    t = threading.Thread(target=write)
    t.start()
    deadline = time.time() + 60
    while time.time() < deadline and not any(p.is_dir() and any(p.iterdir())
                                              for p in tmp_path.iterdir()):
        time.sleep(0.01)
    # What a user's cancel does: every future of the client cancelled.
    client.cancel([distributed.Future(k, client) for k in list(client.futures)], force=True)
    t.join(120)
    assert errors, "the write finished before the cancel: make the set larger"
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("kw, match", [
    (dict(dim=2, radius=-1.0), "radius"),
    (dict(dim=2, radius=0.01, k=0), "k must"),
    (dict(dim=0, radius=0.01), "dimension"),
    (dict(dim=2, radius=0.01, count=10), "count and radius are exclusive"),
    (dict(dim=2, radius=0.01, bounds=[(1, 0)]), "bounds"),
    (dict(dim=2, radius=0.01, tile_size=0), "tile_size"),
    (dict(dim=2, density="gradient:0", rmin=0.01), "rmax"),
    (dict(dim=2, radius=0.01, shape="cone"), "shape"),
    (dict(dim=2), "radius is required"),
])
def test_bad_input_is_generates_error_before_any_task(client, kw, match):
    with pytest.raises(ValueError, match=match) as theirs:
        poisson_lab.generate(**kw)
    before = len(client.futures)
    with pytest.raises(ValueError, match=match) as ours:
        pld.generate(**kw, client=client)
    assert str(ours.value) == str(theirs.value)
    assert len(client.futures) == before


@pytest.mark.parametrize("dim, r", [(2, 0.003), (3, 0.03)])
def test_stats_through_dask_is_the_clis_json(client, cli_exe, tmp_path, dim, r):
    import json

    path = tmp_path / "set.npy"
    frame = pld.generate(dim, r, seed=4, tile_size=800, client=client)
    pld.to_npy(frame, path, client=client)
    for mib in [1, 4096]:  # in bands (the set needs more than 1 MiB), and read whole
        out = subprocess.run(
            [cli_exe, "stats", str(path), "--radius", str(r), "--json", "--memory-mib",
             str(mib)], check=True, capture_output=True, text=True)
        want = json.loads(out.stdout)
        if mib == 1:
            assert "bands" in out.stderr, out.stderr
        got = pld.stats(path, r, memory_mib=mib, client=client)
        assert got == want, (mib, got, want)
        assert pld.stats(str(path), r, memory_mib=mib) == want  # the default scheduler
    # A frame (computed once to count it, once to measure it).
    assert pld.stats(frame, r, memory_mib=1, client=client) == want


def test_stats_refuses_bad_input_before_any_task(client, tmp_path):
    path = tmp_path / "p.npy"
    np.save(path, np.random.default_rng(1).random((100, 2)))
    # The keys, not their count: futures of earlier tests may still be released meanwhile.
    before = set(client.futures)
    with pytest.raises(ValueError, match="radius"):
        pld.stats(path, -1.0, client=client)
    with pytest.raises(ValueError, match="memory_mib"):
        pld.stats(path, 0.01, memory_mib=0, client=client)
    assert set(client.futures) <= before, "a task was submitted"

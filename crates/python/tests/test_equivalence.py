"""Issue 45's equivalence table through the Python builder: every option set of
``tests/equivalence/cases.txt`` that Python can take (the CPU, points to CSV on stdout, no
mesh, no picture file) gives through ``poisson_lab.generate`` exactly the points the CLI
writes for the same flags, and the CLI's output still hashes as it did on 2db4e67
(``tests/equivalence/hashes.txt``)."""

import hashlib
import json
import re
import shlex
import subprocess

import numpy as np
import pytest

import poisson_lab

from conftest import ROOT

CASES = ROOT / "tests" / "equivalence" / "cases.txt"
HASHES = ROOT / "tests" / "equivalence" / "hashes.txt"


def cases():
    out = []
    for line in CASES.read_text().splitlines():
        if line.startswith("#") or "|" not in line:
            continue
        name, args = (x.strip() for x in line.split("|", 1))
        out.append((name, shlex.split(args)))
    return out


def kwargs(args):
    """The keywords of ``poisson_lab.generate`` for these ``generate`` flags, or None where
    Python takes them another way (files out, meshes, SVG/JSON/npy, the GPU, pictures)."""
    kw, i = {}, 0
    skip = {"--mesh", "--out", "--format", "--device", "--with-faces"}
    while i < len(args):
        flag = args[i]
        key, _, value = flag.partition("=")
        name = key[2:].replace("-", "_")
        if key in skip:
            return None
        if key == "--periodic" and i + 1 < len(args) and not args[i + 1].startswith("--"):
            # `--periodic 0,2`: one bool per axis in Python.
            axes = {int(x) for x in args[i + 1].split(",")}
            kw[name] = [a in axes for a in range(kw["dim"])]
            i += 2
            continue
        if key in ("--periodic", "--progressive", "--invert"):
            kw[name] = True
            i += 1
            continue
        if not value:
            value, i = args[i + 1], i + 2
        else:
            i += 1
        if key == "--radius":
            r = [float(x) for x in value.split(",")]
            kw["radius"] = r[0] if len(r) == 1 else r
        elif key in ("--dim", "--count", "--seed", "--k", "--threads", "--tile-size"):
            kw[name] = int(value)
        elif key in ("--rmin", "--rmax", "--gamma"):
            kw[name] = float(value)
        elif key == "--bounds":
            pairs = [tuple(float(x) for x in p.split(":")) for p in value.split(",")]
            kw["bounds"] = pairs[0] if len(pairs) == 1 else pairs
        elif key == "--density":
            if not value.startswith("gradient"):
                return None
            kw["density"] = value
        elif key == "--polygon":
            kw["polygon"] = json.loads((ROOT / value).read_text())
        elif key == "--initial":
            kw["initial"] = np.loadtxt(ROOT / value, delimiter=",", skiprows=1, ndmin=2)
        elif key in ("--shape", "--algorithm"):
            kw[name] = value
        else:
            raise AssertionError(f"a flag this test does not know: {flag}")
    return kw


def points_only(b: bytes) -> bytes:
    """A file's bytes without what it says of its run (the `# poisson-lab ...` line of a CSV,
    the keys before a JSON object's `points`), as `scripts/equivalence_hashes.sh` hashes it."""
    if b.startswith(b"\x93NUMPY"):
        return b
    b = b"\n".join(line for line in b.split(b"\n") if not line.startswith(b"# poisson-lab "))
    return re.sub(rb'^\{"dim":(\d+),.*?"points":\[', rb'{"dim":\1,"points":[', b, count=1)


TAKEN = [(name, args) for name, args in cases() if kwargs(args) is not None]


def test_most_option_sets_reach_python():
    assert len(TAKEN) >= 30, [n for n, _ in TAKEN]


@pytest.mark.parametrize("name, args", TAKEN, ids=[n for n, _ in TAKEN])
def test_python_gives_the_clis_points(cli_exe, name, args):
    out = subprocess.run([cli_exe, "generate", *args], capture_output=True)
    want_hash = next(line.split()[1] for line in HASHES.read_text().splitlines()
                     if line.split()[0] == name)
    kw = kwargs(args)
    dim = kw.pop("dim")
    if want_hash == "error":
        # A set both front ends refuse (a count beside a radius), each with a ValueError or a
        # one-line error and exit 2.
        assert out.returncode == 2 and out.stderr.startswith(b"error: "), name
        with pytest.raises(ValueError):
            poisson_lab.generate(dim, **kw)
        return
    assert out.returncode == 0, out.stderr
    assert hashlib.sha256(points_only(out.stdout)).hexdigest() == want_hash, name
    cli = np.loadtxt(out.stdout.decode().splitlines(), delimiter=",", skiprows=1, ndmin=2)
    ours = poisson_lab.generate(dim, **kw)
    assert ours.shape == cli.reshape(-1, dim).shape, name
    np.testing.assert_array_equal(ours, cli.reshape(-1, dim), err_msg=name)


def test_periodic_takes_true_or_one_bool_per_axis():
    every = poisson_lab.generate(2, 0.05, seed=3, periodic=True)
    assert np.array_equal(every, poisson_lab.generate(2, 0.05, seed=3, periodic=[True, True]))
    x_only = poisson_lab.generate(2, 0.05, seed=3, periodic=np.array([True, False]))
    assert not np.array_equal(every, x_only)
    for bad in ([True], [1, 0], "xy", 3):
        with pytest.raises(ValueError, match="periodic"):
            poisson_lab.generate(2, 0.05, periodic=bad)

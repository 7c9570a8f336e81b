#!/usr/bin/env python3
"""Issue 50's per-path table: samples/s on one and two threads, and their ratio, for every
path of the sampler at about 1e4, 1e5 and 1e6 samples, in one run.

Each cell's samples/s is the median, over REPS runs, of the generation time `poisson-lab
generate` prints ("generated N samples in T s"): the run itself, without the process start or
the file write. The one- and two-thread runs of a cell alternate in pairs, and the ratio is the
median of the pairs' ratios, with their range beside it: a busy spell of the host falls on
both runs of a pair, and a wide range says the host was busy.
Each path's parameters are scaled once, from a small calibration run, to land near each size.

    python3 scripts/path_table.py [--bin target/release/poisson-lab] [--reps 3]
        [--sizes 1e4,1e5,1e6] [--paths box,field,...]

Prints a Markdown table on stdout (progress on stderr). Build the CLI with
`cargo build --release -p poisson-lab` first.
"""

from __future__ import annotations

import argparse
import math
import re
import statistics
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

ROOT = Path(__file__).resolve().parent.parent
LINE = re.compile(r"generated (\d+) samples.*? in ([0-9.e+-]+) s")


@dataclass(frozen=True)
class Path_:
    """One path: its name and the `generate` flags for a scale `s` (a radius, or a count)."""

    name: str
    what: str
    flags: Callable[[float], list[str]]
    counted: bool = False


def initial_file(tmp: Path) -> Path:
    """A few hundred given points on a circle, as a user's initial set might be."""
    f = tmp / "initial.csv"
    with f.open("w") as out:
        out.write("x,y\n")
        for i in range(400):
            a = 2 * math.pi * i / 400
            out.write(f"{0.5 + 0.3 * math.cos(a):.6f},{0.5 + 0.3 * math.sin(a):.6f}\n")
    return f


def paths(tmp: Path) -> list[Path_]:
    init = str(initial_file(tmp))
    poly = str(ROOT / "assets/polygons/outline.geojson")
    mesh = str(ROOT / "assets/meshes/bunny.obj")

    def r(x: float) -> str:
        return f"{x:.6g}"

    return [
        Path_("box", "`--radius R`", lambda s: ["--radius", r(s)]),
        Path_(
            "field",
            "`--density gradient --rmin R/2 --rmax 2R`",
            lambda s: ["--density", "gradient", "--rmin", r(s / 2), "--rmax", r(2 * s)],
        ),
        Path_("count", "`--count N`", lambda s: ["--count", str(int(s))], counted=True),
        Path_(
            "initial points",
            "`--radius R --initial` (400 points)",
            lambda s: ["--radius", r(s), "--initial", init],
        ),
        Path_("maximal", "`--radius R --algorithm maximal`", lambda s: ["--radius", r(s), "--algorithm", "maximal"]),
        Path_("polygon", "`--radius R --polygon outline.geojson`", lambda s: ["--radius", r(s), "--polygon", poly]),
        Path_("mesh", "`--mesh bunny.obj --count N`", lambda s: ["--mesh", mesh, "--count", str(int(s))], counted=True),
        Path_("phases (CPU)", "`--radius R --algorithm phases`", lambda s: ["--radius", r(s), "--algorithm", "phases"]),
    ]


def run(bin_: str, flags: list[str], threads: int, out: Path) -> tuple[int, float]:
    """One `generate` run: the samples it made and the seconds it says generation took."""
    cmd = [bin_, "generate", "--seed", "1", "--threads", str(threads), "--out", str(out), *flags]
    p = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if p.returncode != 0:
        raise SystemExit(f"path_table: {' '.join(cmd)} failed:\n{p.stderr}")
    m = LINE.search(p.stderr)
    if m is None:
        raise SystemExit(f"path_table: no 'generated N samples in T s' in:\n{p.stderr}")
    return int(m.group(1)), float(m.group(2))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=str(ROOT / "target/release/poisson-lab"))
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--sizes", default="1e4,1e5,1e6")
    ap.add_argument("--paths", default="", help="comma-separated names (default: all)")
    a = ap.parse_args()
    sizes = [int(float(x)) for x in a.sizes.split(",")]
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        out = tmp / "out.npy"
        chosen = [p for p in paths(tmp) if not a.paths or p.name in a.paths.split(",")]
        rows = []
        for p in chosen:
            # Calibration: a radius of 0.01 (or a count of 1e4) and the samples it gives.
            base = 1e4 if p.counted else 0.01
            got, _ = run(a.bin, p.flags(base), 1, out)
            for n in sizes:
                s = n if p.counted else base * math.sqrt(got / n)
                ones, twos, count = [], [], 0
                for rep in range(a.reps):
                    print(f"{p.name} ~{n:.0e} rep {rep + 1}", file=sys.stderr)
                    count, t1 = run(a.bin, p.flags(s), 1, out)
                    _, t2 = run(a.bin, p.flags(s), 2, out)
                    ones.append(t1)
                    twos.append(t2)
                m1, m2 = statistics.median(ones), statistics.median(twos)
                pairs = [a / b for a, b in zip(ones, twos)]
                rows.append((p, count, count / m1, count / m2, pairs))
    print("| path | flags | samples | 1 thread (samples/s) | 2 threads (samples/s) | 2 over 1 | pairs |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for p, count, one, two, pairs in rows:
        ratio = statistics.median(pairs)
        print(f"| {p.name} | {p.what} | {count} | {one:,.0f} | {two:,.0f} | {ratio:.2f}x "
              f"| {min(pairs):.2f}-{max(pairs):.2f}x |")


if __name__ == "__main__":
    main()

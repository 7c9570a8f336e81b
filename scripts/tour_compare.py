"""Tours side by side (issue 47): our `--order tour` against vpype's `linesort` (greedy
nearest neighbour, the plotter users' tool) and LKH-3 (elkai, near optimal), on the same
blue-noise dots.

For each N: `poisson-lab generate --count N --seed 1` writes the set twice, as an A4 SVG of
point dots in the generated order and with `--order tour`; vpype reads the first, sorts it
with `linesort` and measures it with `stat`, and measures ours as it is. Pen-up lengths are
vpype's own (its `stat`, in px). Times: `linesort`'s from vpype's whole command less a
`read ... stat` of the same file; ours from `stats --tour`'s line (the tour alone). With
`--lkh N`, LKH-3 through elkai on the sets of at most N points (`MAX_TRIALS` trials,
Delaunay candidates, no subgradient ascent: a full ascent is out of reach at 20,000 points
here), its closed tour less its longest edge against our open path, in the set's units.

    python3 -m venv /tmp/tv && /tmp/tv/bin/pip install vpype elkai numpy
    /tmp/tv/bin/python scripts/tour_compare.py --bin target/release/poisson-lab \\
        --lkh 20000 20000 1000000
"""

import argparse
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def vpype(*args):
    t = time.perf_counter()
    out = subprocess.run([str(Path(sys.executable).parent / "vpype"), *args], check=True,
                         capture_output=True, text=True).stdout
    secs = time.perf_counter() - t
    pen_up = float(re.search(r"Pen-up length: ([0-9.e+-]+)", out).group(1))
    return pen_up, secs


def lkh(pts, trials):
    from elkai import _elkai
    s = 1e7  # EUC_2D rounds distances to integers
    problem = (f"TYPE : TSP\nDIMENSION : {len(pts)}\nEDGE_WEIGHT_TYPE : EUC_2D\n"
               "NODE_COORD_SECTION\n"
               + "".join(f"{i + 1} {x * s:.1f} {y * s:.1f}\n" for i, (x, y) in enumerate(pts)))
    params = (f"RUNS = 1\nMAX_TRIALS = {trials}\nCANDIDATE_SET_TYPE = DELAUNAY\n"
              "INITIAL_PERIOD = 100\nSUBGRADIENT = NO\nTRACE_LEVEL = 0\nPROBLEM_FILE = :stdin:\n")
    t = time.perf_counter()
    tour = np.array(_elkai.solve_problem(params, problem)) - 1
    secs = time.perf_counter() - t
    cycle = np.append(tour, tour[0])
    edges = np.linalg.norm(pts[cycle[1:]] - pts[cycle[:-1]], axis=1)
    return edges.sum() - edges.max(), secs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("counts", type=int, nargs="+")
    ap.add_argument("--bin", default="target/release/poisson-lab")
    ap.add_argument("--lkh", type=int, default=0, help="run LKH-3 on sets of at most this many")
    ap.add_argument("--trials", type=int, default=100)
    a = ap.parse_args()
    tmp = Path(tempfile.mkdtemp())
    print("| N | ours s | linesort s | ours / linesort (pen-up) | ours / LKH-3 (open path) | LKH s |")
    print("|---|---|---|---|---|---|")
    for n in a.counts:
        gen = [a.bin, "generate", "--count", str(n), "--seed", "1"]
        plain, toured, npy = tmp / f"plain{n}.svg", tmp / f"tour{n}.svg", tmp / f"tour{n}.npy"
        page = ["--page", "a4", "--dot-style", "point"]
        subprocess.run(gen + ["--out", str(plain)] + page, check=True, capture_output=True)
        subprocess.run(gen + ["--out", str(toured), "--order", "tour"] + page, check=True,
                       capture_output=True)
        subprocess.run(gen + ["--out", str(npy), "--order", "tour"], check=True,
                       capture_output=True)
        st = subprocess.run([a.bin, "stats", str(npy), "--tour"], check=True,
                            capture_output=True, text=True)
        ours_s = float(re.search(r"in ([0-9.]+) s", st.stderr).group(1))
        ours, _ = vpype("read", str(toured), "stat")
        _, read_s = vpype("read", str(plain), "stat")
        sorted_, sort_s = vpype("read", str(plain), "linesort", "stat")
        lkh_cell, lkh_s = "", ""
        if n <= a.lkh:
            pts = np.load(npy)
            open_len = np.linalg.norm(np.diff(pts, axis=0), axis=1).sum()
            best, secs = lkh(pts, a.trials)
            lkh_cell, lkh_s = f"{open_len / best:.4f}", f"{secs:.1f}"
        print(f"| {n} | {ours_s:.3f} | {sort_s - read_s:.2f} | {ours / sorted_:.4f} | "
              f"{lkh_cell} | {lkh_s} |", flush=True)


if __name__ == "__main__":
    main()

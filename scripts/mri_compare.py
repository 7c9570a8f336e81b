#!/usr/bin/env python3
"""poisson_lab.mri.poisson beside sigpy.mri.poisson (issue 50): the sampled share in eight
rings of sigpy's normalised k-space radius (outside the calibration region), the
acceleration, whether the calibration region is full, the point spread function's largest
side lobe, and the time of each.

Run with an interpreter that has both packages (a throwaway venv: `pip install sigpy==0.1.27`
beside poisson_lab): `V/bin/python scripts/mri_compare.py [--json]`. With `--reference
FILE.json` it needs only sigpy and writes sigpy's measures for every case and seed, the
fixture `crates/python/tests/fixtures/sigpy_mri.json` that the test
`crates/python/tests/test_mri_sigpy.py` compares ours with (its measures are these).
"""

from __future__ import annotations

import json
import sys
import time
from typing import Any, Callable, Dict, List, Sequence, Tuple

import numpy as np

RINGS = 8
# (shape, accel, calib) cases of the issue: three shapes, accelerations 3 to 8, calibration
# regions 16x16 to 24x24.
CASES: List[Tuple[Tuple[int, int], float, Tuple[int, int]]] = [
    ((256, 256), 4.0, (24, 24)),
    ((256, 256), 8.0, (16, 16)),
    ((320, 256), 3.0, (20, 20)),
    ((320, 256), 6.0, (24, 24)),
    ((192, 96), 4.0, (16, 16)),
    ((192, 96), 5.0, (16, 16)),
]
SEEDS = (0, 1)


def k_radius(shape: Sequence[int], calib: Sequence[int]) -> np.ndarray:
    """sigpy's normalised k-space radius of each pixel (each axis past the calibration
    half-width, over its largest value)."""
    ny, nx = shape
    y, x = np.mgrid[:ny, :nx].astype(np.float64)
    ax = np.maximum(np.abs(x - nx / 2) - calib[1] / 2, 0)
    ay = np.maximum(np.abs(y - ny / 2) - calib[0] / 2, 0)
    ax /= max(ax.max(), 1e-300)
    ay /= max(ay.max(), 1e-300)
    return np.sqrt(ax**2 + ay**2)


def calib_region(shape: Sequence[int], calib: Sequence[int]) -> np.ndarray:
    ny, nx = shape
    m = np.zeros((ny, nx), dtype=bool)
    m[int(ny / 2 - calib[0] / 2):int(ny / 2 + calib[0] / 2),
      int(nx / 2 - calib[1] / 2):int(nx / 2 + calib[1] / 2)] = True
    return m


def rings(mask: np.ndarray, calib: Sequence[int]) -> List[float]:
    """The share of pixels sampled in each of RINGS equal rings of |k| in [0, 1), outside
    the calibration region."""
    r = k_radius(mask.shape, calib)
    outside = ~calib_region(mask.shape, calib)
    sampled = np.abs(mask) > 0
    out = []
    for i in range(RINGS):
        sel = outside & (r >= i / RINGS) & (r < (i + 1) / RINGS)
        out.append(float(sampled[sel].mean()) if sel.any() else float("nan"))
    return out


def side_lobe(mask: np.ndarray) -> float:
    """The point spread function's largest side lobe over its peak: |ifft2(mask)| outside
    the 3x3 pixels around the origin."""
    psf = np.abs(np.fft.ifft2((np.abs(mask) > 0).astype(np.float64)))
    psf = np.fft.fftshift(psf)
    cy, cx = psf.shape[0] // 2, psf.shape[1] // 2
    peak = psf[cy, cx]
    psf[cy - 1:cy + 2, cx - 1:cx + 2] = 0
    return float(psf.max() / peak)


def measure(mask: np.ndarray, calib: Sequence[int]) -> Dict[str, Any]:
    sampled = np.abs(mask) > 0
    return {
        "accel": mask.size / float(sampled.sum()),
        "calib_full": bool(sampled[calib_region(mask.shape, calib)].all()),
        "rings": rings(mask, calib),
        "side_lobe": side_lobe(mask),
    }


def timed(f: Callable[[], np.ndarray]) -> Tuple[np.ndarray, float]:
    t = time.perf_counter()
    m = f()
    return m, time.perf_counter() - t


def reference(path: str) -> int:
    """sigpy's measures for every case and seed, as the test's fixture."""
    import sigpy
    import sigpy.mri  # type: ignore[import-not-found]

    out = []
    for shape, accel, calib in CASES:
        for seed in SEEDS:
            m = sigpy.mri.poisson(shape, accel, calib=calib, seed=seed)
            out.append({"shape": list(shape), "accel_asked": accel, "calib": list(calib),
                        "seed": seed, **measure(m, calib)})
    with open(path, "w", encoding="utf-8") as f:
        json.dump({"sigpy": sigpy.__version__, "cases": out}, f, indent=1)
        f.write("\n")
    return 0


def main() -> int:
    if "--reference" in sys.argv:
        return reference(sys.argv[sys.argv.index("--reference") + 1])
    import sigpy.mri  # type: ignore[import-not-found]

    from poisson_lab import mri

    # sigpy compiles its numba kernel on the first call.
    sigpy.mri.poisson((64, 64), 3, calib=(8, 8), seed=0)
    rows = []
    for shape, accel, calib in CASES:
        for seed in SEEDS:
            theirs, ts = timed(lambda: sigpy.mri.poisson(shape, accel, calib=calib, seed=seed))
            ours, to = timed(lambda: mri.poisson(shape, accel, calib=calib, seed=seed))
            a, b = measure(theirs, calib), measure(ours, calib)
            rows.append({"shape": shape, "accel": accel, "calib": calib, "seed": seed,
                         "sigpy": a, "ours": b, "sigpy_s": ts, "ours_s": to})
    if "--json" in sys.argv:
        print(json.dumps(rows))
        return 0
    for r in rows:
        a, b = r["sigpy"], r["ours"]
        worst = max(abs(x - y) for x, y in zip(a["rings"], b["rings"]))
        print(f"{r['shape']} accel {r['accel']} calib {r['calib']} seed {r['seed']}: "
              f"accel {a['accel']:.3f} / {b['accel']:.3f}, worst ring gap {worst:.3f}, "
              f"side lobe {a['side_lobe']:.4f} / {b['side_lobe']:.4f}, "
              f"{r['sigpy_s']:.3f} s / {r['ours_s']:.3f} s ({r['sigpy_s'] / r['ours_s']:.1f}x)")
        print("   sigpy " + " ".join(f"{x:.2f}" for x in a["rings"]))
        print("   ours  " + " ".join(f"{x:.2f}" for x in b["rings"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())

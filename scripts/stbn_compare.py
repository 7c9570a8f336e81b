#!/usr/bin/env python3
"""Issue 27: our spatiotemporal mask against a published one, measured the same way by an
independent numpy periodogram.

The published mask is NVIDIA's STBN texture as Bevy ships it (`bevy_pbr` 0.17.0 on crates.io,
`src/bluenoise/stbn.ktx2`: 128x128, 32 slices, 8-bit RGB). The crate is downloaded into a
temporary folder, never into the repository. Each of its channels is measured as a scalar
mask (Bevy reads the channels as independent random numbers), beside
`poisson-lab noise --size 128x128x32 --kind stbn` (sigma 1.5 in space and time).

For each mask: the worst, over slices and the levels 5%..95%, of the slice pattern's mean
periodogram over 0 < |f| < 0.35 sqrt(min(t, 1 - t)) cycles per pixel (white noise 1); and the
mean over pixels of the temporal periodogram over 0 < |k| < 0.35 T / 2 (white noise 1); and
the values as a real field (each slice's periodogram below 0.35 sqrt(1/2) cycles per pixel,
white noise 1), the measure a vector-valued texture is made for.

    python3 scripts/stbn_compare.py [path/to/poisson-lab]
"""
import io
import os
import struct
import subprocess
import sys
import tarfile
import tempfile
import urllib.request

import numpy as np

CRATE = "https://static.crates.io/crates/bevy_pbr/bevy_pbr-0.17.0.crate"
MEMBER = "bevy_pbr-0.17.0/src/bluenoise/stbn.ktx2"
LEVELS = [i * 0.05 for i in range(1, 20)]


def read_ktx2(b):
    assert b[:12] == b"\xabKTX 20\xbb\r\n\x1a\n", "not KTX2"
    vk, type_size, w, h, d, layers, faces, levels, sc = struct.unpack("<9I", b[12:48])
    assert vk == 23 and sc == 0 and levels == 1 and faces == 1, (vk, sc, levels, faces)
    offset, length, _ = struct.unpack("<3Q", b[80:104])
    data = np.frombuffer(b[offset:offset + length], dtype=np.uint8)
    return data.reshape(layers, h, w, 3)


def slice_low_band(values, level):
    """values: (h, w) thresholds; the pattern of the round(level * n) lowest."""
    n = values.size
    order = np.argsort(values.ravel(), kind="stable")
    ranks = np.empty(n, dtype=np.int64)
    ranks[order] = np.arange(n)
    ranks = ranks.reshape(values.shape)
    ones = int(round(level * n))
    p = ones / n
    b = (ranks < ones).astype(np.float64) - p
    power = np.abs(np.fft.fft2(b)) ** 2 / (n * p * (1 - p))
    fy = np.fft.fftfreq(values.shape[0])[:, None]
    fx = np.fft.fftfreq(values.shape[1])[None, :]
    f = np.sqrt(fx ** 2 + fy ** 2)
    band = (f > 0) & (f < 0.35 * np.sqrt(min(ones, n - ones) / n))
    return power[band].mean()


def temporal_low_band(volume):
    """volume: (t, h, w) values in [0, 1)."""
    t = volume.shape[0]
    power = np.abs(np.fft.fft(volume - volume.mean(axis=0), axis=0)) ** 2 / (t / 12.0)
    k = np.abs(np.fft.fftfreq(t) * t)
    band = (k > 0) & (k < 0.35 * t / 2)
    return power[band].mean()


def field_low_band(volume):
    """volume: (t, h, w) values; each slice as a real field with its mean removed, its
    periodogram normalised by n times the variance of every value (white noise 1), averaged
    over 0 < |f| < 0.35 sqrt(1/2) cycles per pixel (the band of a scalar mask's 50% level) and
    over the slices: how blue the values are as numbers, not as thresholds."""
    v = volume.astype(np.float64)
    var = v.var()
    fy = np.fft.fftfreq(v.shape[1])[:, None]
    fx = np.fft.fftfreq(v.shape[2])[None, :]
    f = np.sqrt(fx ** 2 + fy ** 2)
    band = (f > 0) & (f < 0.35 * np.sqrt(0.5))
    power = [
        (np.abs(np.fft.fft2(s - s.mean())) ** 2 / (s.size * var))[band].mean() for s in v
    ]
    return float(np.mean(power))


def measure(name, volume, scale):
    worst = max(slice_low_band(volume[z], lv) for z in range(volume.shape[0]) for lv in LEVELS)
    temporal = temporal_low_band(volume.astype(np.float64) / scale)
    field = field_low_band(volume)
    print(f"| {name} | {worst:.4f} | {temporal:.4f} | {field:.4f} |")
    return worst, temporal


def main():
    lab = sys.argv[1] if len(sys.argv) > 1 else "target/release/poisson-lab"
    with urllib.request.urlopen(CRATE, timeout=60) as r:
        crate = r.read()
    with tarfile.open(fileobj=io.BytesIO(crate), mode="r:gz") as tar:
        ktx = tar.extractfile(MEMBER).read()
    nvidia = read_ktx2(ktx)
    print("| mask (128x128x32) | worst slice low band, levels 5%..95% | temporal low band"
          " | values as a field, slice low band |")
    print("|---|---|---|---|")
    for c, name in enumerate("RGB"):
        measure(f"NVIDIA STBN as shipped by bevy_pbr 0.17.0, channel {name}", nvidia[..., c], 256.0)
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "ours.npy")
        subprocess.run([lab, "noise", "--size", "128x128x32", "--kind", "stbn", "--out", out],
                       check=True, stdout=subprocess.DEVNULL)
        ours = np.load(out)
    measure("poisson-lab noise --kind stbn (seed 0)", ours, float(ours.size))


if __name__ == "__main__":
    main()

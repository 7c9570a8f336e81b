"""Pictures as people have them, for ``density=``: a file's path (PNG, JPEG, TIFF, WebP, BMP,
OpenEXR) or its bytes, decoded as the CLI's ``--density FILE``; a PIL image; or a numpy
array of grey, RGB or RGBA values. Each gives ``(h, w)`` float64 values in [0, 1], row 0 at
the top, as docs/pictures.md says: grey as stored over its maximum, colour through the
Rec. 709 weights on the stored values, alpha over white paper."""

from __future__ import annotations

import io
import os
from typing import Any, Optional

import numpy as np
from numpy.typing import NDArray

from . import _core

# PIL modes that PNG stores as they are (the CLI's decoder then reads them).
_PNG_MODES = {"1", "L", "LA", "P", "PA", "RGB", "RGBA", "I;16"}


def from_file(path: "os.PathLike[str] | str") -> NDArray[np.float64]:
    """A picture file's values, as ``--density FILE`` reads them."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise ValueError(f"density: cannot read the picture {str(path)!r}: {e.strerror}") from None
    return from_bytes(data)


def from_bytes(data: bytes) -> NDArray[np.float64]:
    """A picture file's bytes decoded, as ``--density FILE`` reads them."""
    return np.asarray(_core.read_picture(bytes(data)))


def from_pil(img: Any) -> NDArray[np.float64]:
    """A PIL image's values: the modes PNG keeps go through the CLI's decoder (so a PIL image
    and the file it came from give the same set); float images (``F``) are taken as values in
    [0, 1]; other modes are converted to RGB first."""
    mode = str(img.mode)
    if mode == "F":
        return from_array(np.asarray(img, dtype=np.float64))
    if mode not in _PNG_MODES:
        img = img.convert("RGBA" if "A" in mode else "RGB")
    buf = io.BytesIO()
    img.save(buf, format="PNG")
    return from_bytes(buf.getvalue())


def is_pil(value: object) -> bool:
    """Whether ``value`` looks like a PIL image (PIL itself is not imported)."""
    return hasattr(value, "mode") and hasattr(value, "save") and hasattr(value, "size")


def from_array(a: NDArray[Any]) -> NDArray[np.float64]:
    """An array's values: ``(h, w)`` grey, ``(h, w, 3)`` RGB or ``(h, w, 4)`` RGBA, in uint8
    (value / 255), uint16 (value / 65535) or float in [0, 1]."""
    if a.size == 0 or not (a.ndim == 2 or (a.ndim == 3 and a.shape[2] in (3, 4))):
        raise ValueError(f"density must be an (h, w) picture, (h, w, 3) RGB or (h, w, 4) RGBA, "
                         f"got shape {a.shape}")
    top = _depth(a)
    v = a.astype(np.float64)
    if a.ndim == 3:
        alpha: Optional[NDArray[np.float64]] = v[:, :, 3] / top if a.shape[2] == 4 else None
        rgb = v[:, :, :3]
        if a.dtype == np.uint8:
            grey = _core.rec709(np.ascontiguousarray(a[:, :, :3]))
        else:
            r, g, b = _core.REC709
            same = (rgb[:, :, 0] == rgb[:, :, 1]) & (rgb[:, :, 1] == rgb[:, :, 2])
            mixed = r * rgb[:, :, 0] + g * rgb[:, :, 1] + b * rgb[:, :, 2]
            grey = np.clip(np.where(same, rgb[:, :, 0], mixed) / top, 0.0, 1.0)
        if alpha is not None:
            a_ = np.clip(alpha, 0.0, 1.0)
            grey = np.clip(grey * a_ + (1.0 - a_), 0.0, 1.0)
        v = grey
    else:
        v = v / top
    bad = ~((v >= 0.0) & (v <= 1.0))
    if bad.any():
        y, x = np.argwhere(bad)[0]
        raise ValueError(f"density values must be in [0, 1], got {v[y, x]} at row {y}, "
                         f"column {x}")
    return np.ascontiguousarray(v)


def _depth(a: NDArray[Any]) -> float:
    """The largest stored value of ``a``'s type: 255, 65535, or 1 for floats."""
    if a.dtype == np.uint8:
        return 255.0
    if a.dtype == np.uint16:
        return 65535.0
    if a.dtype.kind == "f":
        return 1.0
    raise ValueError(f"density must be uint8 (v = value / 255), uint16 (v = value / 65535) "
                     f"or float in [0, 1], got dtype {a.dtype}")

"""Types of the extension module ``poisson_lab._core`` (the Rust side; see ``src/lib.rs``).

The public functions are those of ``poisson_lab``; these take the arguments that module has
already checked.
"""

from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np
from numpy.typing import NDArray

MAX_DIM: int

def generate(
    spec: Dict[str, Any],
    density: Optional[NDArray[np.float64]],
    initial: Optional[NDArray[np.float64]],
    device: str,
    adapter: Optional[str],
) -> NDArray[np.float64]: ...
def stats(
    points_: NDArray[np.float64],
    spec: Dict[str, Any],
    density: Optional[NDArray[np.float64]],
    probes: int,
) -> Dict[str, Any]: ...
def spectrum(
    sets: Sequence[NDArray[np.float64]],
    radius: Optional[float],
    bounds: Optional[Tuple[Tuple[float, float], Tuple[float, float]]],
    disk: bool,
    periodic: bool,
    frequencies: Optional[int],
    gpu: bool,
) -> Dict[str, Any]: ...
def blue_noise(
    shape: List[int],
    kind: str,
    sigma: Optional[float],
    time_sigma: Optional[float],
    seed: int,
    threads: int,
) -> NDArray[np.uint32]: ...
def blue_noise_vectors(
    shape: List[int],
    kind: str,
    sigma: Optional[float],
    time_sigma: Optional[float],
    seed: int,
    dim: int,
    sweeps: int,
) -> NDArray[np.float32]: ...
def mask_spectrum(
    shape: List[int], ranks: List[int], levels: List[float]
) -> List[Tuple[float, int, float, List[float]]]: ...

class Engine:
    def __init__(
        self,
        dim: int,
        radius: float,
        k: int,
        seed: int,
        algorithm: str,
        bounds: List[Tuple[float, float]],
    ) -> None: ...
    def take(self, n: int) -> NDArray[np.float64]: ...
    def reset(self) -> None: ...

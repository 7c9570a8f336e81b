"""Types of the extension module ``poisson_lab._core`` (the Rust side; see ``src/lib.rs``).

The public functions are those of ``poisson_lab``; these take the arguments that module has
already checked.
"""

from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np
from numpy.typing import NDArray

from ._args import Json, RunSpec, SurfaceSpec

MAX_DIM: int
__version__: str
DEFAULT_K: int
DEFAULT_GAMMA: float
REC709: Tuple[float, float, float]
DEFAULT_DARTS_PER_SAMPLE: int

def generate(
    spec: RunSpec,
    density: Optional[NDArray[np.float64]],
    initial: Optional[NDArray[np.float64]],
    device: str,
    adapter: Optional[str],
) -> NDArray[np.float64]: ...
def scatter(
    spec: RunSpec,
    classes_spec: Dict[str, Json],
    pictures: List[Optional[NDArray[np.float64]]],
    initial: Optional[Tuple[NDArray[np.float64], NDArray[np.uint32]]],
) -> Tuple[NDArray[np.float64], NDArray[np.uint32]]: ...
def class_stats(
    points: NDArray[np.float64],
    class_ids: NDArray[np.uint32],
    classes_spec: Optional[Dict[str, Json]],
    periodic: Optional[List[Tuple[float, float]]],
) -> Dict[str, Json]: ...
def stats(
    points_: NDArray[np.float64],
    spec: RunSpec,
    density: Optional[NDArray[np.float64]],
    probes: int,
) -> Dict[str, Json]: ...
def spectrum(
    sets: Sequence[NDArray[np.float64]],
    radius: Optional[float],
    bounds: Optional[Tuple[Tuple[float, float], Tuple[float, float]]],
    disk: bool,
    periodic: bool,
    frequencies: Optional[int],
    gpu: bool,
) -> Dict[str, Json]: ...
def blue_noise(
    shape: List[int],
    kind: str,
    sigma: Optional[float],
    time_sigma: Optional[float],
    seed: int,
    threads: int,
    device: str,
    adapter: Optional[str],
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

TileOut = Tuple[NDArray[np.float64], NDArray[np.bool_], int]

class TileGraph:
    def __len__(self) -> int: ...
    @property
    def dim(self) -> int: ...
    @property
    def counts(self) -> List[int]: ...
    def coords(self, id: int) -> List[int]: ...
    def before(self, id: int) -> List[int]: ...
    def initial(self) -> NDArray[np.float64]: ...
    def run(self, id: int, before: Sequence[TileOut]) -> TileOut: ...

def tile_graph(
    spec: RunSpec,
    density: Optional[NDArray[np.float64]],
    initial: Optional[NDArray[np.float64]],
) -> Optional[TileGraph]: ...
def npy_header(n: int, dim: int) -> bytes: ...
def rec709(rgb: NDArray[np.uint8]) -> NDArray[np.float64]: ...
def read_picture(data: bytes) -> NDArray[np.float64]: ...
def stipple(
    values: NDArray[np.float64],
    count: int,
    bounds: Tuple[Tuple[float, float], Tuple[float, float]],
    iterations: int,
    gamma: float,
    threads: int,
    capacity: bool,
) -> Tuple[NDArray[np.float64], NDArray[np.float64]]: ...
def tour(points: NDArray[np.float64], threads: int) -> NDArray[np.int64]: ...
def pen_up_length(points: NDArray[np.float64]) -> float: ...
def relax_field(
    points: NDArray[np.float64],
    spec: RunSpec,
    density: Optional[NDArray[np.float64]],
    iterations: int,
    sigma: float,
    step: float,
    keep_field: bool,
    threads: int,
) -> NDArray[np.float64]: ...
def relax(
    points: NDArray[np.float64],
    bounds: List[Tuple[float, float]],
    periodic: List[int],
    method: str,
    iterations: int,
    sigma: float,
    step: float,
    keep_radius: Optional[float],
    threads: int,
    device: str,
    adapter: Optional[str],
) -> NDArray[np.float64]: ...
def sample_mesh(
    vertices: NDArray[np.float64],
    faces: NDArray[np.int64],
    spec: RunSpec,
    vertex_radii: Optional[NDArray[np.float64]],
    initial: Optional[NDArray[np.float64]],
    surface: Optional[SurfaceSpec] = ...,
) -> Tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.float64], float]: ...
def read_mesh(
    path: str,
) -> Tuple[NDArray[np.float64], NDArray[np.int64], Optional[NDArray[np.float64]]]: ...
def mesh_stats(
    points: NDArray[np.float64],
    vertices: NDArray[np.float64],
    faces: NDArray[np.int64],
    radius: float,
    probes: int,
) -> Dict[str, Json]: ...
def stats_band_edges(
    spec: RunSpec, rows: int, dim: int, memory_mib: int
) -> Optional[Tuple[List[float], float]]: ...
def stats_band(
    own: NDArray[np.float64],
    left: NDArray[np.float64],
    right: NDArray[np.float64],
    spec: RunSpec,
    edges: List[float],
    band: int,
    probes: int,
) -> Tuple[int, Optional[float], int, int, Optional[float]]: ...
def stats_merge(
    parts: Sequence[Tuple[int, Optional[float], int, int, Optional[float]]],
    spec: RunSpec,
    count: int,
    edges: List[float],
    halo: float,
) -> Tuple[Dict[str, Json], Optional[float]]: ...

def pixel_mask(
    radius_x: NDArray[np.float64], radius_y: NDArray[np.float64], k: int, seed: int
) -> NDArray[np.bool_]: ...

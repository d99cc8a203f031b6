"""Type stubs of the extension module ``resultant_toolkit._native`` (python/src/lib.rs).

The public API is the Python layer (``resultant_toolkit``, ``.gyrostat``, ``.sweep``), which
converts numbers and builds the result objects; these are the functions it calls. A number is
handed over as ``str`` (exact notation) or ``float`` (its exact binary value); every function
raises ``resultant_toolkit.InputError`` on bad input.
"""

from typing import List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

Num = Union[str, float, int]
Vec3 = Sequence[Num]
Ends = Optional[Tuple[Optional[str], Optional[str]]]

VERSION: str
CSV_HEADER: str

def real_roots(
    poly: str, interval_ends: Ends, digits: int, var: Optional[str] = None
) -> List[Tuple[str, str, int, str, float]]:
    """``(lo, hi, multiplicity, value, approx)`` per distinct real root, increasing."""

def count_real_roots(poly: str, interval_ends: Ends, var: Optional[str] = None) -> int:
    """The exact number of distinct real roots in the interval."""

def resultant(f: str, g: str, var: str) -> str:
    """``Res_var(f, g)`` as text."""

def counts(j: Vec3, a: Vec3, b: Vec3, normalize: bool = False) -> Tuple[Optional[int], int, int, bool]:
    """``(real_roots, orientations_b, orientations_mirror, continuum)``."""

def solve_json(
    j: Vec3, a: Vec3, b: Vec3, digits: int, k_beta: str, normalize: bool = False,
    resultant: str = "exact", path: str = "auto", stability: bool = False,
) -> str:
    """``resultant-cli solve --format json`` of one case, as JSON text."""

def equilibria_json(j: Vec3, k: Vec3, digits: int) -> str:
    """``resultant-cli equilibria --format json`` of one case, as JSON text."""

def counts_many(
    j: npt.NDArray[np.float64], a: npt.NDArray[np.float64], b: npt.NDArray[np.float64],
    threads: Optional[int] = None,
) -> Tuple[npt.NDArray[np.int64], List[Optional[str]]]:
    """Counts of ``(n, 3)`` float64 rows (GIL released, rayon threads) and per-row reasons."""

class _SweepParams:
    J: Tuple[Num, Num, Num]
    fixed: Tuple[Num, Num, Num]
    target: str
    grid: str
    resolution: float
    j2_steps: Optional[int]
    tolerance: float
    normalize: bool

Point = Tuple[Tuple[int, float, float, float, float, float, float], Tuple[int, str, str, str, str, float]]

def sweep_len(config: _SweepParams) -> int:
    """Validates the sweep; its number of points."""

def sweep_points(config: _SweepParams, index: int, count: int) -> List[Point]:
    """The points of shard ``index/count`` (no counts), by increasing id."""

def sweep_run_shard(
    config: _SweepParams, index: int, count: int, threads: Optional[int] = None
) -> List[Tuple[Point, Optional[int], Optional[int], Optional[int], Optional[bool], bool, int, Optional[str]]]:
    """The certified rows of shard ``index/count`` (GIL released, rayon threads)."""

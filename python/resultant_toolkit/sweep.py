"""Parameter sweeps: certified counts over a grid of directions for ``b`` (or ``a``).

The same sweeps as ``resultant-cli sweep`` (docs/sweeps.md): each grid point is mapped to an
*exact* rational unit vector near the cell centre, with fixed ``J`` and the other vector
(optionally over ``j2_steps`` exact values of ``J2``), and its counts are certified for that
exact vector. Point ids are ``ratio_index * directions + direction_index``; shard ``I/N`` holds
the ids with ``id % N == I`` (disjoint; their union is the whole grid), so the shards of one
sweep can run anywhere (threads, processes, a Slurm array, a Dask cluster) and be merged.

>>> from resultant_toolkit import sweep
>>> cfg = sweep.config([1, 2, 3], a=["2/7", "3/7", "6/7"], grid="latlon", resolution=60)
>>> len(cfg)
18
>>> rows = sweep.run_shard(cfg, 0, 3, as_frame=False)
>>> [r["id"] for r in rows]
[0, 3, 6, 9, 12, 15]
>>> sweep.verify(sweep.run_shard(cfg, 0, 1), cfg)   # complete, each point once, certified
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple, Union

from . import _native
from ._convert import vector as _vector
from ._errors import InputError

__all__ = [
    "SweepConfig",
    "config",
    "points",
    "run_shard",
    "verify",
    "IncompleteSweep",
    "write_csv",
    "to_csv_line",
    "CSV_HEADER",
    "POINT_COLUMNS",
    "COLUMNS",
]

#: The header of the CSV that ``resultant-cli sweep`` writes and ``plot atlas`` reads.
CSV_HEADER: str = _native.CSV_HEADER
#: The columns of every row, in CSV order.
COLUMNS: Tuple[str, ...] = tuple(CSV_HEADER.split(","))
#: The columns of :func:`points` (the grid point, no counts).
POINT_COLUMNS: Tuple[str, ...] = COLUMNS[: COLUMNS.index("deviation") + 1]


@dataclass(frozen=True)
class SweepConfig:
    """A validated sweep (build it with :func:`config`). Picklable: send it to workers.

    Attributes: ``J`` and ``fixed`` (the moments and the fixed vector, as converted numbers),
    ``target`` (``"b"``: sweep ``b`` with ``a = fixed``; ``"a"``: sweep ``a`` with
    ``b = fixed``), ``grid`` (``"equal-area"`` or ``"latlon"``), ``resolution`` (degrees),
    ``j2_steps`` (``None`` or ``N``: ``J2 = J1 + (J3 - J1) s/(N + 1)``, ``s = 1..N``),
    ``tolerance`` (of the rational stereographic parameters of the exact vectors) and
    ``normalize``. ``len(config)`` is the number of points.
    """

    J: Tuple[Any, Any, Any]
    fixed: Tuple[Any, Any, Any]
    target: str = "b"
    grid: str = "equal-area"
    resolution: float = 5.0
    j2_steps: Optional[int] = None
    tolerance: float = 1e-9
    normalize: bool = False

    def __len__(self) -> int:
        return _native.sweep_len(self)

    def cli_args(self) -> List[str]:
        """The ``resultant-cli sweep`` flags of the same sweep (for ``sweep --shard`` runs and
        ``sweep merge``)."""
        def s(v: Any) -> str:
            return str(v)

        args = ["--J", ",".join(map(s, self.J)), f"--{'a' if self.target == 'b' else 'b'}", ",".join(map(s, self.fixed))]
        args += ["--target", self.target, "--grid", self.grid, "--resolution", repr(float(self.resolution))]
        if self.j2_steps is not None:
            args += ["--j2-steps", str(self.j2_steps)]
        args += ["--tolerance", repr(float(self.tolerance))]
        if self.normalize:
            args.append("--normalize")
        return args


def config(
    J: Sequence[Any],
    a: Optional[Sequence[Any]] = None,
    b: Optional[Sequence[Any]] = None,
    target: str = "b",
    grid: str = "equal-area",
    resolution: float = 5.0,
    j2_steps: Optional[int] = None,
    tolerance: float = 1e-9,
    normalize: bool = False,
) -> SweepConfig:
    """A validated sweep, with the rules of ``resultant-cli sweep``.

    Args:
        J: the moments ``0 < J1 < J2 < J3`` (with ``j2_steps``, ``J2`` is replaced).
        a: the fixed body vector (``target="b"``); must be exactly unit (fractions), or
            ``normalize=True``.
        b: the fixed orbital vector (``target="a"``).
        target: ``"b"`` (default) or ``"a"``: which vector moves over the sphere.
        grid: ``"equal-area"`` (default; every cell has area ``4 pi / N``) or ``"latlon"``.
        resolution: degrees (latitude band height), ``0 < resolution <= 180``.
        j2_steps: ``None``, or the number ``N >= 1`` of exact ``J2`` values.
        tolerance: of the stereographic parameters of each exact vector, in ``[0, 0.1]``.
        normalize: replace a fixed vector that is not exactly unit by a nearby exact one.

    Raises:
        InputError: naming the field (``J``, ``a``, ``b``, ``target``, ``grid``,
            ``resolution``, ``j2_steps``, ``tolerance``) and the reason.
    """
    if target not in ("a", "b"):
        raise InputError(f'{target!r}: expected "b" (sweep b, a fixed) or "a" (sweep a, b fixed)', "target", "invalid")
    given, other = (a, b) if target == "b" else (b, a)
    fixed_name, swept = ("a", "b") if target == "b" else ("b", "a")
    if other is not None:
        raise InputError(
            f"{swept} is swept with target={target!r}; give the fixed vector as {fixed_name}= (or use target={fixed_name!r})",
            swept,
            "invalid",
        )
    if given is None:
        raise InputError(f"missing {fixed_name}: sweeping {swept} needs the fixed vector {fixed_name}=", fixed_name, "invalid")
    if isinstance(resolution, bool) or not isinstance(resolution, numbers.Real):
        raise InputError(f"expected a number of degrees, got {type(resolution).__name__}", "resolution", "parse")
    if isinstance(tolerance, bool) or not isinstance(tolerance, numbers.Real):
        raise InputError(f"expected a number, got {type(tolerance).__name__}", "tolerance", "parse")
    if j2_steps is not None and (isinstance(j2_steps, bool) or not isinstance(j2_steps, numbers.Integral) or j2_steps < 1):
        raise InputError(f"the number of J2 steps must be an int >= 1, got {j2_steps!r}", "j2_steps", "invalid")
    cfg = SweepConfig(
        J=_vector(J),
        fixed=_vector(given),
        target=target,
        grid=str(grid),
        resolution=float(resolution),
        j2_steps=None if j2_steps is None else int(j2_steps),
        tolerance=float(tolerance),
        normalize=bool(normalize),
    )
    _native.sweep_len(cfg)  # validates
    return cfg


def _check_shard(index: Any, count: Any) -> Tuple[int, int]:
    for name, v in (("index", index), ("count", count)):
        if isinstance(v, bool) or not isinstance(v, numbers.Integral):
            raise InputError(f"the shard {name} must be an int, got {type(v).__name__}", "shard", "parse")
    if count < 1 or not 0 <= index < count:
        raise InputError(f"shard {index}/{count}: need 0 <= index < count", "shard", "invalid")
    return int(index), int(count)


def _frame(rows: List[Dict[str, Any]], columns: Sequence[str], as_frame: Optional[bool]):
    if as_frame is False:
        return rows
    try:
        import pandas as pd
    except ImportError:
        if as_frame:
            raise
        return rows
    df = pd.DataFrame({c: [r[c] for r in rows] for c in columns}, columns=list(columns))
    for c in ("real_roots", "orientations_b", "orientations_mirror"):
        if c in df:
            df[c] = df[c].astype("Int64")
    if "continuum" in df:
        df["continuum"] = df["continuum"].astype("boolean")
    if "error" in df:
        df["error"] = df["error"].astype(object)
    return df


def _point(p) -> Dict[str, Any]:
    (pid, lat, lon, lat_lo, lat_hi, lon_lo, lon_hi), (step, j2, v1, v2, v3, dev) = p
    return {
        "id": pid, "lat": lat, "lon": lon, "lat_lo": lat_lo, "lat_hi": lat_hi, "lon_lo": lon_lo,
        "lon_hi": lon_hi, "ratio_index": step, "j2": j2, "v1": v1, "v2": v2, "v3": v3, "deviation": dev,
    }


def points(cfg: SweepConfig, index: int = 0, count: int = 1, as_frame: Optional[bool] = None):
    """The grid points of shard ``index/count`` (default: all), by increasing id, without
    counts: the columns :data:`POINT_COLUMNS` (``id``, the cell ``lat, lon, lat_lo, lat_hi,
    lon_lo, lon_hi`` in degrees, ``ratio_index``, the exact ``j2`` and vector ``v1, v2, v3`` as
    rational strings, and the vector's ``deviation`` from the cell centre).

    Returns a pandas DataFrame when pandas is installed (``as_frame=None``, or ``True``), else
    (or with ``as_frame=False``) a list of dicts.
    """
    index, count = _check_shard(index, count)
    rows = [_point(p) for p in _native.sweep_points(cfg, index, count)]
    return _frame(rows, POINT_COLUMNS, as_frame)


def run_shard(
    cfg: SweepConfig, index: int, count: int, threads: Optional[int] = None, as_frame: Optional[bool] = None
):
    """Certified counts of every point of shard ``index/count`` (``0 <= index < count``): the
    rows of ``resultant-cli sweep --shard index/count``, by increasing id, with the columns
    :data:`COLUMNS` (the CSV's): the point (see :func:`points`), ``real_roots``,
    ``orientations_b``, ``orientations_mirror``, ``continuum``, ``certified`` (``True`` iff the
    counts are proven for the exact inputs of the row), ``time_us`` and ``error``.

    The GIL is released and the points are spread over ``threads`` threads (default: all
    cores). Returns a pandas DataFrame when pandas is installed (``as_frame=None`` or
    ``True``), else (or with ``as_frame=False``) a list of dicts.
    """
    index, count = _check_shard(index, count)
    if threads is not None and (isinstance(threads, bool) or not isinstance(threads, int) or threads < 1):
        raise InputError(f"threads must be a positive int or None, got {threads!r}", "threads", "invalid")
    rows = []
    for p, rr, nb, nm, cont, cert, us, err in _native.sweep_run_shard(cfg, index, count, threads):
        r = _point(p)
        r.update(real_roots=rr, orientations_b=nb, orientations_mirror=nm, continuum=cont,
                 certified=cert, time_us=us, error=err)
        rows.append(r)
    return _frame(rows, COLUMNS, as_frame)


class IncompleteSweep(ValueError):
    """The rows of a sweep are not every grid point exactly once with certified counts.

    Attributes: ``missing``, ``duplicated`` and ``uncertified`` (sorted lists of point ids) and
    ``mismatched`` (ids whose point data differ from what the configuration gives)."""

    def __init__(self, missing, duplicated, uncertified, mismatched):
        self.missing, self.duplicated = missing, duplicated
        self.uncertified, self.mismatched = uncertified, mismatched
        parts = []
        for name, ids in (("missing", missing), ("duplicated", duplicated),
                          ("without certified counts", uncertified), ("not of this grid", mismatched)):
            if ids:
                shown = ", ".join(map(str, ids[:20])) + (f", ... ({len(ids)} in all)" if len(ids) > 20 else "")
                parts.append(f"{name}: {shown}")
        super().__init__("the sweep is incomplete: " + "; ".join(parts))

    def __reduce__(self):
        return (type(self), (self.missing, self.duplicated, self.uncertified, self.mismatched))


def _records(rows: Any) -> List[Dict[str, Any]]:
    if isinstance(rows, list):
        return rows
    if hasattr(rows, "to_dict"):  # a DataFrame
        out = rows.to_dict("records")
        for r in out:
            for k, v in r.items():
                if v is not None and not isinstance(v, str) and _isna(v):
                    r[k] = None
        return out
    return list(rows)


def _isna(v: Any) -> bool:
    try:
        import pandas as pd

        return bool(pd.isna(v))
    except (ImportError, TypeError, ValueError):
        return isinstance(v, float) and math.isnan(v)


def verify(rows: Any, cfg: SweepConfig, check_points: bool = True) -> None:
    """Checks that ``rows`` (a DataFrame, or an iterable of dicts, e.g. several shards
    concatenated) hold every point of ``cfg`` exactly once, each with certified counts, and
    (``check_points=True``) that each row's direction, ``J2`` and exact vector are those the
    configuration gives for its id. Raises :class:`IncompleteSweep` naming the ids otherwise.
    """
    recs = _records(rows)
    n = len(cfg)
    seen: Dict[int, int] = {}
    for r in recs:
        seen[int(r["id"])] = seen.get(int(r["id"]), 0) + 1
    missing = [i for i in range(n) if i not in seen]
    duplicated = sorted(i for i, k in seen.items() if k > 1)
    outside = sorted(i for i in seen if not 0 <= i < n)
    uncertified = sorted(
        int(r["id"]) for r in recs if not r.get("certified") or r.get("orientations_b") is None
    )
    mismatched = list(outside)
    if check_points and not outside:
        truth = {p["id"]: p for p in (_point(p) for p in _native.sweep_points(cfg, 0, 1))}
        for r in recs:
            t = truth[int(r["id"])]
            if any(str(r[c]) != str(t[c]) for c in ("j2", "v1", "v2", "v3", "ratio_index")) or any(
                float(r[c]) != t[c] for c in ("lat", "lon", "lat_lo", "lat_hi", "lon_lo", "lon_hi")
            ):
                mismatched.append(int(r["id"]))
        mismatched = sorted(set(mismatched))
    if missing or duplicated or uncertified or mismatched:
        raise IncompleteSweep(missing, duplicated, uncertified, mismatched)


def _fmt_float(x: Any) -> str:
    # Rust's `{:?}` of an f64 (the CLI's format): Python's repr with the exponent unpadded
    r = repr(float(x))
    if "e" in r:
        m, e = r.split("e")
        r = f"{m}e{int(e)}"
    elif r == "nan":
        r = "NaN"
    return r


def _quote(s: str) -> str:
    if any(c in s for c in ',"\n\r'):
        return '"' + s.replace('"', '""').replace("\n", " ").replace("\r", " ") + '"'
    return s


_FLOATS = {"lat", "lon", "lat_lo", "lat_hi", "lon_lo", "lon_hi", "deviation"}


def to_csv_line(row: Dict[str, Any]) -> str:
    """One row as the CLI writes it (no newline): columns :data:`COLUMNS`, floats in the
    shortest form that reads back to the same double, ``true``/``false``, empty for absent."""
    out = []
    for c in COLUMNS:
        v = row.get(c)
        if v is None or (not isinstance(v, str) and _isna(v)):
            out.append("")
        elif c in _FLOATS:
            out.append(_fmt_float(v))
        elif isinstance(v, (bool,)) or type(v).__name__ in ("bool_", "bool"):
            out.append("true" if v else "false")
        elif c == "error":
            out.append(_quote(str(v)))
        else:
            out.append(str(int(v)) if isinstance(v, numbers.Integral) else str(v))
    return ",".join(out)


def write_csv(rows: Any, path: str, sort: bool = True) -> int:
    """Writes ``rows`` (DataFrame or dicts) as the CSV of ``resultant-cli sweep`` (the header
    :data:`CSV_HEADER`, one line per row, by increasing id if ``sort``), which ``resultant-cli
    plot atlas`` reads. Returns the number of rows written."""
    recs = _records(rows)
    if sort:
        recs = sorted(recs, key=lambda r: int(r["id"]))
    with open(path, "w", encoding="utf-8", newline="") as f:
        f.write(CSV_HEADER + "\n")
        for r in recs:
            f.write(to_csv_line(r) + "\n")
    return len(recs)

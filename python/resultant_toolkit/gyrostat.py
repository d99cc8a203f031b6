"""Paper 000 (Chaikin 2009): uniaxial relative equilibria of a gyrostat on a circular orbit.

Given principal moments ``J = (J1, J2, J3)`` with ``0 < J1 < J2 < J3``, a body-fixed unit vector
``a`` and an orbital-frame unit vector ``b = (a_alpha, a_beta, a_gamma)``, the toolkit finds every
relative equilibrium in which ``a`` points along ``b``, and the gyrostatic moment ``k`` that makes
it one. The counts are certified (exact arithmetic, or a float filter with rigorous error bounds
and an exact fallback).

Inputs: each vector is a sequence of three numbers: ``int``, ``fractions.Fraction``, ``str``
(``"3/7"``, ``"0.6"``) or ``float`` (its exact binary value). Integer and fraction vectors must be
exactly unit; decimal or float ones may deviate from ``|v|^2 = 1`` by at most ``1e-12``
(``normalize=True`` replaces a vector by a nearby exact unit vector instead).

The worked example of the paper:

>>> from resultant_toolkit import gyrostat
>>> gyrostat.counts([1, 2, 3], ["2/7", "3/7", "6/7"], ["1/9", "4/9", "8/9"])
{'real_roots': 4, 'orientations_b': 2, 'orientations_mirror': 2, 'continuum': False}
"""

from __future__ import annotations

import json
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from . import _native
from ._convert import number as _number
from ._convert import vector as _vector
from ._errors import InputError

__all__ = ["counts", "solve", "counts_many", "equilibria"]

Vector = Sequence[Any]


def counts(J: Vector, a: Vector, b: Vector, normalize: bool = False) -> Dict[str, Any]:
    """Certified counts of one case (``resultant-cli count``).

    Returns a dict:

    * ``real_roots``: the number of distinct real roots of the resultant ``R(y)``, or ``None``
      where the resultant branch does not apply (``a_alpha = 0``, ``a_gamma = 0`` or ``R = 0``);
    * ``orientations_b``: the number of equilibrium orientations realising ``b``, all branches;
    * ``orientations_mirror``: the number realising the mirror ``b' = (a_alpha, -a_beta, a_gamma)``;
    * ``continuum``: ``True`` if some circle of equilibria is a continuum (the orientation counts
      then count only the isolated ones).

    Raises :class:`~resultant_toolkit.InputError` (``field`` ``"J"``, ``"a"`` or ``"b"``; ``kind``
    ``"parse"``, ``"nonpositive_moment"``, ``"moments_not_strictly_ordered"`` or ``"not_unit"``).
    """
    rr, nb, nm, cont = _native.counts(_vector(J), _vector(a), _vector(b), bool(normalize))
    return {"real_roots": rr, "orientations_b": nb, "orientations_mirror": nm, "continuum": cont}


def solve(
    J: Vector,
    a: Vector,
    b: Vector,
    digits: int = 20,
    k_beta: Any = 0,
    normalize: bool = False,
    resultant: str = "exact",
    path: str = "auto",
    stability: bool = False,
) -> Dict[str, Any]:
    """Every equilibrium orientation of one case, with certified decimals
    (``resultant-cli solve --format json``, the same structure: docs/solve.schema.json).

    Args:
        J, a, b: the case (see the module documentation).
        digits: significant digits of every printed value, 1 to 1000.
        k_beta: the free component ``k . beta`` of the gyrostatic moment (exact number).
        normalize: replace a vector that is not exactly unit by a nearby exact unit vector.
        resultant: how much of ``R`` the answer carries (``--resultant``): ``"exact"`` (its
            exact coefficients and degrees), ``"summary"`` (degrees only) or ``"none"``.
        path: ``"auto"`` (the float filter first, exact arithmetic where it declines or cannot
            certify the digits) or ``"exact"`` (exact arithmetic only; the same answer).
        stability: add to every orientation its certified stability analysis under the key
            ``"stability"`` (``solve --stability``: the verdict at ``k_beta``, its reason, the
            eigenvalues of ``C``, the roots ``mu`` and the ``k_beta`` ranges of each verdict).
            Up to seconds per case.

    Returns:
        A dict with ``ok`` (``True``), ``input`` (the exact values solved), ``resultant``,
        ``counts`` (``real_roots``, ``orientations_b``, ``orientations_mirror``),
        ``orientations`` (a list: ``branch``, ``realises``, ``y``, ``x``, ``multiplicity``,
        ``alpha``, ``beta``, ``gamma``, ``k``, ``quaternion`` as decimal strings, ``residual``)
        and, when there is something to say, ``note``.

    Raises:
        InputError: as :func:`counts`, and for ``digits`` out of range (``field="digits"``) or a
            ``k_beta`` that is not a number (``field="k_beta"``), an unknown ``resultant`` or
            ``path``.
    """
    if isinstance(digits, bool) or not isinstance(digits, int):
        raise InputError(f"digits must be an int, got {type(digits).__name__}", "digits", "parse")
    if not 1 <= digits <= 1000:
        raise InputError(f"digits must be between 1 and 1000, got {digits}", "digits", "invalid")
    kb = _number(k_beta)
    if isinstance(kb, float):
        from fractions import Fraction

        if kb != kb or kb in (float("inf"), float("-inf")):
            raise InputError(f"{kb} is not a finite number", "k_beta", "parse")
        q = Fraction(kb)
        kb = f"{q.numerator}/{q.denominator}"
    if not isinstance(kb, str):
        raise InputError(f"expected a number, got {type(k_beta).__name__}", "k_beta", "parse")
    text = _native.solve_json(
        _vector(J), _vector(a), _vector(b), digits, kb, bool(normalize), str(resultant), str(path), bool(stability)
    )
    return json.loads(text)


def equilibria(J: Vector, k: Vector, digits: int = 20) -> Dict[str, Any]:
    """Every relative equilibrium for given principal moments ``J`` (``0 < J1 <= J2 <= J3``) and
    gyrostatic moment ``k`` (body frame, divided by the orbital rate): the direct problem
    (``resultant-cli equilibria --format json``, docs/direct.md).

    Args:
        J, k: the case, as three numbers each (see the module documentation).
        digits: significant digits of every printed value, 1 to 1000.

    Returns:
        A dict with ``ok``; ``counts`` (``equilibria``, ``lyapunov``, ``gyroscopic``,
        ``unstable``, ``undecided``; all ``None`` for a continuum); ``continuum``; and
        ``equilibria``, a list of ``alpha``, ``beta``, ``gamma``, ``quaternion`` (decimal strings,
        certified), ``residual`` and ``stability`` (``verdict``, ``reason``). When the count
        cannot be proved, ``{"ok": False, "error": {"kind": "undecided", "message": ...}}``.

    Raises:
        InputError: a vector that is not three numbers, moments not positive or not ordered
            (``field="J"``), ``digits`` out of range.

    >>> from resultant_toolkit import gyrostat
    >>> gyrostat.equilibria([1, 2, 3], [0, 0, 0], digits=6)["counts"]["equilibria"]
    24
    """
    if isinstance(digits, bool) or not isinstance(digits, int):
        raise InputError(f"digits must be an int, got {type(digits).__name__}", "digits", "parse")
    return json.loads(_native.equilibria_json(_vector(J), _vector(k), digits))


def _rows(x: Any, field: str) -> np.ndarray:
    try:
        arr = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise InputError(f"{field} must be a float array of shape (n, 3) or (3,): {e}", field, "parse") from None
    if arr.ndim == 1:
        arr = arr.reshape(1, -1)
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise InputError(f"{field} must have shape (n, 3) or (3,), got {np.shape(x)}", field, "parse")
    return arr


def counts_many(
    J: Any, a: Any, b: Any, threads: Optional[int] = None
) -> Tuple[np.ndarray, List[Optional[str]]]:
    """Certified counts of many cases given as NumPy float64 arrays, in parallel.

    Args:
        J, a, b: arrays of shape ``(n, 3)`` (one case per row); an array of shape ``(3,)`` is
            used for every row. Each double is taken at its exact binary value, as
            ``resultant-cli`` treats JSON numbers (so float vectors need only be unit within
            ``1e-12`` on ``|v|^2``).
        threads: worker threads (default: all cores). The GIL is released while the rows are
            counted.

    Returns:
        ``(counts, reasons)``: ``counts`` is an ``int64`` array of shape ``(n, 3)`` with the
        columns ``real_roots``, ``orientations_b``, ``orientations_mirror`` (as :func:`counts`);
        ``reasons[i]`` is ``None`` for a valid row, else the reason (``"J: moments ... are not
        strictly increasing ..."``, the CLI's message) and the row is ``-1, -1, -1``. A valid row
        whose resultant branch does not apply has ``real_roots = -1`` and ``reasons[i] = None``.

    Raises:
        InputError: an array that is not ``(n, 3)`` / ``(3,)`` or row counts that differ.
    """
    jj, aa, bb = _rows(J, "J"), _rows(a, "a"), _rows(b, "b")
    n = max(len(jj), len(aa), len(bb))
    fields = (("J", jj), ("a", aa), ("b", bb))
    for name, arr in fields:
        if len(arr) not in (1, n):
            raise InputError(
                f"J, a and b must have the same number of rows (or one), got {len(jj)}, {len(aa)} and {len(bb)}",
                name,
                "parse",
            )
    jj, aa, bb = (np.ascontiguousarray(np.broadcast_to(arr, (n, 3))) for _, arr in fields)
    if threads is not None and (isinstance(threads, bool) or not isinstance(threads, int) or threads < 1):
        raise InputError(f"threads must be a positive int or None, got {threads!r}", "threads", "invalid")
    return _native.counts_many(jj, aa, bb, threads)

"""Python numbers to the two kinds the library takes: exact text, or a binary double."""

from __future__ import annotations

import decimal
import math
import numbers
from fractions import Fraction
from typing import Any, Optional, Tuple, Union

from ._errors import InputError

Num = Union[str, float]


def number(x: Any) -> Any:
    """``int`` -> decimal text, ``Fraction``/any ``numbers.Rational`` -> ``"p/q"``,
    ``Decimal`` -> its text (exact), ``str`` unchanged (parsed by the library), ``float``
    (and NumPy floats) -> the double itself (taken at its exact binary value). Anything else
    is passed on unchanged; the extension then raises ``InputError`` naming the type."""
    if isinstance(x, bool):
        return x  # rejected by the extension, naming the type
    if isinstance(x, (str, float)):
        return x
    if isinstance(x, int):
        return str(x)
    if isinstance(x, numbers.Integral):
        return str(int(x))
    if isinstance(x, numbers.Rational):
        return f"{x.numerator}/{x.denominator}"
    if isinstance(x, decimal.Decimal):
        return str(x)
    if isinstance(x, numbers.Real) and type(x).__module__ == "numpy":
        return float(x)  # float16/float32 widen exactly
    return x


def vector(v: Any) -> Any:
    """A sequence of three numbers, each converted by :func:`number` (a non-sequence is passed
    on, for the extension's error)."""
    if isinstance(v, (str, bytes)):
        return v
    try:
        items = list(v)
    except TypeError:
        return v
    return tuple(number(c) for c in items)


def _end(x: Any, lower: bool) -> Optional[str]:
    if x is None:
        return None
    if isinstance(x, str):
        t = x.strip()
        if t in ("-inf", "-infinity") and lower or t in ("inf", "+inf", "infinity", "+infinity") and not lower:
            return None
        if t.lstrip("+-") in ("inf", "infinity"):
            raise InputError(f"{t} is not allowed as the {'lower' if lower else 'upper'} end", "interval", "invalid")
        return t
    if isinstance(x, bool):
        raise InputError(f"an interval end must be a number, got bool", "interval", "parse")
    if isinstance(x, numbers.Real) and not isinstance(x, numbers.Rational) and not isinstance(x, decimal.Decimal):
        f = float(x)
        if math.isinf(f):
            if (f < 0) == lower:
                return None
            raise InputError(f"{f} is not allowed as the {'lower' if lower else 'upper'} end", "interval", "invalid")
        if math.isnan(f):
            raise InputError("an interval end is NaN", "interval", "parse")
        q = Fraction(f)  # the exact binary value
        return f"{q.numerator}/{q.denominator}"
    t = number(x)
    if isinstance(t, str):
        return t
    raise InputError(f"an interval end must be a number, got {type(x).__name__}", "interval", "parse")


def interval(iv: Any) -> Optional[Tuple[Optional[str], Optional[str]]]:
    """``None`` (the real line), ``"LO,HI"`` (the CLI's syntax) or a pair ``(lo, hi)``; an end
    ``None`` or an infinity of the right sign is unbounded, every other end is included
    (``[lo, hi]``). Floats are taken at their exact binary values."""
    if iv is None:
        return None
    if isinstance(iv, str):
        parts = iv.split(",")
        if len(parts) != 2:
            raise InputError(
                f'needs LO,HI (two comma-separated numbers or -inf/inf), got "{iv}"', "interval", "parse"
            )
        lo, hi = parts
    else:
        try:
            lo, hi = iv
        except (TypeError, ValueError):
            raise InputError(
                f"expected None, \"LO,HI\" or a pair (lo, hi), got {type(iv).__name__}", "interval", "parse"
            ) from None
    return (_end(lo, True), _end(hi, False))

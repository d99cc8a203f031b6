"""resultant_toolkit: certified resultants, real roots and gyrostat equilibria from Python.

The Python face of the Rust crate ``resultant-toolkit`` (exact rational arithmetic,
certified root isolation). Every count it returns is proven for the exact inputs; every
decimal it prints is correctly rounded from a rigorous enclosure.

Numbers: ``int``, ``fractions.Fraction``, ``decimal.Decimal`` and strings (``"3/7"``,
``"0.6"``, ``"1e-9"``) are exact; a ``float`` is taken at its exact binary value (as the
CLI's JSON numbers), and a vector given with decimal or float components may then deviate
from unit length by at most ``1e-12`` in ``|v|^2``.

Errors: bad input raises :class:`InputError` (a ``ValueError``) with ``.field``, ``.kind`` and
the CLI's ``.message``.

Modules: :mod:`resultant_toolkit.gyrostat` (paper 000: counts, orientations, batches) and
:mod:`resultant_toolkit.sweep` (parameter sweeps over the sphere, shardable, e.g. on Dask).

>>> import resultant_toolkit as rt
>>> [r.value for r in rt.real_roots("x^2 - 2", digits=10)]
['-1.414213562', '1.414213562']
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any, Dict, List, Optional

from . import _native
from ._convert import interval as _interval
from ._errors import InputError

__all__ = [
    "InputError",
    "Root",
    "real_roots",
    "count_real_roots",
    "resultant",
    "gyrostat",
    "sweep",
    "__version__",
]

__version__: str = _native.VERSION


@dataclass(frozen=True)
class Root:
    """One distinct real root of a polynomial.

    Attributes:
        lo, hi: the exact ends of an isolating interval (rationals as strings, ``"p/q"``);
            ``lo == hi`` iff the root is exactly the rational ``lo``. The interval contains
            this root and no other root of the polynomial.
        multiplicity: its multiplicity as a root of the input polynomial.
        value: the root correctly rounded to ``digits`` significant digits (round half to
            even; ``d.ddde-31`` notation outside ``[1e-5, 10^digits)``), certified.
        approx: a ``float`` within one ulp of the root (the double nearest to its certified
            17-digit value; exactly the nearest double when ``lo == hi``).

    Items can also be read as ``root["lo"]``; :meth:`to_dict` gives a plain dict.
    """

    lo: str
    hi: str
    multiplicity: int
    value: str
    approx: float

    def __getitem__(self, key: str) -> Any:
        if key not in ("lo", "hi", "multiplicity", "value", "approx"):
            raise KeyError(key)
        return getattr(self, key)

    def to_dict(self) -> Dict[str, Any]:
        """The root as a dict with the keys ``lo``, ``hi``, ``multiplicity``, ``value``,
        ``approx``."""
        return asdict(self)


def real_roots(poly: str, interval: Any = None, digits: int = 20, var: Optional[str] = None) -> List[Root]:
    """The distinct real roots of a rational polynomial, certified (``resultant-cli roots``).

    Args:
        poly: the polynomial as text, e.g. ``"x^8 - 3*x^5 + 1/2*x - 7"`` or
            ``"(x - 1/2)^2*(x^2 - 2)"`` (the CLI's syntax: ``+ - * / ^``, parentheses,
            rational and decimal constants).
        interval: ``None`` (the whole real line), a pair ``(lo, hi)`` or the text ``"LO,HI"``:
            only the roots in the closed interval ``[lo, hi]``; an end ``None`` / ``-inf`` /
            ``inf`` is unbounded. Ends are exact (floats at their exact binary values).
        digits: significant digits of each ``value``, 1 to 10000.
        var: the variable (default: the only one that occurs, else ``x``).

    Returns:
        The roots in increasing order, as :class:`Root` objects (isolating interval,
        multiplicity, certified decimal value, float approximation).

    Raises:
        InputError: the polynomial does not parse (``field="poly"``, ``kind="parse"``; the
            message shows the column), has several variables and no ``var``, is zero or too
            large; the interval does not parse or is empty; ``digits`` out of range.

    >>> [(r.lo, r.multiplicity) for r in real_roots("(x - 1/2)^2*(x^2 - 2)", interval=(0, 1))]
    [('1/2', 2)]
    """
    if isinstance(digits, bool) or not isinstance(digits, int):
        raise InputError(f"digits must be an int, got {type(digits).__name__}", "digits", "parse")
    if digits < 1:
        raise InputError(f"digits must be between 1 and 10000, got {digits}", "digits", "invalid")
    rows = _native.real_roots(_poly(poly, "poly"), _interval(interval), digits, var)
    return [Root(lo, hi, m, v, a) for (lo, hi, m, v, a) in rows]


def count_real_roots(poly: str, interval: Any = None, var: Optional[str] = None) -> int:
    """The exact number of distinct real roots of ``poly`` in ``interval`` (a Sturm sequence;
    multiple roots count once).

    ``poly``, ``interval`` and ``var`` as in :func:`real_roots`. Raises :class:`InputError` on
    bad input, and for the zero polynomial (which has infinitely many roots); a nonzero
    constant has none.

    >>> count_real_roots("x^3 - x", interval="0,inf")
    2
    """
    return _native.count_real_roots(_poly(poly, "poly"), _interval(interval), var)


def resultant(f: str, g: str, var: str) -> str:
    """``Res_var(f, g)``, the resultant of two multivariate rational polynomials with respect to
    ``var`` (the other variables stay symbolic), exactly, by the subresultant PRS
    (``resultant-cli res``). It vanishes iff ``f`` and ``g`` have a common factor of positive
    degree in ``var`` (or both leading coefficients vanish).

    Returns the resultant as text in the CLI's syntax (``"0"`` for zero).

    Raises :class:`InputError` if a polynomial does not parse (``field="f"`` or ``"g"``), the
    variable is not an identifier, or the degrees exceed the limits.

    >>> resultant("x^2 - y", "x - 2", "x")
    '-y + 4'
    """
    return _native.resultant(_poly(f, "f"), _poly(g, "g"), _var(var))


def _poly(p: Any, field: str) -> str:
    if not isinstance(p, str):
        raise InputError(f"expected the polynomial as a str, got {type(p).__name__}", field, "parse")
    return p


def _var(v: Any) -> str:
    if not isinstance(v, str):
        raise InputError(f"expected the variable name as a str, got {type(v).__name__}", "var", "parse")
    return v


from . import gyrostat, sweep  # noqa: E402  (they import the names above)

"""The exception of bad input (raised by every function of the package)."""

from __future__ import annotations

from typing import Optional

__all__ = ["InputError"]


class InputError(ValueError):
    """Bad input: which field, which kind of error, and a message that says how to fix it.

    Attributes:
        field: the argument the error is about, e.g. ``"J"``, ``"a"``, ``"b"``, ``"poly"``,
            ``"interval"``, ``"digits"``, ``"k_beta"``, ``"resolution"``.
        kind: a stable name: ``"parse"`` (not a number / not a polynomial),
            ``"nonpositive_moment"``, ``"moments_not_strictly_ordered"``, ``"not_unit"`` (the
            gyrostat checks, as in ``resultant-cli``'s JSON ``"kind"``), or ``"invalid"``
            (anything else: a value out of range, an empty interval, the zero polynomial).
        message: the message ``resultant-cli`` prints after ``error: <field>:``.

    ``str(error)`` is ``"<field>: <message>"``. An ``InputError`` is a ``ValueError`` and
    pickles with its attributes (so it crosses process boundaries, e.g. in Dask).
    """

    def __init__(self, message: str, field: Optional[str] = None, kind: str = "invalid"):
        super().__init__(message, field, kind)
        self.message = message
        self.field = field
        self.kind = kind

    def __str__(self) -> str:
        return f"{self.field}: {self.message}" if self.field else self.message

    def __reduce__(self):
        return (type(self), (self.message, self.field, self.kind))

"""Exact numbers: masses and capacities as written, and their integer grid.

SPEC Section 1 compares masses and capacities exactly as written: with
``capacity: {pair: 0.3}`` a pair tows ``0.1 + 0.2``, which binary floats deny
(``0.1 + 0.2 > 0.3``). The loader therefore reads these numbers as exact
decimals (:class:`~decimal.Decimal` from the file's text), this module turns
them into :class:`~fractions.Fraction`, and :func:`integer_grid` puts them all on
one integer grid, on which every engine and the validator compare with plain
integer arithmetic.
"""

from __future__ import annotations

from collections.abc import Sequence
from decimal import Decimal
from fractions import Fraction
from math import lcm

__all__ = ["as_fraction", "format_exact", "integer_grid"]


def as_fraction(value: int | float | Decimal | Fraction) -> Fraction:
    """The exact value of a number as its writer meant it.

    Integers, decimals and fractions are taken as they are. A binary float is
    taken as its shortest decimal representation (``repr``), which is what
    the Python source or the file said: ``0.1`` means one tenth, not the
    binary float nearest to it.

    Raises
    ------
    ValueError, OverflowError
        For a NaN or an infinite value (the loader refuses both before).
    """
    if isinstance(value, Fraction):
        return value
    if isinstance(value, float):
        return Fraction(Decimal(repr(value)))
    return Fraction(value)


def integer_grid(values: Sequence[Fraction]) -> tuple[int, tuple[int, ...]]:
    """One integer grid for ``values``: ``(scale, units)`` with ``v == u / scale``.

    ``scale`` is the least common multiple of the denominators, so every
    ``units[i] = values[i] * scale`` is an integer: exact by construction
    (checked below), and the smallest such grid.
    """
    scale = lcm(1, *(v.denominator for v in values))
    units = tuple(v.numerator * (scale // v.denominator) for v in values)
    assert all(Fraction(u, scale) == v for u, v in zip(units, values, strict=True))
    return scale, units


def format_exact(value: Fraction) -> str:
    """``value`` as the user would write it: ``"0.3"``, ``"3"``, ``"1/3"``.

    A fraction whose denominator has no prime factor but 2 and 5 is a finite
    decimal and is written as one, exactly; any other fraction as ``p/q``.
    """
    if value.denominator == 1:
        return str(value.numerator)
    den = value.denominator
    twos = fives = 0
    while den % 2 == 0:
        den //= 2
        twos += 1
    while den % 5 == 0:
        den //= 5
        fives += 1
    if den != 1:
        return f"{value.numerator}/{value.denominator}"
    places = max(twos, fives)
    digits = value.numerator * 10**places // value.denominator  # exact: denominator divides 10**places
    sign = "-" if digits < 0 else ""
    text = str(abs(digits)).rjust(places + 1, "0")
    whole, frac = text[:-places], text[-places:].rstrip("0")
    return f"{sign}{whole}.{frac}" if frac else f"{sign}{whole}"

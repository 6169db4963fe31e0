"""What the threshold question of smt's step prices answers, shared by the Python and the compiled unit tables.

It lives below :mod:`mocct_smt.bounds` so that the compiled table
(:mod:`mocct_smt.core._threshold`) can build it without importing a bound;
the question itself is :mod:`mocct_smt.bounds.threshold`.
"""

from __future__ import annotations

from typing import NamedTuple

from ..steps import Operation

__all__ = ["Answer"]


class Answer(NamedTuple):
    """What :meth:`UnitTable.query` answers.

    Attributes
    ----------
    alive
        Whether some step out of the state passes the budget (else the state is refuted).
    h1
        ``h1(s, L)`` when ``alive`` (the enumeration's value); otherwise a lower bound on it.
    kept
        Every operation some step of which passes the operation test, with its exact price.
    cut
        The operations of the state's units that fail it (the ones to cut).
    priced
        The steps priced (a measure of the work).
    """

    alive: bool
    h1: float
    kept: dict[Operation, float]
    cut: list[Operation]
    priced: int

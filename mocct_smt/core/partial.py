"""The partial step of operator decomposition, shared by the Python and the compiled step builders.

It lives below :mod:`mocct_smt.engines` so that the compiled builder
(:mod:`mocct_smt.core._decompose`) can create it without importing an engine.
"""

from __future__ import annotations

from typing import Any, NamedTuple

from ..steps import State, Step

__all__ = ["PartialStep"]


class PartialStep(NamedTuple):
    """A step under construction: the operations of the robots decided so far.

    Attributes
    ----------
    decided
        Bitmask of the robots decided so far (idle, or in a unit).
    src
        Bitmask of the step's source sites so far.
    dst
        Bitmask of the step's destination sites so far.
    cost
        The step cost so far: the maximum of the committed units' costs under
        ``combine: max`` (a lower bound of the final step cost), their sum
        under ``sum``; 0 when nobody acts yet.
    ops
        The committed operations, in the order they were decided.
    labels
        Per group of twin robots (:class:`~mocct_smt.engines.decompose.StepDecomposition`),
        the label of its last decision taken by one of its own members: a
        tuple such as ``(1, i)`` in the Python builder, its order-preserving
        integer code in the compiled one (only compared within one search).
    state
        The state with the committed operations applied (the undecided robots
        idle); the successor state itself once every robot is decided.
    """

    decided: int
    src: int
    dst: int
    cost: float
    ops: Step
    labels: tuple[Any, ...]
    state: State

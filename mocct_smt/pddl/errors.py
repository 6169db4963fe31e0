"""Errors of the PDDL export."""

from __future__ import annotations

from ..errors import MocctError

__all__ = ["GoalFalseError", "GroundingCapError", "PddlExportError"]


class PddlExportError(MocctError):
    """The instance (or its goal) cannot be written in the requested PDDL variant."""


class GoalFalseError(PddlExportError):
    """The goal simplifies to ``false``: no state satisfies it (a proof of infeasibility)."""


class GroundingCapError(PddlExportError):
    """Grounding the instance or its goal would exceed a size cap.

    Parameters
    ----------
    what
        What grows (``"goal comparison"``, ``"actions"``, ``"mass levels"``).
    size
        The size it would reach.
    cap
        The cap.
    hint
        How to get under the cap.
    """

    def __init__(self, what: str, size: int, cap: int, hint: str = ""):
        self.what = what
        self.size = size
        self.cap = cap
        msg = f"PDDL export: {what} would need {size}, above the cap of {cap}"
        super().__init__(msg + (f"; {hint}" if hint else ""))

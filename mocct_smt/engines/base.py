"""What every engine is called with, and what it reports while it runs."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Literal

__all__ = ["EngineOptions", "ProgressEvent", "ProgressFn"]


@dataclass(frozen=True)
class ProgressEvent:
    """A snapshot of a long solve, sent whenever one of its numbers changes.

    Attributes
    ----------
    engine
        The engine reporting (under ``auto``, the engine that runs inside it).
    incumbent
        The cost of the best plan so far, or ``None``.
    lower_bound
        The best proven lower bound on the optimum so far, or ``None``.
    bound_kind
        ``"horizon"`` (``bound_value`` is the horizon being solved, smt) or
        ``"f"`` (``bound_value`` is the smallest open ``f``, best-first search).
    bound_value
        The horizon or the f-bound.
    expanded
        States expanded (search) or conflicts (smt) so far, or ``None``.
    steps
        The incumbent's plan (index form), in an event that reports a new
        incumbent where the engine has it at hand; else ``None``. Not shown:
        it lets a caller keep the best plan of a run that is then killed
        (a batch run at its hard limit, :mod:`mocct_smt.batch.child`).
    """

    engine: str
    incumbent: float | None = None
    lower_bound: float | None = None
    bound_kind: Literal["horizon", "f"] = "f"
    bound_value: float | None = None
    expanded: int | None = None
    steps: tuple[Any, ...] | None = None

    @property
    def gap(self) -> float | None:
        """Relative gap ``(incumbent − lower bound) / incumbent``, when both are known."""
        if self.incumbent is None or self.lower_bound is None:
            return None
        if self.incumbent <= 0:
            return 0.0
        return max(0.0, (self.incumbent - self.lower_bound) / self.incumbent)


ProgressFn = Callable[[ProgressEvent], None]


@dataclass(frozen=True)
class EngineOptions:
    """Options every engine accepts (each ignores what does not apply to it).

    Attributes
    ----------
    time_limit
        Wall-clock seconds; at the limit the best plan so far is returned.
    max_expanded
        For search engines, a limit on expanded states.
    memory_limit
        For search engines, a limit on the process's resident memory in MB
        (``None``: half the machine's RAM; ``math.inf``: none); at the limit
        the best plan so far is returned.
    extra
        Engine-specific options.
    progress
        Called with a :class:`ProgressEvent` whenever the incumbent, the lower
        bound or the horizon/f-bound changes (engines that report: smt, the
        search core's engines, auto). It must return quickly.
    stop
        Asked at every expansion by the search core's engines: ``True`` ends
        the run as a time limit would, with the best plan so far (``auto``
        uses it to stop ``astar`` when another engine has proven the result).
    """

    time_limit: float | None = None
    max_expanded: int | None = None
    extra: dict[str, Any] = field(default_factory=dict)
    memory_limit: float | None = None
    progress: ProgressFn | None = None
    stop: Callable[[], bool] | None = None

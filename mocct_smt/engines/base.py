"""What every engine is called with, and what it reports while it runs."""

from __future__ import annotations

import contextlib
import gc
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any, Literal, TypeVar

from ..deadline import Deadline
from .options import Options

__all__ = ["EngineOptions", "ProgressEvent", "ProgressFn", "no_cyclic_gc"]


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


OptionsT = TypeVar("OptionsT", bound=Options)


@dataclass(frozen=True)
class EngineOptions:
    """The one argument object every engine's ``run(inst, opts)`` takes (each ignores what does not apply to it).

    :func:`mocct_smt.api.solve` builds it once: the :class:`~mocct_smt.deadline.Deadline`
    of the solve (time, memory, stop request, Ctrl-C) and the engine's options
    parsed once (:meth:`~.options.Options.parse`). An engine that runs another
    (auto's phases, lns's repairs, smt's warm start) hands it an
    ``EngineOptions`` of its own, with a sub-budget of its deadline
    (:meth:`~mocct_smt.deadline.Deadline.share`, :meth:`~mocct_smt.deadline.Deadline.within`).

    Attributes
    ----------
    deadline
        When to stop: the time limit's instant, the memory limit, a stop
        request (``--gap``, auto's proof by another engine) and Ctrl-C; at any
        of them the best plan so far is returned. Default: no limit.
    options
        The engine's typed options (its :class:`~.options.Options` subclass);
        ``None``: its defaults.
    max_expanded
        For search engines, a limit on expanded states.
    progress
        Called with a :class:`ProgressEvent` whenever the incumbent, the lower
        bound or the horizon/f-bound changes (engines that report: smt, the
        search core's engines, auto). It must return quickly.
    """

    deadline: Deadline = field(default_factory=Deadline)
    options: Options | None = None
    max_expanded: int | None = None
    progress: ProgressFn | None = None

    def of(self, cls: type[OptionsT]) -> OptionsT:
        """The engine's options as ``cls`` (its defaults when none were given).

        Raises
        ------
        TypeError
            The options are another engine's (a caller's bug, not a user's error).
        """
        if self.options is None:
            return cls()
        if not isinstance(self.options, cls):
            raise TypeError(f"engine '{cls.engine}' was handed {type(self.options).__name__}, not {cls.__name__}")
        return self.options

    def remaining(self) -> float | None:
        """Seconds left of the deadline (``None``: no time limit)."""
        return self.deadline.remaining()


@contextlib.contextmanager
def no_cyclic_gc() -> Iterator[None]:
    """The block without Python's cyclic garbage collector (restored after).

    A search allocates millions of small tuples and keeps most of them: each
    full collection walks every one, 8-14 % of a search's CPU time at a few
    thousand expansions, more as the tables grow. The search's own tables
    hold no reference cycles; the few made while building a state's unit
    options (recursive closures) are young when they die, so the loops
    collect only the young generation, every ``GC_EVERY`` expansions
    (:meth:`mocct_smt.engines.search._BestFirst._limit_reached`; smt's
    propagator and dives likewise: :mod:`mocct_smt.engines.smt_bounds`).
    """
    enabled = gc.isenabled()
    gc.disable()  # the search loops collect the young generation every GC_EVERY expansions
    try:
        yield
    finally:
        if enabled:
            gc.enable()

"""The Python API that the command line wraps."""

from __future__ import annotations

import dataclasses
from typing import Any

from .engines import EngineOptions, get_engine
from .engines.base import ProgressFn
from .errors import InvalidPlanError, PlanError
from .interrupt import acknowledge, sigint_guard
from .model import Instance
from .plan import SolveResult
from .validate import validate_steps

__all__ = ["solve"]


def solve(
    instance: Instance,
    engine: str = "auto",
    *,
    time_limit: float | None = None,
    max_expanded: int | None = None,
    memory_limit: float | None = None,
    progress: ProgressFn | None = None,
    **extra: Any,
) -> SolveResult:
    """Solve an instance with the named engine.

    Every plan an engine returns is replayed by the independent validator,
    and the result carries the validator's cost.

    Parameters
    ----------
    instance
        The instance.
    engine
        An engine name (see :func:`mocct_smt.engines.engine_names`); ``auto``
        by default, as on the command line.
    time_limit
        Wall-clock seconds; at the limit the best plan so far comes back as
        ``feasible`` (or ``unknown``).
    max_expanded
        For search engines, a limit on expanded states.
    memory_limit
        For search engines, a limit on the process's resident memory in MB
        (default: half the machine's RAM; ``math.inf`` for none); at the limit
        the best plan so far comes back as ``feasible`` (or ``unknown``).
    progress
        Called with a :class:`~mocct_smt.engines.base.ProgressEvent` as the
        incumbent, the lower bound or the horizon/f-bound changes.
    **extra
        Engine-specific options.

    Returns
    -------
    SolveResult

    Raises
    ------
    EngineUnavailableError
        The engine is unknown, not built yet, or misses a dependency.
    InvalidPlanError
        The engine returned a plan the validator rejects (a bug).
    """
    fn = get_engine(engine)
    options = EngineOptions(time_limit, max_expanded, dict(extra), memory_limit=memory_limit, progress=progress)
    # Ctrl-C stops the engine like the time limit, even when a finalizer swallows it
    with sigint_guard():
        try:
            result = fn(instance, options)
        finally:
            acknowledge()
    if result.steps is not None:
        try:
            checked = validate_steps(instance, result.steps)
        except PlanError as exc:
            raise InvalidPlanError(f"engine '{engine}' returned an invalid plan: {exc}") from None
        lower = result.lower_bound
        if lower is not None and lower > checked.cost:
            lower = checked.cost
        result = dataclasses.replace(result, cost=checked.cost, lower_bound=lower)
    return result

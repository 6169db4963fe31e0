"""The engine registry: every way mocct-smt solves an instance.

Engines are looked up by name (``auto``, ``exact``, ``smt``, ``astar``, ``basic``,
``ons``, ``lns``, ``pddl:PLANNER``). Each entry imports its module on first use, so an
engine whose optional dependencies are missing fails only when asked for,
with a clear :class:`~mocct_smt.errors.EngineUnavailableError`.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable

from ..errors import EngineUnavailableError
from ..model import Instance
from ..plan import SolveResult
from .base import EngineOptions, ProgressEvent

__all__ = [
    "ENGINES",
    "NEVER_OPTIMAL",
    "NEVER_PROVE",
    "PLANNED_ENGINES",
    "EngineOptions",
    "ProgressEvent",
    "get_engine",
    "engine_names",
]


EngineFn = Callable[[Instance, EngineOptions], SolveResult]

# name -> "module:function"; the function takes (Instance, EngineOptions).
ENGINES: dict[str, str] = {
    "auto": "mocct_smt.engines.auto:run",
    "exact": "mocct_smt.engines.exact:run",
    "smt": "mocct_smt.engines.smt:run",
    "astar": "mocct_smt.engines.astar:run",
    "basic": "mocct_smt.engines.paper:run_basic",
    "ons": "mocct_smt.engines.paper:run_ons",
    "lns": "mocct_smt.engines.lns:run",
    "pddl:symk-opt": "mocct_smt.engines.pddl:run_symk_opt",
    "pddl:fast-downward": "mocct_smt.engines.pddl:run_fast_downward",
    "pddl:fast-downward-opt": "mocct_smt.engines.pddl:run_fast_downward_opt",
    "pddl:enhsp": "mocct_smt.engines.pddl:run_enhsp",
}

# Engines that do not prove optima (heuristics, satisficing planners): verify
# --against and batch --against refuse them, a gap to them proves nothing.
NEVER_PROVE: tuple[str, ...] = ("basic", "ons", "lns", "pddl:fast-downward", "pddl:enhsp")
# Of those, the ones whose results are never 'optimal' (lns says 'optimal' when
# its plan's cost meets its admissible lower bound, which is a proof): a plan
# file claiming 'optimal' from one of these is inconsistent.
NEVER_OPTIMAL: tuple[str, ...] = tuple(e for e in NEVER_PROVE if e != "lns")

# Engines of the SPEC that are not built yet: asked for, they say so.
PLANNED_ENGINES: tuple[str, ...] = ()


def engine_names() -> list[str]:
    """The engines that can be asked for."""
    return sorted(ENGINES)


def _did_you_mean(name: str) -> str:
    import difflib

    close = difflib.get_close_matches(name.lower(), engine_names(), n=1, cutoff=0.6)
    return f"; did you mean '{close[0]}'?" if close else ""


def get_engine(name: str) -> EngineFn:
    """The engine function for ``name``.

    Raises
    ------
    EngineUnavailableError
        For an unknown engine, one not built yet, or one whose optional
        dependencies are not installed.
    """
    target = ENGINES.get(name)
    if target is None:
        planned = name in PLANNED_ENGINES or (name.startswith("pddl:") and "pddl:PLANNER" in PLANNED_ENGINES)
        if planned:
            raise EngineUnavailableError(f"engine '{name}' is not available yet")
        raise EngineUnavailableError(
            f"unknown engine '{name}'{_did_you_mean(name)} (choose from {', '.join(engine_names())})"
        )
    module_name, fn_name = target.split(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise EngineUnavailableError(
            f"engine '{name}' needs a package that is not installed: {exc.name}"
        ) from None
    fn: EngineFn = getattr(module, fn_name)
    return fn

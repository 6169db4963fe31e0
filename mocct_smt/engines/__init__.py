"""The engine registry: every way mocct-smt solves an instance.

Engines are looked up by name (``auto``, ``exact``, ``smt``, ``astar``, ``basic``,
``ons``, ``lns``, ``trips``, ``pddl:PLANNER``). Each entry imports its module on first use, so an
engine whose optional dependencies are missing fails only when asked for,
with a clear :class:`~mocct_smt.errors.EngineUnavailableError`.
"""

from __future__ import annotations

import dataclasses
import importlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from ..errors import EngineUnavailableError
from ..model import Instance
from ..plan import SolveResult
from .base import EngineOptions, ProgressEvent
from .options import Options

__all__ = [
    "ENGINE_SPECS",
    "Capabilities",
    "EngineSpec",
    "Options",
    "engine_options",
    "engine_spec",
    "NEVER_OPTIMAL",
    "NEVER_PROVE",
    "EngineOptions",
    "ProgressEvent",
    "get_engine",
    "engine_names",
]


EngineFn = Callable[[Instance, EngineOptions], SolveResult]


@dataclass(frozen=True)
class Capabilities:
    """What an engine can promise (in the manner of unified-planning's engine capabilities).

    Attributes
    ----------
    proves_optimality
        Given the time, its answer is a proven optimum or a proof of
        infeasibility: it may serve as ``verify --against`` and ``batch
        --against``, and a gap to it means something.
    reports_optimal
        Some of its results may say ``optimal`` (every prover, and ``lns``
        when its plan meets its admissible lower bound); a plan file that
        says ``optimal`` from an engine without it is inconsistent.
    proves_infeasibility
        It may answer ``infeasible`` (always with a proof).
    lower_bounds
        Its results may carry a proven lower bound.
    anytime
        At a limit it returns the best plan found so far.
    randomised
        It takes a ``seed`` (``--seed``); the others are deterministic.
    warm_start
        It takes an ``initial`` plan (``--initial``).
    """

    proves_optimality: bool = False
    reports_optimal: bool = False
    proves_infeasibility: bool = False
    lower_bounds: bool = False
    anytime: bool = False
    randomised: bool = False
    warm_start: bool = False


@dataclass(frozen=True)
class EngineSpec:
    """One entry of the registry: where the engine lives, its options class and its capabilities.

    Attributes
    ----------
    name
        The name a user asks for.
    target
        ``"module:function"``; the function takes ``(Instance, EngineOptions)``.
    options
        ``"module:Class"``, the engine's :class:`~mocct_smt.engines.options.Options`.
    capabilities
        What it promises.
    """

    name: str
    target: str
    options: str
    capabilities: Capabilities

    def load(self) -> EngineFn:
        """The engine function (imports its module)."""
        fn: EngineFn = _attribute(self.name, self.target)
        return fn

    def options_class(self) -> type[Options]:
        """The engine's options class (imports its module)."""
        cls: type[Options] = _attribute(self.name, self.options)
        return cls


_PROVER = Capabilities(
    proves_optimality=True, reports_optimal=True, proves_infeasibility=True, lower_bounds=True, anytime=True
)
_PAPER = Capabilities(proves_infeasibility=True, anytime=True)
_PLANNER_OPT = Capabilities(proves_optimality=True, reports_optimal=True, proves_infeasibility=True)
_PLANNER = Capabilities(proves_infeasibility=True)
_PDDL_OPTIONS = "mocct_smt.engines.pddl:PddlOptions"


def _spec(name: str, target: str, options: str, capabilities: Capabilities) -> tuple[str, EngineSpec]:
    return name, EngineSpec(name, target, options, capabilities)


ENGINE_SPECS: dict[str, EngineSpec] = dict(
    [
        _spec("auto", "mocct_smt.engines.auto:run", "mocct_smt.engines.auto:AutoOptions",
              dataclasses.replace(_PROVER, randomised=True, warm_start=True)),
        _spec("exact", "mocct_smt.engines.exact:run", "mocct_smt.engines.exact:ExactOptions", _PROVER),
        _spec("smt", "mocct_smt.engines.smt:run", "mocct_smt.engines.smt:SmtOptions", _PROVER),
        _spec("astar", "mocct_smt.engines.astar:run", "mocct_smt.engines.astar:AstarOptions", _PROVER),
        _spec("basic", "mocct_smt.engines.paper:run_basic", "mocct_smt.engines.paper:BasicOptions", _PAPER),
        _spec("ons", "mocct_smt.engines.paper:run_ons", "mocct_smt.engines.paper:OnsOptions", _PAPER),
        _spec("lns", "mocct_smt.engines.lns:run", "mocct_smt.engines.lns:LnsOptions",
              Capabilities(reports_optimal=True, proves_infeasibility=True, lower_bounds=True, anytime=True,
                           randomised=True, warm_start=True)),
        _spec("trips", "mocct_smt.engines.trips:run", "mocct_smt.engines.trips:TripsOptions",
              Capabilities(reports_optimal=True, proves_infeasibility=True, lower_bounds=True, anytime=True,
                           randomised=True, warm_start=True)),
        _spec("pddl:symk-opt", "mocct_smt.engines.pddl:run_symk_opt", _PDDL_OPTIONS, _PLANNER_OPT),
        _spec("pddl:fast-downward", "mocct_smt.engines.pddl:run_fast_downward", _PDDL_OPTIONS, _PLANNER),
        _spec("pddl:fast-downward-opt", "mocct_smt.engines.pddl:run_fast_downward_opt", _PDDL_OPTIONS,
              _PLANNER_OPT),
        _spec("pddl:enhsp", "mocct_smt.engines.pddl:run_enhsp", _PDDL_OPTIONS, _PLANNER),
    ]
)

# Engines that do not prove optima (heuristics, satisficing planners): verify
# --against and batch --against refuse them, a gap to them proves nothing.
NEVER_PROVE: tuple[str, ...] = tuple(
    n for n, s in ENGINE_SPECS.items() if not s.capabilities.proves_optimality
)
# Engines whose results are never 'optimal': a plan file claiming 'optimal' from one of these is inconsistent.
NEVER_OPTIMAL: tuple[str, ...] = tuple(n for n, s in ENGINE_SPECS.items() if not s.capabilities.reports_optimal)


def engine_names() -> list[str]:
    """The engines that can be asked for."""
    return sorted(ENGINE_SPECS)


def _did_you_mean(name: str) -> str:
    import difflib

    close = difflib.get_close_matches(name.lower(), engine_names(), n=1, cutoff=0.6)
    return f"; did you mean '{close[0]}'?" if close else ""


def get_engine(name: str) -> EngineFn:
    """The engine function for ``name``.

    Raises
    ------
    EngineUnavailableError
        For an unknown engine, or one whose optional dependencies are not
        installed.
    """
    return engine_spec(name).load()


def engine_spec(name: str) -> EngineSpec:
    """The registry's entry for ``name`` (its options class and capabilities).

    Raises
    ------
    EngineUnavailableError
        For an unknown engine.
    """
    spec = ENGINE_SPECS.get(name)
    if spec is None:
        raise EngineUnavailableError(
            f"unknown engine '{name}'{_did_you_mean(name)} (choose from {', '.join(engine_names())})"
        )
    return spec


def engine_options(name: str, values: Mapping[str, Any] | None = None) -> Options:
    """The options ``values`` for engine ``name``, checked (see :mod:`mocct_smt.engines.options`).

    Raises
    ------
    EngineUnavailableError
        The engine is unknown or misses a dependency.
    EngineOptionError
        An option it does not have, or a value of the wrong kind.
    """
    return engine_spec(name).options_class().parse(values)


def _attribute(name: str, target: str) -> Any:
    """``module:attribute`` of engine ``name``, imported; a missing package is a clear error."""
    module_name, attr = target.split(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise EngineUnavailableError(
            f"engine '{name}' needs a package that is not installed: {exc.name}"
        ) from None
    return getattr(module, attr)

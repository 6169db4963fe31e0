"""Admissible lower bounds on the MOCCT optimum, each with its argument in its docstring and its premises as code.

Engines obtain every bound through :func:`obtain` (or ask :func:`applies`),
by name, never by calling a bound's formula: :mod:`.catalog` checks the
bound's premises (:mod:`.premises`) first, in one place, and gives ``None``
where one fails. Engines depend on these, not on each other.

* :mod:`.premises`: what the arguments assume of an instance, as predicates;
* :mod:`.catalog`: every bound by name, with its module and builder;
* :mod:`.requirements`: what the goal requires of where objects end (the
  sites ``A_o``), and when hull perimeters obey ``dist``'s triangle inequality;
* :mod:`.heuristic`: the step model's heuristic, ``astar``'s ``h``, the
  maximum of the terms below and of the requirement, one-step and pair terms
  argued there; and the root bound;
* :mod:`.walk`: the robots' shortest walks through the sites to clear;
* :mod:`.count`: the goal-count bound, and its form on a plan's last step;
* :mod:`.delivery`: the delivery-group bound (capacities, merges, the way back);
* :mod:`.steps_needed`: the steps a plan still needs (for the horizon);
* :mod:`.prices`: step prices, a one-step lookahead with learned bounds
  (``smt``'s dives and propagator);
* :mod:`.routing` (with :mod:`.network`, :mod:`.cuts`, :mod:`.relaxation`):
  the bounds of vehicle routing (the exact TSP for one robot that holds
  everything, the two-index relaxation with rounded capacity cuts otherwise)
  where every customer must end at one depot, robots start there, solo.

Every bound reads ``inst.dist`` as a metric: the loader closes a distances
matrix under shortest paths, and Euclidean distances are one.

The routing names below are loaded on first use: :mod:`.routing` imports
:mod:`mocct_smt.routing`, which imports :mod:`.requirements`, so an eager
import here would close a loop.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from .catalog import CATALOG, applies, failing_premises, obtain, premises_of
from .premises import PREMISES, Premise
from .requirements import SiteRequirements, goal_named_sites, site_requirements

if TYPE_CHECKING:
    from .routing import RoutingBound

__all__ = [
    "CATALOG",
    "PREMISES",
    "Premise",
    "RoutingBound",
    "SiteRequirements",
    "applies",
    "failing_premises",
    "goal_named_sites",
    "obtain",
    "premises_of",
    "site_requirements",
]


def __getattr__(name: str) -> Any:
    if name == "RoutingBound":
        return getattr(importlib.import_module(".routing", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

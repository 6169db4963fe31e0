"""Typed statistics of a solve, by engine family, with the JSON names of SPEC Section 5.

A result's ``stats`` is a mapping of field names to JSON values (SPEC
Section 5): plan files written by one version are read by the next, and a
reader looks fields up by name. Engines build their statistics as one of the
dataclasses here, so that every field an engine reports is declared once,
with its type and meaning, and a misspelt name is a type error (attribute
writes, checked by mypy) or a :class:`KeyError` (item writes) instead of a
silent new field.

Every class is also a :class:`~collections.abc.MutableMapping` of the fields
that are set: a field whose value is ``None`` is not reported (it is absent
from the mapping and from the JSON). ``dict(stats)``, ``stats.get("x")`` and
``stats == {...}`` behave as they do on the plain dictionaries of plans read
from files.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator, Mapping, MutableMapping
from dataclasses import dataclass
from typing import Any, TypeVar

__all__ = ["Stats", "StatsT", "with_stats"]

StatsT = TypeVar("StatsT", bound="Stats")


@dataclass(eq=False)
class Stats(MutableMapping[str, Any]):
    """The fields every engine may report (the base of each family).

    Attributes
    ----------
    time_s
        Seconds the engine ran.
    stopped
        Why it ended before a proof: ``"time limit"``, ``"memory limit"``,
        ``"interrupted"``, ``"gap"``, ...
    signal
        The signal that interrupted it (``"SIGTERM"``, ...), when not Ctrl-C.
    proof
        How ``infeasible`` or ``optimal`` was proven, where the engine says
        (``"no goal state"``, ...).
    proved_by
        ``auto``: the engine or bound that proved the result.
    lower_bound_kind
        What the lower bound is (``"heuristic"``, ``"routing bound"``, ...).
    from_initial
        The result is the user's ``--initial`` plan (nothing cheaper found).
    fallback
        The plan is the direct plan because the search found none (``"direct"``).
    warning
        Something the user should know about the result.
    note
        A remark on how the result was reached.
    """

    time_s: float | None = None
    stopped: str | None = None
    signal: str | None = None
    proof: str | None = None
    proved_by: str | None = None
    lower_bound_kind: str | None = None
    from_initial: bool | None = None
    fallback: str | None = None
    warning: str | None = None
    note: str | None = None

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        """Every field this family can report, in declaration order."""
        return tuple(f.name for f in dataclasses.fields(cls))

    def updated(self: StatsT, **values: Any) -> StatsT:
        """A copy with ``values`` set (the result's stats are shared; copy before changing)."""
        copy = dataclasses.replace(self)
        for key, value in values.items():
            copy[key] = value
        return copy

    def __getitem__(self, key: str) -> Any:
        if key not in self.field_names():
            raise KeyError(key)
        value = getattr(self, key)
        if value is None:
            raise KeyError(key)
        return value

    def __setitem__(self, key: str, value: Any) -> None:
        if key not in self.field_names():
            raise KeyError(f"{type(self).__name__} has no statistic {key!r}")
        setattr(self, key, value)

    def __delitem__(self, key: str) -> None:
        if key not in self:
            raise KeyError(key)
        setattr(self, key, None)

    def __iter__(self) -> Iterator[str]:
        return (k for k in self.field_names() if getattr(self, k) is not None)

    def __len__(self) -> int:
        return sum(1 for _ in self)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({dict(self)!r})"


def with_stats(stats: Mapping[str, Any], **values: Any) -> Mapping[str, Any]:
    """``stats`` with ``values`` set: a typed copy of a :class:`Stats`, a new dict of any other mapping."""
    if isinstance(stats, Stats):
        return stats.updated(**values)
    return {**stats, **values}


# --- search (exact, astar) ---

# the JSON order the search has always written: the time, the counters, then the rest
_SEARCH_FIRST = ("time_s", "expanded", "generated", "stored", "intermediate", "dive_expanded", "peak_rss_mb")


@dataclass(eq=False)
class SearchStats(Stats):
    """What the shared search core (:func:`mocct_smt.engines.search.best_first`) reports: ``exact``, ``astar``.

    (``basic``, ``ons`` and ``lns`` run the same core inside, and report
    their own totals.)

    The base's ``time_s`` is the search's own time (from the root node on)
    and ``stopped`` the limit that ended it (``"time limit"``,
    ``"memory limit"``, ``"node limit"``, ``"interrupted"``, ``"stop
    requested"``). The fields are reported in the order the search has
    always written them: ``time_s``, the counters below, then the base's.

    Attributes
    ----------
    expanded
        Nodes expanded (full states and intermediate nodes, the opening
        dive's included).
    generated
        Children generated: successor states (joint steps), or with operator
        decomposition the partial steps that expansions yield (complete ones
        included), before the duplicate and cutoff rules.
    stored
        Nodes kept in the node table (the root, queued children, and the
        opening dive's plan).
    intermediate
        Operator decomposition only: intermediate nodes (partial steps) queued.
    dive_expanded
        Operator decomposition only: of ``expanded``, those of the opening
        depth-first dive for an early incumbent (0 when there was none).
    peak_rss_mb
        The largest resident memory the memory limit's checks saw, in MB
        (absent when none was taken).
    """

    expanded: int | None = None
    generated: int | None = None
    stored: int | None = None
    intermediate: int | None = None
    dive_expanded: int | None = None
    peak_rss_mb: float | None = None

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        """Every field: ``time_s``, the search's counters, then the rest of the base's (the JSON order)."""
        return _SEARCH_FIRST + tuple(n for n in super().field_names() if n not in _SEARCH_FIRST)


__all__ += ["SearchStats"]

# --- smt ---


@dataclass(eq=False)
class SmtStats(Stats):
    """The statistics of ``smt`` (:mod:`mocct_smt.engines.smt`).

    Attributes
    ----------
    scale
        Scaled integer units per distance unit of the encoding.
    bounds
        The bounds used: ``"propagator"``, ``"static"`` or ``"none"``.
    dive
        The dives before z3: ``time_s``, ``trials``, ``lower_bound``, and ``cost`` (a plan found) or ``stopped``.
    actions
        Actions of the encoding (per step).
    warm_start
        The warm start's ons run: ``engine``, ``status``, ``time_s``, and ``cost`` (its plan) or ``reason``.
    horizon_reached
        The largest horizon encoded (0: the solve ended before z3).
    horizons
        Per horizon solved: ``horizon``, ``time_s`` and ``plans`` (the better plans z3 found there).
    proof_stopped_early
        The horizons in turn stopped before the bound: no longer plan can be cheaper.
    rounding_slack
        Distance units the encoding's rounding may undershoot a plan's cost by.
    scaled_cost
        The plan's scaled cost ``K`` (the SMT-LIB export at ``K`` is sat).
    scaled_lower_bound
        A proven scaled lower bound (the SMT-LIB export one below it is unsat).
    lower_bound
        With ``proof == "bound"``: the true-cost lower bound that the plan meets.
    first_plan_fallback
        Seconds the single check at the bound ran without a first plan before the horizons in turn took over.
    phases_s
        Wall seconds per phase: ``setup``, ``dive``, ``warm_start``, ``encode``, ``check``, ``decode``, ``budget``.
    bound_propagations
        The propagator's bounds on the cost to go, propagated.
    bound_prunes
        States the propagator refuted (no plan from them within the horizon).
    bound_cuts
        States and actions the propagator cut by the budget.
    merge_cuts
        Two-step paths the propagator cut (one step of no greater cost does the same).
    z3_conflicts
        z3's conflicts.
    z3_decisions
        z3's decisions.
    z3_propagations
        z3's propagations.
    z3_memory
        z3's memory in MB at the end.
    z3_max_memory
        z3's peak memory in MB.
    z3_restarts
        z3's restarts.
    """

    scale: int | None = None
    bounds: str | None = None
    dive: dict[str, Any] | None = None
    actions: int | None = None
    warm_start: dict[str, Any] | None = None
    horizon_reached: int | None = None
    horizons: list[dict[str, Any]] | None = None
    proof_stopped_early: bool | None = None
    rounding_slack: float | None = None
    scaled_cost: int | None = None
    scaled_lower_bound: int | None = None
    lower_bound: float | None = None
    first_plan_fallback: float | None = None
    phases_s: dict[str, float] | None = None
    bound_propagations: int | None = None
    bound_prunes: int | None = None
    bound_cuts: int | None = None
    merge_cuts: int | None = None
    z3_conflicts: int | None = None
    z3_decisions: int | None = None
    z3_propagations: int | None = None
    z3_memory: float | None = None
    z3_max_memory: float | None = None
    z3_restarts: int | None = None


__all__ += ["SmtStats"]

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
from typing import Any, TypeVar, overload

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
        ``"interrupted"``, ``"gap"``, ..., or ``"finished"`` (it ran to its
        end without one); :func:`mocct_smt.api.solve` sets it on every
        result that is neither ``optimal`` nor ``infeasible``.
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
    phase
        Where the run was when it stopped, when that was before any engine
        (``"loading the instance"``).

    Every engine reports these; a reader reads them as attributes
    (``result.stats.stopped``), typed, and the fields of one family through
    :meth:`of_family`.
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
    phase: str | None = None

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        """Every field this family can report, in declaration order."""
        return tuple(f.name for f in dataclasses.fields(cls))

    @classmethod
    def of(cls: type[StatsT], stats: Mapping[str, Any]) -> StatsT:
        """``stats`` as this family: the same object if it is one, else a new one with each field of the mapping set.

        Parameters
        ----------
        stats
            Typed statistics, or a plain mapping of field names (a caller's
            own result, a plan file's ``stats``).

        Raises
        ------
        KeyError
            The mapping names a field this family does not declare.
        """
        if isinstance(stats, cls):
            return stats
        out = cls()
        for key, value in stats.items():
            out[key] = value
        return out

    def of_family(self, family: type[StatsT]) -> StatsT:
        """These statistics as ``family``, whose own fields a reader then reads as typed attributes.

        Parameters
        ----------
        family
            The family the engine that made them reports
            (:class:`SearchStats` for ``astar``'s result, ...).

        Raises
        ------
        TypeError
            They are of another family.
        """
        if not isinstance(self, family):
            raise TypeError(f"{type(self).__name__} statistics are not {family.__name__}")
        return self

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


@overload
def with_stats(stats: StatsT, **values: Any) -> StatsT: ...


@overload
def with_stats(stats: Mapping[str, Any], **values: Any) -> Mapping[str, Any]: ...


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
    core
        Operator decomposition only: which step builder ran, ``"compiled"``
        (:mod:`mocct_smt.core`) or ``"python"``.
    """

    expanded: int | None = None
    generated: int | None = None
    stored: int | None = None
    intermediate: int | None = None
    dive_expanded: int | None = None
    peak_rss_mb: float | None = None
    core: str | None = None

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
        The bounds used: ``"propagator"``, ``"static"``, ``"both"`` or ``"none"``.
    dive
        The dives before z3: ``time_s``, ``trials``, ``lower_bound``, and ``cost`` (a plan found) or ``stopped``;
        ``stalled`` (true) when they ended because their bound stopped paying (``SmtOptions.dive_seconds``).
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


# --- paper, lns, auto ---

from typing import ClassVar  # noqa: E402  (this block's own import: the blocks above and below stay apart)

__all__ += ["AutoStats", "LnsStats", "PaperStats", "TripsStats"]


@dataclass(eq=False, repr=False)
class PaperStats(Stats):
    """The statistics of ``basic`` and ``ons`` (:mod:`mocct_smt.engines.paper`).

    Attributes
    ----------
    expanded
        States expanded, summed over the tiers searched.
    generated
        Successors generated, summed over the tiers.
    stored
        States stored, summed over the tiers.
    tier
        The search space of the last search run: 1 (goal and goal-named sites
        and merges), 2 (every bundle site), 3 (the full step model).
    """

    expanded: int | None = None
    generated: int | None = None
    stored: int | None = None
    tier: int | None = None


@dataclass(eq=False, repr=False)
class _NullsReported(Stats):
    """A family some of whose fields are reported even when None (JSON ``null``), as they were before the typed classes.

    The fields of ``null_fields`` are reported on every instance, and those
    :meth:`report_null` names on one; such a field stays reported while it is
    None, until deleted (``del stats[name]`` makes it absent).
    """

    null_fields: ClassVar[frozenset[str]] = frozenset()

    def __post_init__(self) -> None:
        self._nulls: set[str] = set(self.null_fields)

    def report_null(self, key: str) -> None:
        """Report field ``key`` as null while it is None."""
        if key not in self.field_names():
            raise KeyError(f"{type(self).__name__} has no statistic {key!r}")
        self._nulls.add(key)

    def updated(self: NullsT, **values: Any) -> NullsT:
        """A copy with ``values`` set (the fields reported as null too)."""
        copy = dataclasses.replace(self)
        copy._copy_extras(self)
        for key, value in values.items():
            copy[key] = value
        return copy

    def _copy_extras(self, other: _NullsReported) -> None:
        """Take what ``other`` holds beyond its fields (the names reported as null)."""
        self._nulls = set(other._nulls)

    def __getitem__(self, key: str) -> Any:
        if key in self._nulls and getattr(self, key) is None:
            return None
        return super().__getitem__(key)

    def __delitem__(self, key: str) -> None:
        if key not in self:
            raise KeyError(key)
        self._nulls.discard(key)
        setattr(self, key, None)

    def __iter__(self) -> Iterator[str]:
        return (k for k in self.field_names() if getattr(self, k) is not None or k in self._nulls)


NullsT = TypeVar("NullsT", bound=_NullsReported)


@dataclass(eq=False, repr=False)
class LnsStats(_NullsReported):
    """The statistics of ``lns`` (:mod:`mocct_smt.engines.lns`).

    ``start_cost`` and ``start_stats`` are always reported, as they were
    before this class: null when there is no start plan, and when ``ons``
    did not run for the start.

    Attributes
    ----------
    start_cost
        The cost of the plan the search started from (null: none).
    start_kind
        Where it came from: ``"initial"``, ``"direct"``, ``"routes"``, ``"ons"`` or ``"none"``.
    start_stats
        ``ons``'s statistics for the start (a plain mapping; null when ons did not run).
    history
        ``[[seconds, cost], ...]``: the cost of the best plan, each time it fell.
    iterations
        Neighbourhoods destroyed and repaired.
    tries
        Neighbourhoods tried, per kind (``window``, ``tail``).
    improvements
        Repairs accepted, per kind.
    """

    null_fields: ClassVar[frozenset[str]] = frozenset({"start_cost", "start_stats"})

    start_cost: float | None = None
    start_kind: str | None = None
    start_stats: dict[str, Any] | None = None
    history: list[list[float]] | None = None
    iterations: int | None = None
    tries: dict[str, int] | None = None
    improvements: dict[str, int] | None = None


@dataclass(eq=False, repr=False)
class TripsStats(_NullsReported):
    """The statistics of ``trips`` (:mod:`mocct_smt.engines.trips`).

    Attributes
    ----------
    start_cost
        The cost of the schedule the search started from (null: none).
    start_kind
        Where it came from: ``"direct"``, ``"fleet"`` (PyVRP's routes),
        ``"insertion"``, ``"initial"`` or ``"ons"`` (a plan read back as trips).
    starts
        The cost of every start that had a schedule, by kind.
    history
        ``[[seconds, cost], ...]``: the cost of the best plan, each time it fell.
    iterations
        Destroy-and-repair rounds.
    improvements
        Rounds that improved the best plan, per destroy operator.
    """

    null_fields: ClassVar[frozenset[str]] = frozenset({"start_cost"})

    start_cost: float | None = None
    start_kind: str | None = None
    starts: dict[str, float] | None = None
    history: list[list[float]] | None = None
    iterations: int | None = None
    improvements: dict[str, int] | None = None


@dataclass(eq=False, repr=False)
class AutoStats(_NullsReported):
    """The statistics of ``auto`` (:mod:`mocct_smt.engines.auto`): its own, and those of the result it returns.

    ``auto`` returns one engine's result (the first plan, a prover's or a
    helper's) with that engine's statistics and its own (:meth:`of`).
    Declared here are the fields of the first plan, of the search core
    (``astar``, ``exact``), of ``basic``/``ons``, of ``lns`` and of ``smt``.
    A field a child reports that is not declared (from an engine raced
    through the ``race`` option, or one a child gained later) is kept as it
    is, reported after the declared ones and listed by :attr:`unlisted`: it
    never fails the run. ``proved_by`` is always reported (null: no proof),
    as it was before this class; a child's null fields stay null.

    Attributes
    ----------
    engines
        Per engine (and ``"first plan"``, ``"routing bound"``): its status and seconds.
    upper_bound_from
        The plan that a prover's search below its cost proved optimal (``"first plan"``, ``"astar (quick)"``).
    kind
        Where the first plan came from: ``"initial"``, ``"direct"`` or ``"routes"``.
    bound_kind
        The kind of the routing lower bound, on a pure routing instance.
    expanded
        astar, exact, basic, ons: states expanded.
    generated
        astar, exact, basic, ons: successors generated.
    stored
        astar, exact, basic, ons: states stored.
    intermediate
        astar: partial steps of the operator decomposition expanded.
    dive_expanded
        astar: states expanded by its dives.
    peak_rss_mb
        astar, exact: the search's peak resident memory in MB.
    tier
        basic, ons: the search space of the last search run.
    start_cost
        lns, trips: the cost of the plan it started from.
    start_kind
        lns, trips: where that plan came from.
    starts
        trips: the cost of every start, by kind.
    start_stats
        lns: ``ons``'s statistics for the start.
    history
        lns, trips: ``[[seconds, cost], ...]`` of its best plan.
    iterations
        lns, trips: neighbourhoods destroyed and repaired.
    tries
        lns: neighbourhoods tried, per kind.
    improvements
        lns: repairs accepted, per kind; trips: rounds that improved the best plan, per destroy operator.
    scale
        smt: the encoding's cost scale.
    bounds
        smt: the bounds it used (``"propagator"``, ``"static"``, ``"both"``, ``"none"``).
    horizon_reached
        smt: the last horizon encoded.
    horizons
        smt: per horizon, its seconds and plans.
    rounding_slack
        smt: the encoding's rounding slack at the last horizon.
    scaled_cost
        smt: the plan's cost in the encoding's scaled units.
    scaled_lower_bound
        smt: the proven lower bound in scaled units.
    lower_bound
        smt: the lower bound its bound proved.
    actions
        smt: the encoding's actions.
    phases_s
        smt: seconds per phase.
    dive
        smt: its dives' statistics.
    warm_start
        smt: its ons warm start's statistics.
    proof_stopped_early
        smt: the proof ended before the last horizon.
    bound_propagations
        smt: the bound propagator's propagations.
    bound_prunes
        smt: the bound propagator's prunes.
    bound_cuts
        smt: the bound propagator's cuts.
    merge_cuts
        smt: the bound propagator's merge cuts.
    first_plan_fallback
        smt: seconds spent before it fell back to a fresh solve.
    z3_conflicts
        smt: z3's conflicts.
    z3_decisions
        smt: z3's decisions.
    z3_propagations
        smt: z3's propagations.
    z3_memory
        smt: z3's memory in MB.
    z3_max_memory
        smt: z3's peak memory in MB.
    z3_restarts
        smt: z3's restarts.
    """

    null_fields: ClassVar[frozenset[str]] = frozenset({"proved_by"})

    engines: dict[str, Any] | None = None
    upper_bound_from: str | None = None
    kind: str | None = None
    bound_kind: str | None = None
    expanded: int | None = None
    generated: int | None = None
    stored: int | None = None
    intermediate: int | None = None
    dive_expanded: int | None = None
    peak_rss_mb: float | None = None
    tier: int | None = None
    start_cost: float | None = None
    start_kind: str | None = None
    start_stats: dict[str, Any] | None = None
    starts: dict[str, float] | None = None
    history: list[list[float]] | None = None
    iterations: int | None = None
    tries: dict[str, int] | None = None
    improvements: dict[str, int] | None = None
    scale: int | None = None
    bounds: str | None = None
    horizon_reached: int | None = None
    horizons: list[Any] | None = None
    rounding_slack: float | None = None
    scaled_cost: float | None = None
    scaled_lower_bound: float | None = None
    lower_bound: float | None = None
    actions: int | None = None
    phases_s: dict[str, float] | None = None
    dive: dict[str, Any] | None = None
    warm_start: dict[str, Any] | None = None
    proof_stopped_early: bool | None = None
    bound_propagations: int | None = None
    bound_prunes: int | None = None
    bound_cuts: int | None = None
    merge_cuts: int | None = None
    first_plan_fallback: float | None = None
    z3_conflicts: int | None = None
    z3_decisions: int | None = None
    z3_propagations: int | None = None
    z3_memory: float | None = None
    z3_max_memory: float | None = None
    z3_restarts: int | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        self._unlisted: dict[str, Any] = {}

    @classmethod
    def of(cls, stats: Mapping[str, Any]) -> AutoStats:
        """A child engine's statistics as auto's: every field it reports, as it reports it (null ones too)."""
        out = cls()
        names = cls.field_names()
        for key, value in stats.items():
            if key not in names:
                out._unlisted[key] = value
                continue
            setattr(out, key, value)
            if value is None:
                out.report_null(key)
        return out

    @property
    def unlisted(self) -> dict[str, Any]:
        """The fields a child reported that this class does not declare (kept as they were)."""
        return dict(self._unlisted)

    def _copy_extras(self, other: _NullsReported) -> None:
        """Take the null-reported names and the undeclared fields of ``other``."""
        super()._copy_extras(other)
        if isinstance(other, AutoStats):
            self._unlisted = dict(other._unlisted)

    def __getitem__(self, key: str) -> Any:
        if key in self._unlisted:
            return self._unlisted[key]
        return super().__getitem__(key)

    def __delitem__(self, key: str) -> None:
        if key in self._unlisted:
            del self._unlisted[key]
            return
        super().__delitem__(key)

    def __iter__(self) -> Iterator[str]:
        yield from super().__iter__()
        yield from self._unlisted


# --- pddl ---

__all__ += ["PddlStats"]


@dataclass(eq=False, repr=False)
class PddlStats(_NullsReported):
    """The statistics of the ``pddl:*`` engines (:mod:`mocct_smt.engines.pddl`).

    Attributes
    ----------
    export_s
        Seconds the lifted export took.
    problem_bytes
        The size of ``problem.pddl``.
    cost_scale
        Integer action-cost units per distance unit of the export.
    planner_s
        Seconds the planner ran.
    planner_exit
        The planner's exit code (null when it was killed at the limit; absent when it did not run).
    planner_status
        The planner's result as a unified-planning status name
        (``SOLVED_OPTIMALLY``, ...), or why it was not run.
    up_validation
        unified-planning's validator on the planner's plan: ``"valid"``, or
        why it was skipped.
    validate_s
        Seconds mapping the plan back and validating it took.
    plan_steps
        Steps of the plan, once its actions are grouped.
    """

    export_s: float | None = None
    problem_bytes: int | None = None
    cost_scale: int | None = None
    planner_s: float | None = None
    planner_exit: int | None = None
    planner_status: str | None = None
    up_validation: str | None = None
    validate_s: float | None = None
    plan_steps: int | None = None

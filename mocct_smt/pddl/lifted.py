"""The lifted export: the instance as a unified-planning problem over the fixed
domains of :mod:`mocct_smt.pddl.domains`, and lifted plans back to unit
operations.

:func:`lifted_problem` builds the UP problem (the domain's types, fluents and
actions; the instance's objects, static facts and cost functions in the
initial state, the goal, the metric); :func:`build_lifted` also writes it
with UP's ``PDDLWriter`` (:mod:`mocct_smt.pddl.writer`) and keeps what is
needed to read a plan:
the names, the skim sets and the cost scale. :func:`lifted_plan_infos`
turns a planner's plan (action name and arguments per line) into the
:class:`~mocct_smt.pddl.problem.ActionInfo` sequence that
:func:`~mocct_smt.pddl.plans.sequential_to_ops` replays, exactly as for the
ground export: drives commit robots, one transfer per unit.

Costs are integers: every path length times ``scale`` (a power of ten), as in
the ground export. Masses are integers on the instance's mass grid
(:func:`mass_grid`), so capacity levels and sums are exact.
"""

from __future__ import annotations

import functools
import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from ..errors import PlanError
from ..model import Combine, Instance, Mode
from .domains import LiftedDomain, add_domain
from .errors import GoalFalseError, GroundingCapError
from .goal import Linear, UPGoalWalker
from .names import NameMap, pddl_name
from .problem import MAX_LEVELS, MAX_SCALED_COST, ActionInfo, check_horizon

__all__ = [
    "LiftedTask", "MAX_SKIM_SETS", "build_lifted", "lifted_plan_infos", "lifted_problem", "mass_grid",
    "shared_domain_text",
]

#: Cap on the number of skim-set objects.
MAX_SKIM_SETS = 20_000


def mass_grid(inst: Instance) -> tuple[int, tuple[int, ...], tuple[int, ...], int]:
    """Masses and capacities as integers on the loader's exact grid (:mod:`mocct_smt.exact`).

    Returns
    -------
    tuple
        ``(scale, object mass units, solo capacity units per robot, pair capacity units)``.
    """
    return inst.mass_scale, inst.mass_units, inst.solo_capacity_units, inst.pair_capacity_units


@dataclass
class LiftedTask:
    """A lifted export of an instance, with what is needed to read its plans.

    Attributes
    ----------
    inst
        The instance.
    numeric
        Whether this is the numeric variant.
    domain, problem
        The PDDL texts (written by unified-planning's ``PDDLWriter`` from
        ``up_problem``).
    names
        PDDL object names (kinds ``robot``, ``site``, ``object``, ``level``,
        ``step``, ``skim``).
    skim_sets
        ``(anchor, members)`` of each skim-set object, members in chain order
        (the anchor first).
    scale
        Integer cost = round(length × scale).
    up_problem
        The unified-planning :class:`~unified_planning.model.Problem`.
    """

    inst: Instance
    numeric: bool
    domain: str
    problem: str
    names: NameMap
    skim_sets: list[tuple[int, tuple[int, ...]]]
    scale: int
    warnings: list[str] = field(default_factory=list)
    up_problem: Any = None


def lifted_problem(inst: Instance, *, numeric: bool = False, scale: int | None = None) -> Any:
    """The lifted export of an instance as a unified-planning problem.

    The same task that ``mocct-smt export-pddl`` writes: the lifted domain of
    :mod:`mocct_smt.pddl.domains` (types, fluents, actions with parameters),
    the instance's objects, its initial state (with the static facts and cost
    functions) and goal, and the metric (the action costs in the classical
    variant; the final ``total-cost`` fluent in the numeric one). It can be
    handed to any unified-planning engine without files; a plan's action
    instances map back to steps with :func:`read_lifted_plan` on the
    :class:`LiftedTask` of :func:`build_lifted`.

    Parameters
    ----------
    inst
        The instance.
    numeric
        The numeric variant (mass as numeric fluents; ENHSP), also the only
        one that optimises ``combine: max``.
    scale
        Integer cost = round(length × scale); by default the largest power of
        ten up to 10⁶ that keeps every cost below 2·10⁸.

    Returns
    -------
    unified_planning.model.Problem
        The problem, in its own unified-planning environment.

    Raises
    ------
    GoalFalseError
        When the goal simplifies to false (no state satisfies it).
    GroundingCapError
        Horizon, mass levels, skim sets or a goal comparison above their caps.
    """
    return build_lifted(inst, numeric=numeric, scale=scale).up_problem


def build_lifted(inst: Instance, *, numeric: bool = False, scale: int | None = None) -> LiftedTask:
    """The lifted export of an instance: the UP problem, its PDDL texts and
    what is needed to read plans (the domain text is the same for every
    instance).

    Parameters
    ----------
    inst
        The instance.
    numeric
        The numeric variant (ENHSP); also the only one that optimises
        ``combine: max``.
    scale
        Integer cost = round(length × scale); by default chosen from the
        longest cost.

    Returns
    -------
    LiftedTask

    Raises
    ------
    GoalFalseError
        When the goal simplifies to false (no state satisfies it).
    GroundingCapError
        Horizon, mass levels, skim sets or a goal comparison above their caps.
    """
    from .writer import lifted_texts

    check_horizon(inst)
    task = _LiftedBuilder(inst, numeric, scale).build()
    header = (
        f"; {inst.name}: mode {inst.mode.value}, combine {inst.combine.value}, horizon {inst.horizon}; "
        f"costs are path lengths x {task.scale}\n"
    )
    task.problem = header + lifted_texts(task.up_problem, numeric)[1]
    task.domain = shared_domain_text(numeric)
    return task


@functools.cache
def shared_domain_text(numeric: bool) -> str:
    """The lifted domain's PDDL text, written by UP's writer from a problem
    that holds only the domain (and, classical, its action costs), so that
    the text is the same for every instance: the requirements of the domain
    file do not depend on the goal."""
    from unified_planning.environment import Environment
    from unified_planning.model import Problem

    from .writer import lifted_texts

    env = Environment()
    env.credits_stream = None
    problem = Problem(_problem_name("domain"), environment=env)
    _metric(problem, add_domain(problem, numeric))
    return lifted_texts(problem, numeric)[0]


def _metric(problem: Any, dom: LiftedDomain) -> None:
    """Classical: the action costs of the domain; numeric: the final ``total-cost``."""
    from unified_planning.model.metrics import MinimizeActionCosts, MinimizeExpressionOnFinalState

    env = problem.environment
    if dom.numeric:
        problem.add_quality_metric(MinimizeExpressionOnFinalState(dom.f("total-cost"), environment=env))
    else:
        problem.add_quality_metric(MinimizeActionCosts(dom.costs, environment=env))


class _LiftedBuilder:
    def __init__(self, inst: Instance, numeric: bool, scale: int | None) -> None:
        from unified_planning.environment import Environment
        from unified_planning.model import Problem

        self.fixed_scale = scale
        self.inst = inst
        self.numeric = numeric
        self.names = NameMap()
        self.warnings: list[str] = []
        self.env = Environment()
        self.env.credits_stream = None
        self.em = self.env.expression_manager
        self.problem = Problem(_problem_name(inst.name), environment=self.env)
        self.dom = add_domain(self.problem, numeric)

    # ----------------------------------------------------------------- helpers
    def objects(self, kind: str, type_name: str, names: list[tuple[int, str]]) -> list[Any]:
        """UP objects of one type, named as the name map names them."""
        from unified_planning.model import Object

        t = self.dom.types[type_name]
        out = [Object(self.names.add(kind, i, name), t, self.env) for i, name in names]
        self.problem.add_objects(out)
        return out

    def fact(self, name: str, *args: Any) -> None:
        self.problem.set_initial_value(self.dom.f(name, *args), True)

    def value(self, fn: str, args: tuple[Any, ...], v: int) -> None:
        self.problem.set_initial_value(self.dom.f(fn, *args), self.em.Int(v))

    def build(self) -> LiftedTask:
        inst = self.inst
        self.R = self.objects("robot", "robot", [(i, pddl_name("r", i, r.id)) for i, r in enumerate(inst.robots)])
        self.S = self.objects("site", "site", [(i, pddl_name("s", i, s)) for i, s in enumerate(inst.site_ids)])
        self.O = self.objects("object", "item", [(i, pddl_name("o", i, o.id)) for i, o in enumerate(inst.objects)])
        goal = self._goal()  # first: a false goal or one past its cap fails before the rest
        self.units = mass_grid(inst)[1]
        caps = list(inst.solo_capacity_units) if inst.mode.allows_solo else []
        if inst.mode.allows_pairs:
            caps.append(inst.pair_capacity_units)
        self.levels = [] if self.numeric else self._levels(max(caps, default=0))
        self.K = self.objects("step", "stepno", [(k, f"k{k}") for k in range(1, inst.horizon + 1)])
        self.pair_units = self._pair_units()
        self.skim = self._skim_sets(self.pair_units, self.units, inst.pair_capacity_units)
        self.M = self.objects("skim", "skimset", [
            (j, f"m{j}-" + "-".join(str(s) for s in members)) for j, (_, members) in enumerate(self.skim)
        ])
        self.scale = self._scale()
        self._dynamic_init()
        if self.numeric:
            self._numeric_init()
        else:
            self._classical_init(max(caps, default=0))
        self._static_init()
        self._cost_functions()
        for g in [self.dom.f("idle")] + ([self.em.Not(self.dom.f("running"))] if self.numeric else []) + [goal]:
            if not g.is_true():
                self.problem.add_goal(g)
        _metric(self.problem, self.dom)
        if inst.combine is Combine.MAX and not self.numeric:
            self.warnings.append(
                f"{inst.name}: combine is max, but sequential PDDL optimises the sum of the path lengths "
                "(combine: sum) in the classical variant; plans are valid but not max-optimal "
                "(the --numeric variant optimises max)"
            )
        return LiftedTask(inst, self.numeric, "", "", self.names, self.skim, self.scale, self.warnings,
                          self.problem)

    # ----------------------------------------------------------------- parts
    def _levels(self, top: int) -> list[int]:
        """Classical variant: the level objects, the subset sums of the object
        masses up to the largest capacity, and one "heavy" above."""
        sums = {0}
        for u in self.units:
            sums |= {s + u for s in sums if s + u <= top}
            if len(sums) > MAX_LEVELS:
                raise GroundingCapError(
                    "mass levels (distinct sums of object masses up to the largest capacity)",
                    len(sums), MAX_LEVELS, "use --numeric (mass as a numeric fluent)",
                )
        levels = sorted(sums)
        heavy = len(levels)
        names = [(k, pddl_name("l", k, str(v))) for k, v in enumerate(levels)] + [(heavy, pddl_name("l", heavy, "heavy"))]
        self.L = self.objects("level", "level", names)
        self.heavy = heavy
        self.level_index = {v: k for k, v in enumerate(levels)}
        return levels

    def level_of(self, u: int) -> int:
        return self.level_index.get(u, self.heavy)

    def _scale(self) -> int:
        """The largest power of ten up to 10⁶ that keeps every cost below the cap."""
        inst = self.inst
        dist, costs, bundle = inst.dist, inst.costs, inst.bundle_sites
        positions = sorted({*(r.start for r in inst.robots), *bundle})
        self.roads = [(p, a) for p in positions for a in bundle if math.isfinite(dist[p][a])]
        self.links = [(a, d) for a in bundle for d in bundle if a != d and math.isfinite(dist[a][d])]
        self.perims = [inst.perimeter(members) if len(members) > 1 else 0.0 for _, members in self.skim]
        lengths = [dist[p][a] + costs.split for p, a in self.roads]
        lengths += [dist[a][d] + costs.hook for a, d in self.links]
        lengths += [2 * (g + dist[a][d]) for (a, _), g in zip(self.skim, self.perims, strict=True) for d in bundle
                    if math.isfinite(dist[a][d])]
        lengths.append(2 * costs.dock)
        longest = max(lengths, default=1.0)
        scale = 1
        while scale < 10**6 and longest * scale * 10 <= MAX_SCALED_COST:
            scale *= 10
        return self.fixed_scale if self.fixed_scale is not None else scale

    def c(self, x: float) -> int:
        return int(round(x * self.scale))

    def _dynamic_init(self) -> None:
        inst = self.inst
        for i, o in enumerate(inst.objects):
            self.fact("in", self.O[i], self.S[o.site])
        for r, spec in enumerate(inst.robots):
            self.fact("rat", self.R[r], self.S[spec.start])
            self.fact("free", self.R[r])
            q = inst.initial_partner[r]
            if q == r:
                self.fact("solo", self.R[r])
            else:
                self.fact("docked", self.R[r], self.R[q])
        self.fact("idle")
        self.fact("step", self.K[0])
        for k in range(len(self.K) - 1):
            self.fact("succ", self.K[k], self.K[k + 1])

    def _bundles(self) -> tuple[dict[int, int], dict[int, int]]:
        """Mass units and object count at each bundle site."""
        unit_at = {s: 0 for s in self.inst.bundle_sites}
        count_at = {s: 0 for s in self.inst.bundle_sites}
        for i, o in enumerate(self.inst.objects):
            unit_at[o.site] += self.units[i]
            count_at[o.site] += 1
        return unit_at, count_at

    def _numeric_init(self) -> None:
        inst = self.inst
        unit_at, count_at = self._bundles()
        self.fact("running")
        self.value("total-cost", (), 0)
        for s in range(inst.n_sites):  # robot starts too: every fluent has a value
            self.value("mass", (self.S[s],), unit_at.get(s, 0))
            self.value("num", (self.S[s],), count_at.get(s, 0))
        for r in range(inst.n_robots):
            self.value("carried", (self.R[r],), 0)
            self.value("plen", (self.R[r],), 0)
            self.value("solocap", (self.R[r],), inst.solo_capacity_units[r])
        self.value("paircap", (), inst.pair_capacity_units)
        self.value("stepmax", (), 0)
        is_max = inst.combine is Combine.MAX
        self.value("wsum", (), 0 if is_max else 1)
        self.value("wmax", (), 1 if is_max else 0)
        self.value("dock", (), self.c(inst.costs.dock))

    def _classical_init(self, top_cap: int) -> None:
        inst, levels, L = self.inst, self.levels, self.L
        unit_at, _ = self._bundles()
        for s in inst.bundle_sites:
            self.fact("lev", self.S[s], L[self.level_of(unit_at[s])])
        self.fact("zero", L[0])
        for k in range(1, len(L)):
            self.fact("nonzero", L[k])
        for a in range(1, len(levels)):
            if levels[a] > top_cap:
                continue
            for b in range(len(L)):
                total = levels[a] + levels[b] if b < len(levels) else None
                self.fact("plus", L[a], L[b], L[self.heavy if total is None else self.level_of(total)])
        if inst.mode.allows_solo:
            for r in range(inst.n_robots):
                for k in range(1, len(levels)):
                    if levels[k] <= inst.solo_capacity_units[r]:
                        self.fact("solofits", self.R[r], L[k])
        if inst.mode.allows_pairs:
            for k in range(1, len(levels)):
                if levels[k] <= inst.pair_capacity_units:
                    self.fact("pairfits", L[k])
        self.value("dockcost", (), self.c(2 * inst.costs.dock))

    def _static_init(self) -> None:
        inst, R, S = self.inst, self.R, self.S
        if inst.mode.allows_solo:
            for r in range(inst.n_robots):
                self.fact("maysolo", R[r])
        for r, q in self.pair_units:
            docked_now = inst.initial_partner[r] == q
            if docked_now or inst.mode is not Mode.PAIR_ONLY:
                self.fact("pairunit", R[r], R[q])
            if inst.mode is Mode.BOTH:
                self.fact("maydock", R[r], R[q])
        for p, a in self.roads:
            self.fact("road", S[p], S[a])
        for a, d in self.links:
            self.fact("link", S[a], S[d])
        reach = {(r, q): inst.reach(r, q) for r, q in self.pair_units}
        for j, (a, members) in enumerate(self.skim):
            self.fact("anchor", self.M[j], S[a])
            for s, t in itertools.pairwise(members):
                self.fact("nextmember", self.M[j], S[s], S[t])
            self.fact("lastmember", self.M[j], S[members[-1]])
            for r, q in self.pair_units:
                if all(inst.dist[a][s] <= reach[(r, q)] for s in members[1:]):
                    self.fact("canskim", R[r], R[q], self.M[j])

    def _cost_functions(self) -> None:
        """Every cost function has a value for every argument (as UP's reader
        needs); unreachable pairs (no road/link) get 0, never used."""
        inst, S, c = self.inst, self.S, self.c
        dist, costs = inst.dist, inst.costs
        for p in range(inst.n_sites):
            for a in range(inst.n_sites):
                ok = math.isfinite(dist[p][a])
                self.value("dist", (S[p], S[a]), c(dist[p][a]) if ok else 0)
                self.value("splitdist", (S[p], S[a]), c(dist[p][a] + costs.split) if ok else 0)
                self.value("solocost", (S[p], S[a]), c(dist[p][a] + costs.hook) if ok else 0)
        for j, ((a, _), g) in enumerate(zip(self.skim, self.perims, strict=True)):
            for d in range(inst.n_sites):
                ok = math.isfinite(dist[a][d])
                if self.numeric:
                    self.value("unitcost", (self.M[j], S[d]), c(g + dist[a][d]) if ok else 0)
                else:
                    self.value("paircost", (self.M[j], S[d]), c(2 * (g + dist[a][d])) if ok else 0)

    def _pair_units(self) -> list[tuple[int, int]]:
        """Robot pairs ``r < q`` that can ever act as a pair unit."""
        inst = self.inst
        out: list[tuple[int, int]] = []
        if not inst.mode.allows_pairs:
            return out
        for r in range(inst.n_robots):
            for q in range(r + 1, inst.n_robots):
                if inst.initial_partner[r] == q or inst.mode is Mode.BOTH:
                    out.append((r, q))
        return out

    def _skim_sets(
        self, pairs: list[tuple[int, int]], units: tuple[int, ...], pair_cap: int
    ) -> list[tuple[int, tuple[int, ...]]]:
        """Every (anchor, members) a pair may skim: the anchor and sites within
        the largest reach of any pair, at most as many as the capacity allows."""
        inst = self.inst
        if not pairs:
            return []
        bundle = inst.bundle_sites
        positive = [u for u in units if u > 0]
        max_size = max(1, pair_cap // min(positive)) if positive else len(bundle)
        reach = max(inst.reach(r, q) for r, q in pairs)
        out: list[tuple[int, tuple[int, ...]]] = []
        for a in bundle:
            if not inst.can_skim:
                out.append((a, (a,)))
                continue
            near = [s for s in bundle if s != a and inst.dist[a][s] <= reach]
            for k in range(min(len(near), max_size - 1) + 1):
                for combo in itertools.combinations(near, k):
                    out.append((a, (a, *combo)))
                    if len(out) > MAX_SKIM_SETS:
                        raise GroundingCapError(
                            "skim sets", len(out), MAX_SKIM_SETS, "use fewer objects, or a smaller tail/skim_radius"
                        )
        return out

    def _goal(self) -> Any:
        """The goal as a UP condition, compiled by the same walker as the ground
        export (numeric comparisons with integer coefficients: the numeric
        ``mass`` fluent holds mass units)."""
        inst, em, f = self.inst, self.em, self.dom.f
        oi, si = inst.object_index, inst.site_index
        grid = mass_grid(inst)[0]

        def at(obj: str, site: str) -> Any:
            return f("in", self.O[oi[obj]], self.S[si[site]])

        def num(site: str) -> Linear:
            if self.numeric:
                return Linear(fluents=((f("num", self.S[si[site]]), Fraction(1)),))
            return Linear(atoms=tuple((at(o.id, site), Fraction(1)) for o in inst.objects))

        def mass(site: str) -> Linear:
            if self.numeric:  # the fluent holds mass units
                return Linear(fluents=((f("mass", self.S[si[site]]), Fraction(1, grid)),))
            return Linear(atoms=tuple((at(o.id, site), o.exact_mass) for o in inst.objects))

        walker = UPGoalWalker(em, at, num, mass, "numeric" if self.numeric else "classical", integral=True)
        goal = self.env.simplifier.simplify(walker.walk(inst.grounded_goal))
        if goal.is_false():
            raise GoalFalseError("PDDL export: the goal is false in every state (it simplifies to false)")
        return goal


def _problem_name(name: str) -> str:
    return "mocct-" + "".join(c if c.isalnum() or c == "-" else "-" for c in name.lower())


# --------------------------------------------------------------------- plans back


def lifted_plan_infos(task: LiftedTask, actions: list[tuple[str, list[str]]], source: str = "<plan>") -> list[ActionInfo]:
    """The meaning of each action of a lifted plan, one transfer per unit.

    Parameters
    ----------
    task
        The export the plan was made for.
    actions
        ``(action name, argument names)`` per plan line, lower case.
    source
        The plan's file name, for messages.

    Returns
    -------
    list of ActionInfo
        For :func:`~mocct_smt.pddl.plans.sequential_to_ops`.

    Raises
    ------
    PlanError
        For an action or object this export does not have, or arguments that
        do not fit (a plan for another problem).
    """
    return _LiftedPlanReader(task, source).read(actions)


#: Each action's arguments: at least this many (the numeric variant's may carry more).
_ARITY = {
    "approach": 3, "approach-left": 3, "leave": 4, "approach-docked": 4, "tow": 3, "tow-split": 4,
    "pair-begin": 5, "dock-begin": 5, "gather": 6, "pair-finish": 6, "next": 2, "finish": 0,
}


class _Action:
    """One plan line: its position, name and arguments, each argument's kind checked where it is read."""

    def __init__(self, reader: _LiftedPlanReader, i: int, name: str, args: list[str]) -> None:
        self.reader, self.i, self.name, self.args = reader, i, name, args
        self.kinds: list[tuple[str, int]] = []
        for arg in args:
            try:
                self.kinds.append(reader.task.names.element(arg))
            except KeyError:
                raise reader.fail(i, f"object '{arg}' is not") from None

    def idx(self, k: int, kind: str) -> int:
        """Argument ``k``'s index, which must name a ``kind`` (robot, site, skim set, step)."""
        got_kind, index = self.kinds[k]
        if got_kind != kind:
            raise self.fail(f"argument {k + 1} of '{self.name}' ({self.args[k]}) is a {got_kind}, not a {kind},")
        return index

    def fail(self, what: str) -> PlanError:
        return self.reader.fail(self.i, what)


class _LiftedPlanReader:
    """Reads a lifted plan's actions into :class:`ActionInfo` (see :func:`lifted_plan_infos`).

    A pair's or a dock's unit spans several actions (its begin, one
    ``gather`` per further member, its finish): ``open_units`` holds the
    begun ones by their two robots.
    """

    def __init__(self, task: LiftedTask, source: str) -> None:
        self.task, self.source = task, source
        self.inst = task.inst
        self.variant = "numeric" if task.numeric else "classical"
        self.out: list[ActionInfo] = []
        self.open_units: dict[tuple[int, int], dict[str, Any]] = {}
        self.handlers: dict[str, Callable[[_Action], None]] = {
            "approach": self._approach, "approach-left": self._approach, "leave": self._leave,
            "approach-docked": self._approach_docked, "tow": self._tow, "tow-split": self._tow,
            "pair-begin": self._begin, "dock-begin": self._begin, "gather": self._gather,
            "pair-finish": self._finish, "next": self._next, "finish": lambda a: None,
        }

    def fail(self, i: int, what: str) -> PlanError:
        return PlanError(
            f"{self.source}: action {i + 1}: {what} in the lifted {self.variant} PDDL export of this instance"
            " (a plan for another instance or variant?)"
        )

    def read(self, actions: list[tuple[str, list[str]]]) -> list[ActionInfo]:
        for i, (name, args) in enumerate(actions):
            if name not in _ARITY or (name == "finish" and not self.task.numeric):
                raise self.fail(i, f"action '{name}' is not")
            if len(args) < _ARITY[name]:
                raise self.fail(i, f"action '{name}' has {len(args)} arguments, fewer than")
            self.handlers[name](_Action(self, i, name, args))
        return self.out

    def _approach(self, a: _Action) -> None:
        r, p, at = a.idx(0, "robot"), a.idx(1, "site"), a.idx(2, "site")
        left = a.name == "approach-left"
        length = self.inst.dist[p][at] + (self.inst.costs.split if left else 0.0)
        self.out.append(ActionInfo("approachleft" if left else "approach", (r,), p, at, length=length))

    def _leave(self, a: _Action) -> None:
        r, p, at = a.idx(0, "robot"), a.idx(2, "site"), a.idx(3, "site")
        a.idx(1, "robot")
        self.out.append(ActionInfo("leave", (r,), p, at, length=self.inst.dist[p][at] + self.inst.costs.split))

    def _approach_docked(self, a: _Action) -> None:
        r, p, at = a.idx(0, "robot"), a.idx(2, "site"), a.idx(3, "site")
        a.idx(1, "robot")
        self.out.append(ActionInfo("approachpair", (r,), p, at, length=self.inst.dist[p][at]))

    def _tow(self, a: _Action) -> None:
        r = a.idx(0, "robot")
        off = 1 if a.name == "tow" else 2
        at, dst = a.idx(off, "site"), a.idx(off + 1, "site")
        kind = "solo" if a.name == "tow" else "solosplit"
        self.out.append(ActionInfo(kind, (r,), None, at, (at,), dst, self.inst.dist[at][dst] + self.inst.costs.hook))

    def _begin(self, a: _Action) -> None:
        r, q, m = a.idx(0, "robot"), a.idx(1, "robot"), a.idx(2, "skim")
        at, dst = a.idx(3, "site"), a.idx(4, "site")
        if self.task.skim_sets[m][0] != at:
            raise a.fail(f"site {a.args[3]} is not the anchor of {a.args[2]}")
        if (r, q) in self.open_units:
            raise PlanError(
                f"{self.source}: action {a.i + 1}: '{a.name}' of {a.args[0]} {a.args[1]} again before their "
                "'pair-finish' (a repeated action)"
            )
        kind = "pair" if a.name == "pair-begin" else "dock"
        self.open_units[(r, q)] = {"kind": kind, "m": m, "a": at, "d": dst, "got": [at]}

    def _gather(self, a: _Action) -> None:
        unit = self.open_units.get((a.idx(0, "robot"), a.idx(1, "robot")))
        if unit is None:
            raise a.fail(f"'gather' of {a.args[0]} {a.args[1]} without its begin is not valid")
        unit["got"].append(a.idx(4, "site"))

    def _finish(self, a: _Action) -> None:
        r, q, m = a.idx(0, "robot"), a.idx(1, "robot"), a.idx(2, "skim")
        unit = self.open_units.pop((r, q), None)
        if unit is None or unit["m"] != m:
            raise a.fail(f"'pair-finish' of {a.args[0]} {a.args[1]} without its begin is not valid")
        members = self.task.skim_sets[m][1]
        if tuple(unit["got"]) != members:
            raise a.fail(f"the gathered sites of {a.args[2]} are not its members")
        inst, at, dst = self.inst, unit["a"], unit["d"]
        g = inst.perimeter(members) if len(members) > 1 else 0.0
        length = 2 * (g + inst.dist[at][dst]) + (2 * inst.costs.dock if unit["kind"] == "dock" else 0.0)
        self.out.append(ActionInfo(unit["kind"], (r, q), None, at, tuple(sorted(members)), dst, length))

    def _next(self, a: _Action) -> None:
        k, k2 = a.idx(0, "step"), a.idx(1, "step")
        if k2 != k + 1:
            raise a.fail(f"'next {a.args[0]} {a.args[1]}' does not go to the following step, which is not valid")
        self.out.append(ActionInfo("next", (), None, -1, step=k))

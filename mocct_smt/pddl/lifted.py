"""The lifted export: the instance as a problem file for the fixed domains of
:mod:`mocct_smt.pddl.domains`, and lifted plans back to unit operations.

:func:`build_lifted` writes the problem text (objects, static facts and
functions in ``:init``, the goal) and keeps what is needed to read a plan:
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

import itertools
import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from ..errors import PlanError
from ..model import Combine, Instance, Mode
from .domains import domain_text
from .errors import GoalFalseError, GroundingCapError
from .goal import Linear, UPGoalWalker
from .names import NameMap, pddl_name
from .problem import MAX_LEVELS, MAX_SCALED_COST, ActionInfo, check_horizon

__all__ = ["LiftedTask", "MAX_SKIM_SETS", "build_lifted", "lifted_plan_infos", "mass_grid"]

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
        The PDDL texts.
    names
        PDDL object names (kinds ``robot``, ``site``, ``object``, ``level``,
        ``step``, ``skim``).
    skim_sets
        ``(anchor, members)`` of each skim-set object, members in chain order
        (the anchor first).
    scale
        Integer cost = round(length × scale).
    """

    inst: Instance
    numeric: bool
    domain: str
    problem: str
    names: NameMap
    skim_sets: list[tuple[int, tuple[int, ...]]]
    scale: int
    warnings: list[str] = field(default_factory=list)


def build_lifted(inst: Instance, *, numeric: bool = False, scale: int | None = None) -> LiftedTask:
    """The lifted problem of an instance (the domain is fixed).

    Parameters
    ----------
    inst
        The instance.
    numeric
        The numeric variant (ENHSP); also the only one that optimises
        ``combine: max``.

    Raises
    ------
    GoalFalseError
        When the goal simplifies to false (no state satisfies it).
    GroundingCapError
        Horizon, mass levels, skim sets or a goal comparison above their caps.
    """
    check_horizon(inst)
    return _LiftedBuilder(inst, numeric, scale).build()


class _LiftedBuilder:
    def __init__(self, inst: Instance, numeric: bool, scale: int | None) -> None:
        self.fixed_scale = scale
        self.inst = inst
        self.numeric = numeric
        self.names = NameMap()
        self.init: list[str] = []
        self.warnings: list[str] = []

    # ----------------------------------------------------------------- helpers
    def fact(self, *parts: str) -> None:
        self.init.append("(" + " ".join(parts) + ")")

    def value(self, fn: str, args: tuple[str, ...], v: int | str) -> None:
        inner = " ".join((fn, *args))
        self.init.append(f"(= ({inner}) {v})")

    def build(self) -> LiftedTask:
        inst = self.inst
        n = inst.n_robots
        self.R = [self.names.add("robot", i, pddl_name("r", i, r.id)) for i, r in enumerate(inst.robots)]
        self.S = [self.names.add("site", i, pddl_name("s", i, s)) for i, s in enumerate(inst.site_ids)]
        self.O = [self.names.add("object", i, pddl_name("o", i, o.id)) for i, o in enumerate(inst.objects)]
        self.K = [self.names.add("step", k, f"k{k}") for k in range(1, inst.horizon + 1)]
        goal = self._goal()  # first: a false goal or one past its cap fails before the rest
        grid, units, solo_units, pair_units = mass_grid(inst)
        self.units = units
        bundle = inst.bundle_sites
        unit_at = {s: 0 for s in bundle}
        count_at = {s: 0 for s in bundle}
        for i, o in enumerate(inst.objects):
            unit_at[o.site] += units[i]
            count_at[o.site] += 1
        solo_ok = inst.mode.allows_solo
        caps = [c for c in solo_units] if solo_ok else []
        if inst.mode.allows_pairs:
            caps.append(pair_units)
        # levels (classical): subset sums up to the largest capacity, and heavy
        levels: list[int] = []
        if not self.numeric:
            top = max(caps, default=0)
            sums = {0}
            for u in units:
                sums |= {s + u for s in sums if s + u <= top}
                if len(sums) > MAX_LEVELS:
                    raise GroundingCapError(
                        "mass levels (distinct sums of object masses up to the largest capacity)",
                        len(sums), MAX_LEVELS, "use --numeric (mass as a numeric fluent)",
                    )
            levels = sorted(sums)
            self.L = [
                self.names.add("level", k, pddl_name("l", k, str(v))) for k, v in enumerate(levels)
            ]
            heavy = len(levels)
            self.L.append(self.names.add("level", heavy, pddl_name("l", heavy, "heavy")))
            index = {v: k for k, v in enumerate(levels)}

            def level_of(u: int) -> int:
                return index.get(u, heavy)

        # skim sets (pairs)
        pair_units_list = self._pair_units()
        skim = self._skim_sets(pair_units_list, units, pair_units)
        self.M = [
            self.names.add("skim", j, f"m{j}-" + "-".join(str(s) for s in members))
            for j, (_, members) in enumerate(skim)
        ]
        # ---- costs and their scale
        dist = inst.dist
        costs = inst.costs
        positions = sorted({*(r.start for r in inst.robots), *bundle})
        roads = [(p, a) for p in positions for a in bundle if math.isfinite(dist[p][a])]
        links = [(a, d) for a in bundle for d in bundle if a != d and math.isfinite(dist[a][d])]
        perims = [inst.perimeter(members) if len(members) > 1 else 0.0 for _, members in skim]
        lengths = [dist[p][a] + costs.split for p, a in roads] + [dist[a][d] + costs.hook for a, d in links]
        lengths += [2 * (g + dist[a][d]) for (a, _), g in zip(skim, perims, strict=True) for d in bundle
                    if math.isfinite(dist[a][d])]
        lengths.append(2 * costs.dock)
        longest = max(lengths, default=1.0)
        scale = 1
        while scale < 10**6 and longest * scale * 10 <= MAX_SCALED_COST:
            scale *= 10
        if self.fixed_scale is not None:
            scale = self.fixed_scale
        self.scale = scale

        def c(x: float) -> int:
            return int(round(x * scale))

        # ---- dynamic initial state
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
        self.value("total-cost", (), 0)
        self.fact("step", self.K[0])
        for k in range(len(self.K) - 1):
            self.fact("succ", self.K[k], self.K[k + 1])
        if self.numeric:
            self.fact("running")
            for s in range(inst.n_sites):  # robot starts too: every fluent has a value
                self.value("mass", (self.S[s],), unit_at.get(s, 0))
                self.value("num", (self.S[s],), count_at.get(s, 0))
            for r in range(n):
                self.value("carried", (self.R[r],), 0)
                self.value("plen", (self.R[r],), 0)
                self.value("solocap", (self.R[r],), solo_units[r])
            self.value("paircap", (), pair_units)
            self.value("stepmax", (), 0)
            is_max = inst.combine is Combine.MAX
            self.value("wsum", (), 0 if is_max else 1)
            self.value("wmax", (), 1 if is_max else 0)
            self.value("dock", (), c(costs.dock))
        else:
            for s in bundle:
                self.fact("lev", self.S[s], self.L[level_of(unit_at[s])])
            self.fact("zero", self.L[0])
            for k in range(1, len(self.L)):
                self.fact("nonzero", self.L[k])
            top_cap = max(caps, default=0)
            for a in range(1, len(levels)):
                if levels[a] > top_cap:
                    continue
                for b in range(len(self.L)):
                    total = levels[a] + levels[b] if b < len(levels) else None
                    self.fact("plus", self.L[a], self.L[b], self.L[heavy if total is None else level_of(total)])
            if solo_ok:
                for r in range(n):
                    for k in range(1, len(levels)):
                        if levels[k] <= solo_units[r]:
                            self.fact("solofits", self.R[r], self.L[k])
            if inst.mode.allows_pairs:
                for k in range(1, len(levels)):
                    if levels[k] <= pair_units:
                        self.fact("pairfits", self.L[k])
            self.value("dockcost", (), c(2 * costs.dock))
        # ---- static structure
        if solo_ok:
            for r in range(n):
                self.fact("maysolo", self.R[r])
        for r, q in pair_units_list:
            docked_now = inst.initial_partner[r] == q
            if docked_now or inst.mode is not Mode.PAIR_ONLY:
                self.fact("pairunit", self.R[r], self.R[q])
            if inst.mode is Mode.BOTH:
                self.fact("maydock", self.R[r], self.R[q])
        for p, a in roads:
            self.fact("road", self.S[p], self.S[a])
        for a, d in links:
            self.fact("link", self.S[a], self.S[d])
        reach = {(r, q): inst.reach(r, q) for r, q in pair_units_list}
        for j, (a, members) in enumerate(skim):
            self.fact("anchor", self.M[j], self.S[a])
            for s, t in itertools.pairwise(members):
                self.fact("nextmember", self.M[j], self.S[s], self.S[t])
            self.fact("lastmember", self.M[j], self.S[members[-1]])
            for r, q in pair_units_list:
                if all(dist[a][s] <= reach[(r, q)] for s in members[1:]):
                    self.fact("canskim", self.R[r], self.R[q], self.M[j])
        # every cost function has a value for every argument (UP's reader needs
        # them all); unreachable pairs (no road/link) get 0, never used
        for p in range(inst.n_sites):
            for a in range(inst.n_sites):
                ok = math.isfinite(dist[p][a])
                self.value("dist", (self.S[p], self.S[a]), c(dist[p][a]) if ok else 0)
                self.value("splitdist", (self.S[p], self.S[a]), c(dist[p][a] + costs.split) if ok else 0)
                self.value("solocost", (self.S[p], self.S[a]), c(dist[p][a] + costs.hook) if ok else 0)
        for j, ((a, _), g) in enumerate(zip(skim, perims, strict=True)):
            for d in range(inst.n_sites):
                ok = math.isfinite(dist[a][d])
                if self.numeric:
                    self.value("unitcost", (self.M[j], self.S[d]), c(g + dist[a][d]) if ok else 0)
                else:
                    self.value("paircost", (self.M[j], self.S[d]), c(2 * (g + dist[a][d])) if ok else 0)
        if inst.combine is Combine.MAX and not self.numeric:
            self.warnings.append(
                f"{inst.name}: combine is max, but sequential PDDL optimises the sum of the path lengths "
                "(combine: sum) in the classical variant; plans are valid but not max-optimal "
                "(the --numeric variant optimises max)"
            )
        problem = self._problem_text(goal)
        return LiftedTask(inst, self.numeric, domain_text(self.numeric), problem, self.names, skim, scale,
                          self.warnings)

    # ----------------------------------------------------------------- parts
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

    def _goal(self) -> str:
        """The goal as PDDL text, compiled by the same walker as the ground
        export, over a text expression manager (no unified-planning needed)."""
        inst = self.inst
        em = _TextEM()
        oi, si = inst.object_index, inst.site_index
        grid = mass_grid(inst)[0]

        def at(obj: str, site: str) -> Any:
            return _T(f"(in {self.O[oi[obj]]} {self.S[si[site]]})")

        def num(site: str) -> Linear:
            if self.numeric:
                return Linear(fluents=((_T(f"(num {self.S[si[site]]})"), Fraction(1)),))
            return Linear(atoms=tuple((at(o.id, site), Fraction(1)) for o in inst.objects))

        def mass(site: str) -> Linear:
            if self.numeric:  # the fluent holds mass units
                return Linear(fluents=((_T(f"(mass {self.S[si[site]]})"), Fraction(1, grid)),))
            return Linear(atoms=tuple((at(o.id, site), o.exact_mass) for o in inst.objects))

        grounded = inst.grounded_goal
        walker = UPGoalWalker(em, at, num, mass, "numeric" if self.numeric else "classical")
        goal = walker.walk(grounded)
        if goal.value is False:
            raise GoalFalseError("PDDL export: the goal is false in every state (it simplifies to false)")
        return goal.text

    def _problem_text(self, goal: str) -> str:
        inst = self.inst
        typed = [
            (self.R, "robot"), (self.S, "site"), (self.O, "item"),
            ([] if self.numeric else self.L, "level"), (self.K, "stepno"), (self.M, "skimset"),
        ]
        objects = "\n".join(f"    {' '.join(names)} - {t}" for names, t in typed if names)
        init = "\n".join("    " + f for f in self.init)
        domain = "mocct-numeric" if self.numeric else "mocct"
        flags = ["(idle)"] + (["(not (running))"] if self.numeric else [])
        return (
            f"; {inst.name}: mode {inst.mode.value}, combine {inst.combine.value}, horizon {inst.horizon}; "
            f"costs are path lengths x {self.scale}\n"
            f"(define (problem {_problem_name(inst.name)})\n"
            f"  (:domain {domain})\n"
            f"  (:objects\n{objects})\n"
            f"  (:init\n{init})\n"
            f"  (:goal (and {' '.join(flags)} {goal}))\n"
            f"  (:metric minimize (total-cost)))\n"
        )


def _problem_name(name: str) -> str:
    return "mocct-" + "".join(c if c.isalnum() or c == "-" else "-" for c in name.lower())


@dataclass(frozen=True)
class _T:
    """A PDDL expression as text; ``value`` is its truth when constant."""

    text: str
    value: bool | None = None


_TRUE = _T("(and)", True)
_FALSE = _T("(or)", False)


def _num(x: Any) -> str:
    f = Fraction(x)
    if f.denominator == 1:
        return str(f.numerator)
    return f"(/ {f.numerator} {f.denominator})"


class _TextEM:
    """The part of UP's expression manager that the goal walker calls, writing
    PDDL text and folding the constants ``true``/``false`` away (so a goal
    that simplifies to false is recognised as such)."""

    def TRUE(self) -> _T:  # noqa: N802 - UP's names
        return _TRUE

    def FALSE(self) -> _T:  # noqa: N802
        return _FALSE

    def Not(self, x: _T) -> _T:  # noqa: N802
        if x.value is not None:
            return _FALSE if x.value else _TRUE
        if x.text.startswith("(not "):
            return _T(x.text[5:-1])
        return _T(f"(not {x.text})")

    def And(self, *xs: _T) -> _T:  # noqa: N802
        return self._junction("and", False, xs)

    def Or(self, *xs: _T) -> _T:  # noqa: N802
        return self._junction("or", True, xs)

    @staticmethod
    def _junction(op: str, absorbing: bool, xs: tuple[_T, ...]) -> _T:
        """``(op x…)`` folding constants: ``absorbing`` (false for ``and``, true
        for ``or``) decides it, the other constant and repeats drop out."""
        keep: list[_T] = []
        for x in xs:
            if x.value is absorbing:
                return _TRUE if absorbing else _FALSE
            if x.value is None and x not in keep:
                keep.append(x)
        if not keep:
            return _FALSE if absorbing else _TRUE
        return keep[0] if len(keep) == 1 else _T(f"({op} " + " ".join(x.text for x in keep) + ")")

    def Implies(self, a: _T, b: _T) -> _T:  # noqa: N802
        return self.Or(self.Not(a), b)

    def Real(self, f: Fraction) -> _T:  # noqa: N802
        return _T(_num(f))

    def Plus(self, *xs: _T) -> _T:  # noqa: N802
        return xs[0] if len(xs) == 1 else _T("(+ " + " ".join(x.text for x in xs) + ")")

    def Times(self, a: _T, b: _T) -> _T:  # noqa: N802
        return b if a.text == "1" else _T(f"(* {a.text} {b.text})")

    def _cmp(self, op: str, a: _T, b: _T) -> _T:
        return _T(f"({op} {a.text} {b.text})")

    def Equals(self, a: _T, b: _T) -> _T:  # noqa: N802
        return self._cmp("=", a, b)

    def LT(self, a: _T, b: _T) -> _T:  # noqa: N802
        return self._cmp("<", a, b)

    def LE(self, a: _T, b: _T) -> _T:  # noqa: N802
        return self._cmp("<=", a, b)

    def GT(self, a: _T, b: _T) -> _T:  # noqa: N802
        return self._cmp(">", a, b)

    def GE(self, a: _T, b: _T) -> _T:  # noqa: N802
        return self._cmp(">=", a, b)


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
    inst = task.inst
    d = inst.dist
    costs = inst.costs
    names = task.names
    out: list[ActionInfo] = []
    open_units: dict[tuple[int, int], dict[str, Any]] = {}
    variant = "numeric" if task.numeric else "classical"

    def fail(i: int, what: str) -> PlanError:
        return PlanError(
            f"{source}: action {i + 1}: {what} in the lifted {variant} PDDL export of this instance"
            " (a plan for another instance or variant?)"
        )

    arity = {
        "approach": 3, "approach-left": 3, "leave": 4, "approach-docked": 4, "tow": 3, "tow-split": 4,
        "pair-begin": 5, "dock-begin": 5, "gather": 6, "pair-finish": 6, "next": 2, "finish": 0,
    }
    for i, (name, args) in enumerate(actions):
        if name not in arity or (name == "finish" and not task.numeric):
            raise fail(i, f"action '{name}' is not")
        if len(args) < arity[name]:
            raise fail(i, f"action '{name}' has {len(args)} arguments, fewer than")
        kinds = []
        for arg in args:
            try:
                kinds.append(names.element(arg))
            except KeyError:
                raise fail(i, f"object '{arg}' is not") from None

        def idx(
            k: int, kind: str, kinds: list[tuple[str, int]] = kinds, i: int = i, name: str = name,
            args: list[str] = args,
        ) -> int:
            got_kind, index = kinds[k]
            if got_kind != kind:
                raise fail(i, f"argument {k + 1} of '{name}' ({args[k]}) is a {got_kind}, not a {kind},")
            return index

        if name in ("approach", "approach-left"):
            r, p, a = idx(0, "robot"), idx(1, "site"), idx(2, "site")
            left = name == "approach-left"
            out.append(ActionInfo("approachleft" if left else "approach", (r,), p, a,
                                  length=d[p][a] + (costs.split if left else 0.0)))
        elif name == "leave":
            r, p, a = idx(0, "robot"), idx(2, "site"), idx(3, "site")
            idx(1, "robot")
            out.append(ActionInfo("leave", (r,), p, a, length=d[p][a] + costs.split))
        elif name == "approach-docked":
            r, p, a = idx(0, "robot"), idx(2, "site"), idx(3, "site")
            idx(1, "robot")
            out.append(ActionInfo("approachpair", (r,), p, a, length=d[p][a]))
        elif name in ("tow", "tow-split"):
            r = idx(0, "robot")
            off = 1 if name == "tow" else 2
            a, dst = idx(off, "site"), idx(off + 1, "site")
            kind = "solo" if name == "tow" else "solosplit"
            out.append(ActionInfo(kind, (r,), None, a, (a,), dst, d[a][dst] + costs.hook))
        elif name in ("pair-begin", "dock-begin"):
            r, q, m = idx(0, "robot"), idx(1, "robot"), idx(2, "skim")
            a, dst = idx(3, "site"), idx(4, "site")
            if task.skim_sets[m][0] != a:
                raise fail(i, f"site {args[3]} is not the anchor of {args[2]}")
            if (r, q) in open_units:
                raise PlanError(
                    f"{source}: action {i + 1}: '{name}' of {args[0]} {args[1]} again before their "
                    "'pair-finish' (a repeated action)"
                )
            open_units[(r, q)] = {"kind": "pair" if name == "pair-begin" else "dock", "m": m,
                                  "a": a, "d": dst, "got": [a]}
        elif name == "gather":
            r, q = idx(0, "robot"), idx(1, "robot")
            unit = open_units.get((r, q))
            if unit is None:
                raise fail(i, f"'gather' of {args[0]} {args[1]} without its begin is not valid")
            unit["got"].append(idx(4, "site"))
        elif name == "pair-finish":
            r, q, m = idx(0, "robot"), idx(1, "robot"), idx(2, "skim")
            unit = open_units.pop((r, q), None)
            if unit is None or unit["m"] != m:
                raise fail(i, f"'pair-finish' of {args[0]} {args[1]} without its begin is not valid")
            members = task.skim_sets[m][1]
            if tuple(unit["got"]) != members:
                raise fail(i, f"the gathered sites of {args[2]} are not its members")
            a, dst = unit["a"], unit["d"]
            g = inst.perimeter(members) if len(members) > 1 else 0.0
            length = 2 * (g + d[a][dst]) + (2 * costs.dock if unit["kind"] == "dock" else 0.0)
            out.append(ActionInfo(unit["kind"], (r, q), None, a, tuple(sorted(members)), dst, length))
        elif name == "next":
            k, k2 = idx(0, "step"), idx(1, "step")
            if k2 != k + 1:
                raise fail(i, f"'next {args[0]} {args[1]}' does not go to the following step, which is not valid")
            out.append(ActionInfo("next", (), None, -1, step=k))
    return out

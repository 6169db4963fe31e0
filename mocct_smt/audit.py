"""The bound audit: random instances over the whole goal grammar and every shape, and the checks of every bound.

:func:`fuzz_case` makes the ``i``-th instance: a goal drawn from the goal
language (``|`` of goal sites and of object sites, ``!at``, ``num``,
``count`` and ``mass`` compared with ``==``, ``>=``, ``<=``, ..., tags,
``exists``, nested ``&``/``|``/``->``), crossed with the shapes the bounds'
premises are about (road matrices with and without coordinates, asymmetric
matrices, pairs that skim, objects heavier than C1, C2 much larger than
C1, tail lengths, docked starts, robots away from the goals, horizons
shorter than the number of objects).

:func:`check_bounds` solves the instance with ``exact`` and checks every
bound of :data:`mocct_smt.bounds.CATALOG` at every state of the optimal
plan against the cost still to pay (a suffix of an optimal plan is optimal
from its state within the steps left, since step costs add up);
:func:`check_engines` checks every engine's ``optimal``, its lower bound and
its plan's cost against ``exact``'s optimum. Both return the violations
found (an empty list: none). :func:`premise_dropped` is the mutation: a
bound's module states its premises without one of them.
``tests/bounds/test_premise_fuzz.py`` runs a fast subset and the mutation
test; ``bench/premise_fuzz.py`` a larger run, with its counts.
"""

from __future__ import annotations

import dataclasses
import importlib
import math
import random
from collections import Counter
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

from .api import solve
from .bounds import CATALOG, obtain
from .bounds.requirements import euclidean
from .engines.base import EngineOptions
from .engines.exact import run as run_exact
from .generate import fuzz_data
from .model import Instance, Mode
from .plan import Status
from .steps import State, apply_step, initial_state, is_goal, step_cost, successors

__all__ = [
    "ENGINES",
    "Report",
    "check_bounds",
    "check_engines",
    "checked_bound",
    "fuzz_case",
    "fuzz_data_case",
    "instance_from_state",
    "premise_dropped",
    "shapes",
]

TOL = 1e-6
CMPS = ("==", ">=", "<=", "!=", "<", ">")
#: engines whose claims are checked against exact's optimum (exact is the reference)
ENGINES = ("auto", "astar", "smt", "lns", "ons", "basic")


# ------------------------------------------------------------------ the goals


@dataclass
class _Goals:
    """Draws goal formulas over an instance's objects, goal sites and tags; notes the forms it used."""

    rng: random.Random
    objects: list[str]
    goals: list[str]
    tags: list[str]
    forms: set[str] = field(default_factory=set)
    depth: int = 0

    def site(self) -> str:
        if self.rng.random() < 0.3:
            self.forms.add("object-site")
            return self.rng.choice(self.objects)
        return self.rng.choice(self.goals)

    def cmp(self) -> str:
        op = self.rng.choice(CMPS)
        self.forms.add(f"cmp{op}")
        return op

    def number(self) -> str:
        kind = self.rng.choice(["num", "num", "mass", "count"])
        self.forms.add(kind)
        k = self.rng.randrange(0, len(self.objects) + 1)
        if kind == "count":
            self.depth += 1
            v = f"c{self.depth}"
            inner = self.formula(1, v)
            return f"count({v}. {inner}) {self.cmp()} {k}"
        return f"{kind}({self.site()}) {self.cmp()} {k}"

    def atom(self, var: str | None) -> str:
        obj = var if var is not None and self.rng.random() < 0.8 else self.rng.choice(self.objects)
        roll = self.rng.random()
        if roll < 0.45:
            return self.at(obj)
        if roll < 0.65 and var is not None:
            self.forms.add("tag")
            return f"{self.rng.choice(self.tags)}({var})"
        if roll < 0.75:
            self.forms.add("not-at")
            return f"!at({obj}, {self.site()})"
        return self.number()

    def at(self, obj: str) -> str:
        if self.rng.random() < 0.4:
            a, b = self.site(), self.site()
            self.forms.add("or-sites")
            return f"(at({obj}, {a}) | at({obj}, {b}))"
        return f"at({obj}, {self.site()})"

    def formula(self, depth: int, var: str | None) -> str:
        if depth <= 0:
            return self.atom(var)
        roll = self.rng.random()
        if roll < 0.25:
            return self.atom(var)
        if roll < 0.45:
            self.forms.add("and")
            return f"({self.formula(depth - 1, var)} & {self.formula(depth - 1, var)})"
        if roll < 0.6:
            self.forms.add("or")
            return f"({self.formula(depth - 1, var)} | {self.formula(depth - 1, var)})"
        if roll < 0.7:
            self.forms.add("implies")
            return f"({self.formula(depth - 1, var)} -> {self.formula(depth - 1, var)})"
        if roll < 0.8:
            self.forms.add("not")
            return f"!({self.formula(depth - 1, var)})"
        if roll < 0.9 or var is not None:
            self.forms.add("forall")
            v = self.fresh()
            return f"(forall {v}. {self.guard(v)} -> {self.formula(depth - 1, v)})"
        self.forms.add("exists")
        v = self.fresh()
        return f"(exists {v}. {self.formula(depth - 1, v)})"

    def fresh(self) -> str:
        self.depth += 1
        return f"v{self.depth}"

    def guard(self, var: str) -> str:
        if self.rng.random() < 0.5:
            self.forms.add("tag")
            return f"{self.rng.choice(self.tags)}({var})"
        return "true"

    def top(self) -> str:
        """A goal: often an ending-site rule for every object (the bounds' main case), else any formula."""
        roll = self.rng.random()
        if roll < 0.45:
            self.forms.add("forall")
            rule = self.at("o")
            extra = f" & {self.formula(1, None)}" if self.rng.random() < 0.4 else ""
            if extra:
                self.forms.add("and")
            return f"(forall o. {self.guard('o')} -> {rule}){extra}"
        if roll < 0.6:
            self.forms.add("and")
            return f"{self.number()} & (forall o. {self.guard('o')} -> {self.at('o')})"
        return self.formula(self.rng.choice([1, 2, 2, 3]), None)


# ------------------------------------------------------------------ the shapes


def _make_heavy(data: dict[str, Any], rng: random.Random) -> None:
    """Some objects heavier than every robot's solo capacity (only a pair may tow them)."""
    solo = max([data["capacity"]["solo"]] + [r.get("solo_capacity", 0) for r in data["robots"]])
    pair = data["capacity"]["pair"]
    for o in rng.sample(data["objects"], k=max(1, len(data["objects"]) // 2)):
        o["mass"] = min(pair, solo + rng.choice([0.5, 1])) if pair > solo else solo + 0.5


def _make_c2_large(data: dict[str, Any], rng: random.Random) -> None:
    """C2 much larger than C1: a pair may tow four objects or more."""
    data["capacity"] = {"solo": data["capacity"]["solo"], "pair": rng.choice([4, 5, 8])}
    for o in data["objects"]:
        o["mass"] = rng.choice([1, 1, 0.5])


def _make_asymmetric(data: dict[str, Any], rng: random.Random) -> None:
    """Roads costlier one way than the other (a matrix that is not symmetric)."""
    matrix = data["distances"]["matrix"]
    for a, row in enumerate(matrix):
        for b in range(a + 1, len(row)):
            if row[b] is not None and rng.random() < 0.6:
                row[b] = round(row[b] * rng.uniform(1.2, 2.5), 1)


def _drop_objects(data: dict[str, Any], keep: int) -> None:
    """Only the first ``keep`` objects (robots on a dropped object's site start on the first goal)."""
    gone = {o["id"] for o in data["objects"][keep:]}
    data["objects"] = data["objects"][:keep]
    for r in data["robots"]:
        if isinstance(r["at"], str) and r["at"] in gone:
            r["at"] = data["goals"][0]["id"]
    if "distances" in data:
        sites, matrix = data["distances"]["sites"], data["distances"]["matrix"]
        idx = [k for k, s in enumerate(sites) if s not in gone]
        data["distances"] = {"sites": [sites[k] for k in idx], "matrix": [[matrix[a][b] for b in idx] for a in idx]}
    if "pairs" in data:  # docked robots share their start
        a, b = data["pairs"][0]
        ra = next(r for r in data["robots"] if r["id"] == a)
        next(r for r in data["robots"] if r["id"] == b)["at"] = ra["at"]
    if isinstance(data.get("horizon"), int):
        data["horizon"] = min(data["horizon"], keep)


def fuzz_data_case(i: int, max_objects: int = 5) -> tuple[dict[str, Any], set[str]]:
    """The ``i``-th fuzz instance as a mapping (at most ``max_objects`` objects), and the goal forms its goal uses."""
    rng = random.Random(7_300_000 + i)
    data = fuzz_data(i, roads=i % 3 == 2)
    if len(data["objects"]) > max_objects:
        _drop_objects(data, max_objects)
    if "distances" in data and rng.random() < 0.5:
        _make_asymmetric(data, rng)
    roll = rng.random()
    if roll < 0.25:
        _make_heavy(data, rng)
    elif roll < 0.45:
        _make_c2_large(data, rng)
    goals = _Goals(rng, [o["id"] for o in data["objects"]], [g["id"] for g in data["goals"]], ["pink", "yellow"])
    data["goal"] = goals.top()
    data["tags"] = ["pink", "yellow"]
    return data, goals.forms


def fuzz_case(i: int, max_objects: int = 5) -> tuple[Instance, set[str]]:
    """The ``i``-th fuzz instance (at most ``max_objects`` objects) and the goal forms its goal uses."""
    data, forms = fuzz_data_case(i, max_objects)
    return Instance.from_dict(data, source=f"<premise fuzz {i}>"), forms


def shapes(inst: Instance) -> set[str]:
    """The shapes an instance has (for the counts)."""
    out = {f"mode={inst.mode.value}", f"combine={inst.combine.value}", f"robots={inst.n_robots}"}
    if inst.coords is None or not euclidean(inst):
        out.add("roads+coords" if inst.coords is not None else "roads")
        d = inst.dist
        if any(not math.isclose(d[a][b], d[b][a]) for a in range(len(d)) for b in range(a)):
            out.add("asymmetric")
    if inst.mode.allows_pairs and inst.n_robots >= 2 and inst.can_skim:
        out.add("pairs-skim")
    if max(inst.mass_units) > max(inst.solo_capacity_units):
        out.add("heavy>C1")
    if inst.pair_capacity_units >= 4 * min(inst.mass_units):
        out.add("C2>>C1")
    if len({r.tail_length for r in inst.robots}) > 1:
        out.add("tails")
    if any(p != r for r, p in enumerate(inst.initial_partner)) and inst.mode is not Mode.PAIR_ONLY:
        out.add("docked")
    if any(r.start not in inst.goal_sites for r in inst.robots):
        out.add("robots-away")
    if inst.horizon < inst.n_objects:
        out.add("short-horizon")
    return out


# ------------------------------------------------------------------ the checks


def instance_from_state(inst: Instance, s: State, steps_left: int) -> Instance:
    """The instance whose initial state is ``s``, with ``steps_left`` steps."""
    objects = tuple(dataclasses.replace(o, site=x) for o, x in zip(inst.objects, s.obj_site, strict=True))
    robots = tuple(dataclasses.replace(r, start=p) for r, p in zip(inst.robots, s.robot_pos, strict=True))
    return inst.replace(
        objects=objects, robots=robots, initial_partner=s.partner, horizon=steps_left, horizon_auto=False
    )


@dataclass
class Report:
    """What one instance's checks found."""

    status: Status | None = None
    optimum: float | None = None
    checked: Counter[str] = field(default_factory=Counter)
    violations: list[str] = field(default_factory=list)

    def check(self, name: str, ok: bool, what: str) -> None:
        """Count one check of ``name``; note ``what`` when it fails (``ok`` false)."""
        self.checked[name] += 1
        if not ok:
            self.violations.append(f"{name}: {what}")


def _plan_states(inst: Instance, steps: tuple[Any, ...]) -> tuple[list[State], list[float]]:
    """The states of a plan and the cost still to pay at each."""
    states, costs = [initial_state(inst)], []
    for step in steps:
        costs.append(step_cost(inst, states[-1], step))
        states.append(apply_step(states[-1], step))
    rest = [sum(costs[k:]) for k in range(len(states))]
    return states, rest


def check_bounds(inst: Instance, only: set[str] | None = None, max_expanded: int = 100_000) -> Report:
    """Every catalog bound (or those of ``only``) at every state of exact's optimal plan, against the cost left.

    ``exact`` gets ``max_expanded`` expansions (a count, not a time, so the
    same instances are checked on a loaded machine); beyond them the
    instance is not checked (``status`` is then ``unknown``).
    """
    rep = Report()
    result = run_exact(inst, EngineOptions(max_expanded=max_expanded))
    rep.optimum = result.cost
    rep.status = result.status
    if result.status is not Status.OPTIMAL or result.steps is None:
        return rep
    states, rest = _plan_states(inst, result.steps)
    names = [n for n in CATALOG if (only is None or n in only) and CATALOG[n].builder is not None]
    for name in names:
        _check_one(inst, name, states, rest, rep)
    return rep


def _check_one(inst: Instance, name: str, states: list[State], rest: list[float], rep: Report) -> None:
    kind = CATALOG[name].kind
    if kind in ("root", "routing"):
        _check_at_roots(inst, name, states, rest, rep)
        return
    built = _built(inst, name)
    if built is None:
        return
    for k, (s, cost) in enumerate(zip(states, rest, strict=True)):
        left = inst.horizon - k
        if kind == "steps":
            need, have = built(s), len(states) - 1 - k
            rep.check(name, need <= have, f"needs {need} > {have} steps at step {k}")
        elif kind == "last-step":
            _check_last_step(inst, built, s, rep)
        else:
            v = built(s) if kind == "state" else built(s, left) if kind == "lookahead" else built.value(s, left)
            rep.check(name, v <= cost + TOL, f"{v} > {cost} at step {k}")


def _built(inst: Instance, name: str) -> Any:
    """The bound ``name`` of ``inst`` (the lookahead and the prices over the astar heuristic and the step bound)."""
    kind = CATALOG[name].kind
    if kind in ("lookahead", "prices"):
        h, need = obtain(inst, "astar"), obtain(inst, "steps")
        key = "steps_needed"
        return obtain(inst, name, h=h, **{key: need})
    return obtain(inst, name)


def _check_last_step(inst: Instance, last: Any, s: State, rep: Report) -> None:
    """Every step out of ``s`` that reaches the goal costs at least the last-step bound with every robot undecided."""
    v = last(s, (1 << inst.n_robots) - 1, 0)
    for nxt, (cost, _) in successors(inst, s).items():
        if is_goal(inst, nxt):
            rep.check("last_step", v <= cost + TOL, f"{v} > {cost} (a last step)")


def _check_at_roots(inst: Instance, name: str, states: list[State], rest: list[float], rep: Report) -> None:
    """A bound of a whole instance, at the start and from every state of the plan (as the instance that starts there)."""
    for k, (s, cost) in enumerate(zip(states[:-1], rest, strict=False)):
        sub = inst if k == 0 else instance_from_state(inst, s, inst.horizon - k)
        got = obtain(sub, name)
        if got is None:
            continue
        rep.check(name, got.value <= cost + TOL, f"{got} > {cost} at step {k}")


def check_engines(inst: Instance, optimum: float | None, status: Status, engines: tuple[str, ...] = ENGINES,
                  time_limit: float = 20.0) -> Report:
    """Every engine's claims against exact's answer (``optimum`` with ``status``)."""
    rep = Report(status=status)
    for eng in engines:
        r = solve(inst, eng, time_limit=time_limit)
        _check_claims(eng, r, optimum, status, rep)
    return rep


def _check_claims(eng: str, r: Any, optimum: float | None, status: Status, rep: Report) -> None:
    if status is Status.INFEASIBLE:
        rep.check(f"{eng}-status", r.status in (Status.INFEASIBLE, Status.UNKNOWN), f"{r.status} on infeasible")
        return
    assert optimum is not None
    if r.status is Status.INFEASIBLE:
        rep.check(f"{eng}-status", False, f"infeasible, optimum {optimum}")
    if r.status is Status.OPTIMAL:
        rep.check(f"{eng}-optimal", math.isclose(r.cost, optimum, rel_tol=TOL, abs_tol=TOL),
                  f"optimal {r.cost} against {optimum}")
    if r.cost is not None:
        rep.check(f"{eng}-cost", r.cost >= optimum - TOL, f"plan {r.cost} below optimum {optimum}")
    if r.lower_bound is not None:
        rep.check(f"{eng}-bound", r.lower_bound <= optimum + TOL, f"lower bound {r.lower_bound} > {optimum}")


# ------------------------------------------------------------------ mutations


@contextmanager
def premise_dropped(bound: str, premise: str) -> Iterator[None]:
    """Within the block, bound ``bound``'s module states its premises without ``premise`` (the mutation)."""
    module = importlib.import_module(f"mocct_smt.bounds.{CATALOG[bound].module}")
    stated = module.PREMISES[bound]
    module.PREMISES[bound] = tuple(p for p in stated if p.name != premise)
    try:
        yield
    finally:
        module.PREMISES[bound] = stated


def checked_bound(bound: str) -> str:
    """The catalog entry whose values show ``bound`` (a term without a builder shows in the bound it is a term of)."""
    return "steps" if bound == "steps_separation" else bound

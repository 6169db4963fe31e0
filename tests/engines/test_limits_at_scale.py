"""The loops that ran past ``--time-limit`` at 75–1 000 customers ask the deadline, on a fake clock.

Each test replaces the deadlines' clock (:data:`mocct_smt.deadline.clock`)
and moves it past the limit at one chosen moment — inside one expansion,
inside the routing bound — so that what is tested is that the loop asks,
not how fast the machine is. The real times, before and after, are
``bench/time_limits.py``'s (``bench/results/time_limits_scale.md``).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from types import SimpleNamespace
from typing import Any, cast

import numpy as np
import pytest
import z3

from mocct_smt import Status, load_instance, solve, validate_steps
from mocct_smt.deadline import Deadline, active, check
from mocct_smt.encode import Encoding, Z3Terms
from mocct_smt.engines import decompose as decompose_module
from mocct_smt.engines import search as search_module
from mocct_smt.engines.base import EngineOptions
from mocct_smt.engines.search import best_first
from mocct_smt.errors import DeadlineReached
from mocct_smt.model import Instance
from mocct_smt.routing.view import routing_view
from mocct_smt.stats import AutoStats
from mocct_smt.steps import initial_state
from tests.fake_clock import JumpClock

from ..conftest import DOMAINS
from ._random import routing_instance

CVRP = DOMAINS / "routing" / "cvrp"


def test_the_symmetry_breaking_asks_the_deadline(clock: JumpClock) -> None:
    """Tests that the first step's symmetry breaking (a rank over every solo action of each pair of interchangeable
    robots: seconds at 75 customers, where a 10 s limit once ran 20 s) stops at a deadline already past."""
    inst = load_instance(CVRP / "E-n13-k4.yaml")
    terms = Z3Terms(z3.Context())
    enc = Encoding(inst, terms, symmetry=True)
    assert enc.symmetric, "E-n13-k4's robots (all at the depot, one capacity) are interchangeable"
    acts = {i: terms.bool_var(f"a{i}") for i in range(len(enc.actions))}
    assert len(acts) > 64  # more than one tick between two checks
    with active(Deadline(clock.t + 1.0)):
        clock.jump()
        with pytest.raises(DeadlineReached):
            enc._break_symmetry(acts)


def test_a_joint_expansion_asks_the_deadline_between_its_successors(clock: JumpClock) -> None:
    """Tests that one expansion of the joint search stops inside its list of successors at the deadline (75
    customers give tens of thousands of successors; asked only between expansions, a 10 s limit ran 13 s)."""
    inst = routing_instance(6, 1)
    s0 = initial_state(inst)
    real = list(search_module.full_successors(inst)(s0))
    many = real * (5000 // len(real) + 1)

    def succ(state: Any) -> Iterator[Any]:
        clock.jump()  # the limit passes while this state's successors are made
        yield from many

    res = best_first(inst, succ, lambda s: 0.0, engine="test", proves_optimality=False,
                     limits=EngineOptions(Deadline.after(5.0)))
    assert res.stats["stopped"] == "time limit"
    assert res.stats["generated"] < len(many), "the expansion pushed every successor past the deadline"


@pytest.mark.parametrize("dive", [False, True])
def test_a_decomposed_expansion_asks_the_deadline_between_its_children(
    clock: JumpClock, monkeypatch: pytest.MonkeyPatch, dive: bool
) -> None:
    """Tests that one decision of the decomposed search (exact, astar), and of its first dive, stops among its
    children at the deadline:
    at most one check interval (16 children) is taken after it. On M-n151-k12 one decision has a million children,
    and a 10 s limit ran 23 s."""
    inst = load_instance(DOMAINS / "paper" / "f3.yaml")
    original = decompose_module.StepDecomposition.children
    after: list[int] = []  # per call: the children taken after the jump
    available: list[int] = []

    def children(self: Any, part: Any, max_unit_cost: float = math.inf) -> Iterator[Any]:
        kids = list(original(self, part, max_unit_cost))
        available.append(len(kids))
        after.append(0)
        k = len(after) - 1
        for i, c in enumerate(kids):
            if i == 300:
                clock.jump()
            if i >= 300:
                after[k] += 1
            yield c

    if not dive:  # no dive first: the search's own expansion meets the jump (else the dive's does)
        monkeypatch.setattr(search_module, "_DIVE_BUDGET", 0)
    monkeypatch.setattr(decompose_module.StepDecomposition, "children", children)
    res = solve(inst, "exact", time_limit=5.0)
    assert res.stats["stopped"] == "time limit"
    assert max(available) > 600, "F3's root decision has thousands of children"
    assert max(after) <= 16 + 2, after  # one check interval of the loop (search._CHILD_CHECK)


def _pure_routing() -> Instance:
    inst = routing_instance(12, 2)
    view = routing_view(inst)
    assert view is not None and view.pure and view.n > 8  # where auto and lns build the routing bound
    return inst


@pytest.mark.parametrize("engine", ["auto", "lns"])
def test_the_limit_inside_the_routing_bound_keeps_the_first_plan(
    clock: JumpClock, monkeypatch: pytest.MonkeyPatch, engine: str
) -> None:
    """Tests that when the time limit comes inside the routing lower bound (its cut loop, or the first import of its
    LP solver: a second on a loaded machine), auto and lns return their first plan, valid, stopped at the time
    limit — not ``unknown`` without a plan, as auto did at 75–200 customers."""
    inst = _pure_routing()
    from mocct_smt.bounds import catalog

    real = catalog.obtain

    def obtain(inst: Instance, name: str, **kwargs: Any) -> Any:
        if name == "routing":
            clock.jump()
            check()  # what the bound's loop does at its next check
        return real(inst, name, **kwargs)

    module = "mocct_smt.engines.auto" if engine == "auto" else "mocct_smt.engines.lns"
    monkeypatch.setattr(f"{module}.obtain", obtain)
    extra = {"cores": 1} if engine == "auto" else {}
    res = solve(inst, engine, time_limit=2.0, **extra)
    assert res.status is Status.FEASIBLE and res.steps is not None, (res.status, res.stats)
    assert res.stats["stopped"] == "time limit"
    validate_steps(inst, res.steps)


def test_lns_starts_no_routing_bound_when_its_start_took_the_time(
    clock: JumpClock, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Tests that lns does not start the routing bound (a share of the limit, counted from its own start) when the
    start plan has used the time up: the bound would run past the limit."""
    from mocct_smt.engines import lns

    def obtain(*args: Any, **kwargs: Any) -> Any:
        raise AssertionError("the routing bound was started with no time left")

    monkeypatch.setattr(lns, "obtain", obtain)
    assert lns._routing_bound(_pure_routing(), 10.0, Deadline(clock.t - 1.0)) is None


def test_pyvrp_gets_the_matrix_add_edge_would_give() -> None:
    """Tests that the distance matrix handed to PyVRP in one piece is the one ``add_edge`` for every pair with a path
    built (a million calls at 1 000 customers): scaled, rounded, PyVRP's missing value where there is no path, 0 on
    the diagonal, the sites in the model's order, a location made twice for one site left unconnected."""
    from pyvrp import Model

    from mocct_smt.routing.solver import _matrices

    dist = [list(map(float, row)) for row in routing_instance(7, 1).dist]
    dist[2][5] = math.inf  # no path
    dist[3][1] = 2.5  # rounds to even, as round() does
    inst = cast(Instance, SimpleNamespace(dist=dist))
    sites = [0, 3, 1, 2, 5, 4, 1]
    scale = 1.0
    by_edges, by_matrix = Model(), Model()
    locs_e = {s: by_edges.add_location(x=0.0, y=0.0) for s in sites}
    locs_m = {s: by_matrix.add_location(x=0.0, y=0.0) for s in sites}
    for model, locs in ((by_edges, locs_e), (by_matrix, locs_m)):
        model.add_vehicle_type(capacity=1, start_depot=model.add_depot(locs[0]), end_depot=model.depots[0])
    for a in locs_e:
        for b in locs_e:
            if a != b and math.isfinite(dist[a][b]):
                by_edges.add_edge(locs_e[a], locs_e[b], distance=round(dist[a][b] * scale))
    want = by_edges.data()
    distance, duration = _matrices(by_matrix, inst, locs_m, scale)
    assert np.array_equal(distance, want.distance_matrix(0))
    assert np.array_equal(duration, want.duration_matrix(0))


def test_the_mass_units_are_read_once() -> None:
    """Tests that ``Instance.mass_units`` is computed once (a slice per read made the validator's step check,
    which reads it per object, cubic in the objects: 999 objects took seconds per plan)."""
    inst = routing_instance(5, 1)
    assert inst.mass_units is inst.mass_units
    assert inst.solo_capacity_units is inst.solo_capacity_units


def test_the_direct_plan_asks_for_a_robot_once_per_object(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that the direct plan of a one-robot instance looks for an idle robot once per object, not once per
    object and step (n² tries: seconds at 1 000 customers, where it is every engine's first plan)."""
    from mocct_smt.routing import trivial

    inst = routing_instance(40, 1)
    calls = []
    real = trivial._unit_for

    def unit_for(*args: Any) -> Any:
        calls.append(1)
        return real(*args)

    monkeypatch.setattr(trivial, "_unit_for", unit_for)
    got = trivial.trivial_plan(inst)
    assert got is not None and len(got[0]) == 40
    assert len(calls) == 40
    validate_steps(inst, got[0])


def test_auto_gives_pyvrp_its_share_of_what_is_left(clock: JumpClock, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that PyVRP's share of a pure routing instance is half of the time left after the direct plan (which
    takes seconds at 1 000 customers), not half of the limit."""
    from mocct_smt.engines import auto
    from mocct_smt.routing import trivial_plan

    inst = _pure_routing()
    asked: list[float] = []

    def slow_direct(inst: Instance) -> Any:
        clock.t += 4.0  # the direct plan took 4 s of the 10
        return trivial_plan(inst)

    def routes(inst: Instance, view: Any, *, deadline: Deadline, seed: int = 0) -> Any:
        asked.append(deadline.remaining())
        return None

    monkeypatch.setattr(auto, "trivial_plan", slow_direct)
    monkeypatch.setattr(auto, "route_plan", routes)
    auto._first_plan(inst, EngineOptions(Deadline.after(10.0)), 10.0, None)
    assert asked == [pytest.approx(auto.ROUTE_SHARE_PURE * 6.0)]


def test_auto_starts_no_routing_bound_with_less_than_its_share_left(
    clock: JumpClock, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Tests that auto skips the routing bound when less than its share of the limit is left after the first plan
    (one LP of a 1 000-city tour cannot be stopped inside: it ran 1.5 s past a 0.5 s remainder), and keeps the
    first plan; with its share left it does build it."""
    from mocct_smt.bounds import catalog
    from mocct_smt.engines import auto
    from mocct_smt.plan import SolveResult

    inst = _pure_routing()
    built: list[str] = []
    real = catalog.obtain

    def obtain(inst: Instance, name: str, **kwargs: Any) -> Any:
        built.append(name)
        return real(inst, name, **kwargs)

    monkeypatch.setattr(auto, "obtain", obtain)
    direct = trivial_plan_of(inst)
    first = SolveResult(Status.FEASIBLE, direct[0], direct[1], None, "auto", inst.horizon, AutoStats(kind="direct"))
    start = clock.t - 10.0 * (1 - auto.BOUND_SHARE) - 0.01  # a little less than the share is left
    assert auto._with_routing_bound(inst, first, EngineOptions(Deadline(start + 10.0)), 10.0, start) is first and built == []
    start = clock.t - 10.0 * (1 - auto.BOUND_SHARE) + 0.5  # the share and more
    got = auto._with_routing_bound(inst, first, EngineOptions(Deadline(start + 10.0)), 10.0, start)
    assert built == ["routing"] and got.lower_bound is not None


def trivial_plan_of(inst: Instance) -> Any:
    from mocct_smt.routing import trivial_plan

    got = trivial_plan(inst)
    assert got is not None
    return got


def test_lns_gives_pyvrp_its_share_of_what_is_left(clock: JumpClock, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that lns's PyVRP share of a pure routing instance is of the time left after the direct plan, not of
    the limit (at 1 000 customers the direct plan and PyVRP's share ran 10 s past a 5 s limit)."""
    from mocct_smt.engines import lns
    from mocct_smt.routing import trivial_plan

    inst = _pure_routing()
    asked: list[float] = []

    def slow_direct(inst: Instance) -> Any:
        clock.t += 4.0
        return trivial_plan(inst)

    def routes(inst: Instance, view: Any, *, deadline: Deadline, seed: int = 0) -> Any:
        asked.append(deadline.remaining())
        return None

    monkeypatch.setattr(lns, "trivial_plan", slow_direct)
    monkeypatch.setattr(lns, "route_plan", routes)
    monkeypatch.setattr(lns, "_ons", lambda *a, **k: None)  # the share asked is all this test reads
    lns._start_plan(inst, 10.0, Deadline(clock.t + 10.0), None, 0)
    assert asked == [pytest.approx(lns.ROUTE_SHARE_PURE * 6.0)]


def test_lns_imports_the_routing_bounds_solver_before_its_start_plan(clock: JumpClock, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that lns imports the routing bound's LP solver (scipy: two seconds on a loaded machine) before its start
    plan, so that PyVRP's share is cut from what that import leaves, and the bound's end of the run imports nothing
    (made there, the import ran a second past a 10 s limit on X-n200-k36). The limit ends the run at the start plan."""
    from mocct_smt.engines import lns

    inst = _pure_routing()
    events: list[tuple[str, Any]] = []
    real_premises = lns.premises_of

    def premises_of(name: str) -> Any:
        events.append(("import", name))
        clock.t += 4.0  # the import's time
        return real_premises(name)

    def routes(inst: Instance, view: Any, *, deadline: Deadline, seed: int = 0) -> Any:
        events.append(("routes", deadline.remaining()))
        clock.jump()  # the limit passes in the start plan: nothing after it may start a bound
        return None

    monkeypatch.setattr(lns, "premises_of", premises_of)
    monkeypatch.setattr(lns, "route_plan", routes)
    res = solve(inst, "lns", time_limit=10.0)
    assert events[:2] == [("import", "routing"), ("routes", pytest.approx(lns.ROUTE_SHARE_PURE * 6.0, abs=0.5))]
    assert res.stats["stopped"] == "time limit" and res.steps is not None
    validate_steps(inst, res.steps)


@pytest.mark.parametrize("seed", range(8))
def test_the_validators_masses_kept_step_by_step_are_the_recounted_ones(seed: int) -> None:
    """Tests that the masses the validator keeps from step to step (instead of recounting every object at every
    step: quadratic in a plan of 1 000 customers) are, after every step of an engine's plan, the recounted ones."""
    from mocct_smt.steps import apply_step
    from mocct_smt.validate import _move_masses, _site_masses

    from ._random import random_instance

    inst = random_instance(seed)
    res = solve(inst, "astar", time_limit=20.0)
    assert res.steps is not None
    state = initial_state(inst)
    masses = _site_masses(inst, state)
    for step in res.steps:
        state = apply_step(state, step)
        _move_masses(masses, step)
        assert masses == _site_masses(inst, state)


@pytest.mark.parametrize("engine", ["auto", "lns"])
def test_a_routing_bound_that_asks_no_deadline_is_stopped_at_its_share(
    clock: JumpClock, monkeypatch: pytest.MonkeyPatch, engine: str
) -> None:
    """Tests that a routing bound whose Python never asks the deadline (the cut loop's separation and LP rows ran
    8-30 s past an 18 s share at 150 customers) is stopped at the end of its share (0.3 s of a 1 s limit here, by
    a timer signal), and the engine goes on without it: auto keeps its first plan, lns has no bound."""
    from mocct_smt.engines import auto, lns

    inst = _pure_routing()
    spun: list[int] = []

    def obtain(inst: Instance, name: str, **kwargs: Any) -> Any:
        spun.append(0)
        while True:  # a computation that never asks
            spun[-1] += 1

    if engine == "auto":
        monkeypatch.setattr(auto, "obtain", obtain)
        direct = trivial_plan_of(inst)
        from mocct_smt.plan import SolveResult

        first = SolveResult(Status.FEASIBLE, direct[0], direct[1], None, "auto", inst.horizon, AutoStats(kind="direct"))
        assert auto._with_routing_bound(inst, first, EngineOptions(Deadline(clock.t + 1.0)), 1.0, clock.t) is first
    else:
        monkeypatch.setattr(lns, "obtain", obtain)
        assert lns._routing_bound(inst, 1.0, Deadline(clock.t + 1.0)) is None
    assert len(spun) == 1 and spun[0] > 0

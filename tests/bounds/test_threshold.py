"""The threshold question (mocct_smt/bounds/threshold.py) against the enumeration of every step.

For random states of the fuzzed instances (the goal grammar, every mode and
shape, two and three robots) and budgets drawn around the state's own prices
(so that the tests fall on both sides of the border, and on it), the robot-by-robot
answer must be the enumeration's: the same refutation, the same operations
cut, the same price of every operation kept, the same ``h1`` of a state it
does not refute (and at most it, above the budget, of one it does); the
targeted steps between two states must be the enumeration's too. The
compiled unit table must answer as the Python one. The engine with either
pricing must prove the same optimum.
"""

from __future__ import annotations

import math
import random
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mocct_smt import Status, solve
from mocct_smt.audit import fuzz_case
from mocct_smt.bounds.heuristic import astar_heuristic
from mocct_smt.bounds.prices import StepPrices
from mocct_smt.bounds.steps_needed import steps_lower_bound
from mocct_smt.bounds.threshold import Budget, UnitTable
from mocct_smt.core import CUnitTable
from mocct_smt.deadline import Deadline
from mocct_smt.generate import generate_instance
from mocct_smt.model import Instance
from mocct_smt.steps import State, initial_state, is_goal, successors

from ..engines._random import random_instance

SCALE = 1000
_CACHE: dict[int, Instance] = {}


def _instance(i: int) -> Instance:
    if i not in _CACHE:
        _CACHE[i] = fuzz_case(i, max_objects=4)[0]
    return _CACHE[i]


def _walk(inst: Instance, rng: random.Random) -> tuple[State, int]:
    """A state on a random walk from the initial state, and the steps taken."""
    s, t = initial_state(inst), 0
    for _ in range(rng.randrange(inst.horizon + 1)):
        nxt = sorted(successors(inst, s))
        if not nxt or is_goal(inst, s):
            break
        s, t = rng.choice(nxt), t + 1
    return s, t


def _pair(inst: Instance, core: str = "python") -> tuple[StepPrices, StepPrices]:
    """Two step prices with the same learned bounds: the threshold one and the enumeration."""
    h = astar_heuristic(inst)
    need = steps_lower_bound(inst)
    a = StepPrices(inst, h, need, pricing="threshold", core=core)
    b = StepPrices(inst, h, need, pricing="enumerate")
    s0 = initial_state(inst)
    for p in (a, b):  # the same dives teach both the same bounds
        for _ in range(2):
            p.dive(s0, inst.horizon)
    assert a._learned == b._learned
    return a, b


def _budgets(rng: random.Random, prices: list[float], slack: int) -> list[tuple[float, int]]:
    """Path costs and budgets around the given prices: just below, at and just above each border."""
    out = []
    finite = [w for w in prices if w < math.inf] or [0.0]
    for _ in range(4):
        g = rng.choice([0.0, rng.uniform(0, 300)])
        w = rng.choice(finite)
        border = math.floor((g + w) * SCALE) - slack
        out.append((g, border + rng.choice([-2, -1, 0, 1, 50])))
    return out


def _same_answer(a: StepPrices, b: StepPrices, s: State, left: int, g: float, budget: int, slack: int) -> None:
    got = a.threshold(s, left, g, budget, SCALE, slack)
    ref = b.threshold(s, left, g, budget, SCALE, slack)
    assert (got is None) == (ref is None)
    if got is None or ref is None:
        return
    assert got.alive == ref.alive, (s, left, g, budget)
    assert got.kept == ref.kept, (s, left, g, budget)
    assert set(got.cut) == set(ref.cut), (s, left, g, budget)
    if ref.alive:
        assert got.h1 == ref.h1
    else:
        assert got.h1 <= ref.h1
        assert Budget(g, budget, SCALE, slack).over(got.h1)  # still over the budget: refuted alike


@pytest.mark.parametrize("core", ["python", "compiled"])
@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(i=st.integers(0, 71), seed=st.integers(0, 10**6), slack=st.integers(0, 3))
def test_the_threshold_answers_as_the_enumeration(core: str, i: int, seed: int, slack: int) -> None:
    """Tests, on random states and budgets of the fuzzed instances, that the robot-by-robot answer is the enumeration's."""
    inst = _instance(i)
    rng = random.Random(seed)
    s, t = _walk(inst, rng)
    a, b = _pair(inst, core)
    for left in sorted({1, max(1, inst.horizon - t), rng.randint(1, max(1, inst.horizon))}):
        priced = b.prices(s, left)
        if priced is None:
            continue
        h1, per_op = priced
        for g, budget in _budgets(rng, [h1, *per_op.values()], slack):
            _same_answer(a, b, s, left, g, budget, slack)
            _same_answer(a, b, s, left, g, budget, slack)  # asked again (answered from StepPrices' memo)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(i=st.integers(0, 71), seed=st.integers(0, 10**6))
def test_the_steps_between_two_states_are_the_enumerations(i: int, seed: int) -> None:
    """Tests that the unit table's steps to a next state (and the cheapest one's cost) are every step the enumeration finds."""
    inst = _instance(i)
    rng = random.Random(seed)
    s, _ = _walk(inst, rng)
    a, b = _pair(inst)
    rows: dict[State, list[tuple[float, Any]]] = {}
    successors(inst, s, every_step=lambda nxt, c, step: rows.setdefault(nxt, []).append((c, step)))
    targets = sorted(rows)
    for nxt in rng.sample(targets, min(6, len(targets))) + [s]:
        assert a.step_cost(s, nxt) == b.step_cost(s, nxt)
        got, ref = a.steps_between(s, nxt), b.steps_between(s, nxt)
        assert (got is None) == (ref is None)
        if got is not None and ref is not None:
            assert sorted(got) == sorted(ref)


@pytest.mark.skipif(CUnitTable is None, reason="the compiled unit table is not built here")
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(i=st.integers(0, 71), seed=st.integers(0, 10**6), slack=st.integers(0, 3))
def test_the_compiled_unit_table_answers_as_the_python_one(i: int, seed: int, slack: int) -> None:
    """Tests that CUnitTable gives UnitTable's answers, step counts and steps between states, value for value."""
    inst = _instance(i)
    rng = random.Random(seed)
    s, _ = _walk(inst, rng)
    guard = Deadline()
    py, cy = UnitTable(inst, s, guard), CUnitTable(inst, s, guard)
    for cap in (0, 3, 10**6):
        assert py.count_steps(cap) == cy.count_steps(cap)
    h = astar_heuristic(inst)
    need = steps_lower_bound(inst)
    b = StepPrices(inst, h, need, pricing="enumerate")
    rows: dict[State, int] = {}
    successors(inst, s, every_step=lambda nxt, c, step: rows.setdefault(nxt, 0))
    for nxt in sorted(rows)[:5]:
        assert sorted(py.steps_to(nxt)) == sorted(cy.steps_to(nxt))
    left = max(1, inst.horizon - 1)
    priced = b.prices(s, left)
    if priced is None:
        return
    # each table its own heuristic: the lazy one's caches then answer both alike
    hp, hc = astar_heuristic(inst), astar_heuristic(inst)
    for g, budget in _budgets(rng, [priced[0], *priced[1].values()], slack):
        tests = Budget(g, budget, SCALE, slack)
        x = py.query(left - 1, tests, b._learned, hp, hp.at_least, need, {})
        y = cy.query(left - 1, tests, b._learned, hc, hc.at_least, need, {})
        assert (x.alive, x.h1, x.kept, x.cut, x.priced) == (y.alive, y.h1, y.kept, y.cut, y.priced)
        z = py.query(left - 1, tests, b._learned, h, None, need, {})  # the heuristic in full: the same answers
        # the same decisions; the kept prices to the rounding (the lazy and the full heuristic add the same
        # terms in another order: 174.23333333333335 against ...32 on i=5, seed=288)
        assert (x.alive, x.cut) == (z.alive, z.cut) and (not x.alive or x.h1 == pytest.approx(z.h1, rel=1e-12))
        assert x.kept.keys() == z.kept.keys()
        assert all(x.kept[op] == pytest.approx(z.kept[op], rel=1e-12) for op in x.kept)


@pytest.mark.skipif(CUnitTable is None, reason="the compiled unit table is not built here")
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(i=st.integers(0, 71), seed=st.integers(0, 10**6))
def test_the_reused_unit_options_are_unit_options_float_for_float(i: int, seed: int) -> None:
    """Tests that the compiled table's options, reused across states with the same bundles and pairs, are unit_options'.

    The states are every successor of a random state and theirs: many share
    their bundles (the mass at each site) and docked pairs and differ in the
    robots' positions or in which objects make a bundle.
    """
    from mocct_smt.core._threshold import reused_unit_options
    from mocct_smt.steps import unit_options

    inst = _instance(i)
    s, _ = _walk(inst, random.Random(seed))
    states = [s, *sorted(successors(inst, s))]
    for x in states[1:4]:
        states.extend(sorted(successors(inst, x)))
    for x in states + states:  # a second time: every one from the reused table
        assert reused_unit_options(inst, x) == unit_options(inst, x)


@pytest.mark.skipif(CUnitTable is None, reason="the compiled unit table is not built here")
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(i=st.integers(0, 71), seed=st.integers(0, 10**6))
def test_the_compiled_tables_every_step_is_successors(i: int, seed: int) -> None:
    """Tests that CUnitTable.every_step gives successors()' steps, costs and cheapest steps, in its order."""
    inst = _instance(i)
    s, _ = _walk(inst, random.Random(seed))
    rows: list[tuple[float, State, Any]] = []
    best = successors(inst, s, every_step=lambda nxt, c, step: rows.append((c, nxt, step)))
    table = CUnitTable(inst, s, Deadline())
    got = table.every_step(10**6)
    assert got is not None
    assert list(got[0].items()) == list(best.items())
    assert got[1] == rows
    assert len({id(nxt) for _, nxt, _ in got[1]}) == len(best)  # one object per next state
    if len(rows) > 1:
        assert table.every_step(len(rows) - 1) is None  # past the cap


@pytest.mark.parametrize("core", ["python", "compiled"])
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(i=st.integers(0, 71), seed=st.integers(0, 10**6))
def test_the_dives_lazy_h1_is_the_eager_one(core: str, i: int, seed: int) -> None:
    """Tests that h1 alone (the dives', the next states' heuristic lazily) is the enumeration's h1, with the same step.

    The states are those of a random walk, each priced after the same dives
    taught both prices the same bounds.
    """
    inst = _instance(i)
    rng = random.Random(seed)
    a, b = _pair(inst, core)
    s, t = _walk(inst, rng)
    for left in sorted({1, max(1, inst.horizon - t)}):
        x, y = a._price(s, left, False), b._price(s, left, False)
        assert (x is None) == (y is None)
        if x is not None and y is not None:
            assert (x[0], x[2]) == (y[0], y[2])


@pytest.mark.parametrize("i", range(0, 24, 2))
def test_both_pricings_prove_the_same_optimum(i: int) -> None:
    """Tests that smt with the threshold question and with the enumeration prove the same optimum by z3's search."""
    inst = random_instance(i)
    opts = {"dive_seconds": 0.0, "close_gap": False, "warm_start": "off"}
    got = solve(inst, "smt", pricing="threshold", **opts)
    ref = solve(inst, "smt", pricing="enumerate", core="python", **opts)
    assert got.status == ref.status
    if ref.status is Status.OPTIMAL:
        assert got.stats["scaled_cost"] == ref.stats["scaled_cost"]
        assert got.cost == pytest.approx(ref.cost, rel=1e-9)


@pytest.mark.parametrize("core", ["python", "compiled"])
def test_a_passed_deadline_stops_the_threshold_question(core: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that the deadline in force when the propagator asks (a fake clock past its instant) ends the query with DeadlineReached."""
    from mocct_smt import deadline as deadline_module
    from mocct_smt.errors import DeadlineReached

    inst = Instance.from_dict(generate_instance(4, 2, 0), source="<fig5 n4>")
    h = astar_heuristic(inst)
    prices = StepPrices(inst, h, steps_lower_bound(inst), pricing="threshold", core=core)
    s0 = initial_state(inst)
    first = prices.threshold(s0, inst.horizon, 0.0, 10**9, SCALE, 1)  # the table is built in time
    assert first is not None and first.alive and first.kept
    monkeypatch.setattr(deadline_module, "clock", lambda: 100.0)
    prices.guard = Deadline(at=50.0)  # as StepPrices.until installs a dive's deadline
    with pytest.raises(DeadlineReached):
        prices.threshold(s0, inst.horizon, 0.0, 10**9, SCALE, 1)

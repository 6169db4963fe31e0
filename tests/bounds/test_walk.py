"""Tests of the robots' walks bound: its budget, and its polynomial fallback (admissible, consistent)."""

from __future__ import annotations

import math
import random

import pytest

from mocct_smt import Instance, Status, solve
from mocct_smt.bounds import obtain, walk
from mocct_smt.bounds.requirements import site_requirements
from mocct_smt.bounds.walk import WalkBound
from mocct_smt.engines.base import EngineOptions
from mocct_smt.engines.exact import run as run_exact
from mocct_smt.generate import generate_instance
from mocct_smt.steps import initial_state, successors
from tests.engines._random import routing_instance
from tests.engines.test_astar import _from_state, _random_states

EPS = 1e-9


def _small(seed: int) -> Instance:
    """A small instance where the walk bound applies: Figure 5 setting, 3-4 objects, 1-3 robots, both combines."""
    n, m = 3 + seed % 2, 1 + seed % 3
    combine = ("max", "sum")[seed // 3 % 2]
    mode = ("both", "single-only")[seed // 6 % 2]
    return Instance.from_dict(generate_instance(n, m, seed, combine=combine, mode=mode))


def _pair(inst: Instance, k: int, monkeypatch: pytest.MonkeyPatch) -> tuple[WalkBound, WalkBound]:
    """The exact bound and the fallback with groups of ``k`` sites (strict subsets of the sites)."""
    for m in (1, 2, 3):
        monkeypatch.setitem(walk.WALK_GROUP, m, k)
    allowed = site_requirements(inst).allowed
    return WalkBound(inst, allowed, exact=True), WalkBound(inst, allowed, exact=False)


@pytest.mark.parametrize("seed", range(12))
def test_fallback_is_below_the_exact_bound_and_the_optimum(seed: int, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that on random states the fallback is at most the exact Held-Karp bound, which is at most the optimal cost-to-go that exact search finds."""
    inst = _small(seed)
    assert obtain(inst, "walk") is not None
    exact, fallback = _pair(inst, 2, monkeypatch)
    rng = random.Random(seed)
    for s, t in _random_states(inst, rng, 4):
        assert fallback(s) <= exact(s) + EPS
        left = inst.horizon - t
        if left < 1:
            continue
        true = run_exact(_from_state(inst, s, left), EngineOptions())
        if true.status is Status.OPTIMAL:
            assert true.cost is not None
            assert exact(s) <= true.cost + EPS


@pytest.mark.parametrize("seed", range(12))
def test_fallback_is_consistent_on_every_step(seed: int, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that the fallback satisfies h(s) <= c + h(s') on every step out of random states, and is positive at the start."""
    inst = _small(seed)
    _, fallback = _pair(inst, 2, monkeypatch)
    s0 = initial_state(inst)
    assert fallback(s0) > 0
    rng = random.Random(100 + seed)
    for s, _ in _random_states(inst, rng, 4):
        for nxt, (cost, _) in successors(inst, s).items():
            assert fallback(s) <= cost + fallback(nxt) + EPS


@pytest.mark.parametrize("seed", range(6))
def test_astar_with_the_fallback_is_still_optimal(seed: int, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that with the exact bound over budget (fallback everywhere) astar still finds exact's optimum: the combined heuristic stays admissible and consistent."""
    monkeypatch.setattr(walk, "WALK_MAX_SUBSETS", 0)
    monkeypatch.setitem(walk.WALK_GROUP, 1 + seed % 3, 2)
    inst = _small(seed)
    ref, got = solve(inst, "exact"), solve(inst, "astar")
    assert got.status is ref.status is Status.OPTIMAL
    assert ref.cost is not None and got.cost is not None
    assert math.isclose(got.cost, ref.cost, rel_tol=1e-9, abs_tol=1e-9)


def test_many_sites_use_the_fallback_from_the_first_value() -> None:
    """Tests that on a routing-shaped instance with 20 customers (2^20 subsets) the bound is the fallback before any value is given, and that the root value is positive and quick."""
    inst = routing_instance(20, 1)
    h = obtain(inst, "walk")
    assert isinstance(h, WalkBound) and h.exact is False
    assert h(initial_state(inst)) > 0


def test_a_first_state_over_its_budget_switches_to_the_fallback(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that when the first state's exact computation exceeds its budget, the bound decides for the fallback and returns the fallback's value (never a mix)."""
    inst = routing_instance(9, 1)
    h = obtain(inst, "walk")
    assert isinstance(h, WalkBound) and h.exact is None
    monkeypatch.setattr(walk, "WALK_MAX_SUBSETS", 10)  # the trial's entry budget
    s0 = initial_state(inst)
    got = h(s0)
    assert h.exact is False
    assert got == WalkBound(inst, h.allowed, exact=False)(s0)

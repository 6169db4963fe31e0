"""The delivery-group bound (mocct_smt/bounds/delivery.py): admissible and consistent, by brute force."""

from __future__ import annotations

import math
import random
from typing import Any

import pytest

from mocct_smt import Instance, Status, solve
from mocct_smt.bounds import failing_premises, obtain
from mocct_smt.engines.base import EngineOptions
from mocct_smt.engines.exact import run as run_exact
from mocct_smt.generate import generate_instance
from mocct_smt.steps import initial_state, successors
from tests.engines.test_astar import _from_state, _random_states


def _variant(i: int) -> Instance:
    """The ``i``-th tiny instance: modes, combines, capacities, masses, robots, goals and docked pairs vary."""
    rng = random.Random(1000 + i)
    mode = ("both", "single-only", "pair-only")[i % 3]
    combine = ("max", "sum")[(i // 3) % 2]
    robots = 3 if (i % 5 == 4 and mode != "pair-only") else 2
    goals = 2 if i % 4 == 3 else 1
    data: dict[str, Any] = generate_instance(
        4 if i % 11 == 10 else 3, robots, seed=i, side=rng.choice([150.0, 250.0]), goals=goals,
        goal_at="random" if goals > 1 else "center", mode=mode, combine=combine,
    )
    if goals > 1:
        data["goal"] = "forall o. pink(o) & cylinder(o) -> (at(o, G1) | at(o, G2))"
    solo, pair = rng.choice([(1, 3), (2, 3), (1, 2), (3, 3)])
    data["capacity"] = {"solo": solo, "pair": pair}
    if i % 7 == 2:
        # masses a little above a quarter of the pair capacity, not all equal
        for k, o in enumerate(data["objects"]):
            o["mass"] = [1, 1.5, 1.2][k % 3]
        data["capacity"] = {"solo": 1.5, "pair": 3.6}
    if i % 6 == 5 and mode != "single-only":
        data["pairs"] = [["r1", "r2"]]
    if i % 8 == 6 and "pairs" not in data:
        data["robots"][0]["at"] = [10.0, 10.0]
    return Instance.from_dict(data, source=f"<delivery {i}>")


@pytest.mark.parametrize("i", range(36))
def test_bound_admissible_and_consistent(i: int) -> None:
    """Tests that h_del(s) <= the optimal cost-to-go (exact) on random states and h_del(s) <= c + h_del(s') on every step."""
    inst = _variant(i)
    h = obtain(inst, "delivery")
    # every variant weighs more than a quarter of each capacity: the bound must apply
    assert h is not None
    rng = random.Random(i)
    checked = 0
    for s, t in _random_states(inst, rng, 4):
        left = inst.horizon - t
        if left < 1:
            continue
        hs = h(s)
        true = run_exact(_from_state(inst, s, left), EngineOptions())
        if true.status is Status.OPTIMAL:  # (from an infeasible state any value is admissible)
            assert true.cost is not None
            assert hs <= true.cost + 1e-9
            checked += 1
        for nxt, (cost, _) in successors(inst, s).items():
            assert hs <= cost + h(nxt) + 1e-9
            checked += 1
    assert checked >= 1


@pytest.mark.parametrize("combine", ["max", "sum"])
def test_bound_is_tight_on_the_figure5_setting(combine: str) -> None:
    """Tests that on Figure 5 instances (n = 5) the bound at the start is at least 70 % of the optimum and at most it."""
    for seed in range(3):
        data = generate_instance(5, 2, seed, combine=combine)
        inst = Instance.from_dict(data)
        h = obtain(inst, "delivery")
        assert h is not None
        opt = solve(inst, "astar", time_limit=60)
        assert opt.status is Status.OPTIMAL and opt.cost is not None
        h0 = h(initial_state(inst))
        assert h0 <= opt.cost + 1e-9
        assert h0 >= 0.7 * opt.cost


def test_bound_does_not_apply_where_four_objects_fit() -> None:
    """Tests that with masses at most a quarter of the pair capacity (the hull argument fails) there is no bound."""
    data = generate_instance(4, 2, 0)
    data["capacity"] = {"solo": 1, "pair": 4}
    inst = Instance.from_dict(data)
    assert [p.name for p in failing_premises(inst, "delivery")] == ["bundles-of-three"]
    assert obtain(inst, "delivery") is None


#: exact's expansions: a count, not a time. The widest variant needs 44 715 (5 s of CPU; 72 s of wall time
#: on a loaded machine, where a 60 s limit once cut it); exact has the suite's 240 s backstop besides.
EXACT_EXPANSIONS = 400_000


def _assert_astar_equals_exact(inst: Instance) -> None:
    a = solve(inst, "astar", time_limit=60)
    e = solve(inst, "exact", max_expanded=EXACT_EXPANSIONS)
    assert a.status is e.status
    if e.cost is not None:
        assert a.cost is not None and math.isclose(a.cost, e.cost, rel_tol=1e-9, abs_tol=1e-9)


def test_astar_with_the_bound_equals_exact_on_tiny_variants() -> None:
    """Tests that astar (whose heuristic includes the bound) returns exact's optimum on the variants."""
    for i in range(0, 36, 5):
        _assert_astar_equals_exact(_variant(i))


def _wide(i: int) -> Instance:
    """A random tiny instance mixing every feature the bound must survive (overheads, radius, tails, goals)."""
    rng = random.Random(7000 + i)
    n = rng.choice([3, 3, 4])
    mode = rng.choice(["both", "single-only", "pair-only"])
    m = 2 if mode == "pair-only" else rng.choice([2, 2, 3])
    goals = rng.choice([1, 1, 2])
    data: dict[str, Any] = generate_instance(
        n, m, seed=i, side=rng.choice([120.0, 200.0, 300.0]), goals=goals,
        goal_at="random" if goals > 1 else "center", mode=mode, combine=rng.choice(["max", "sum"]),
    )
    if goals > 1 and rng.random() < 0.5:
        data["goal"] = "forall o. pink(o) & cylinder(o) -> (at(o, G1) | at(o, G2))"
    data["capacity"] = {"solo": rng.choice([1, 1, 2, 1.5]), "pair": rng.choice([2, 3, 3, 3.5])}
    if rng.random() < 0.3:
        for o in data["objects"]:
            o["mass"] = rng.choice([1, 1.2, 1.5, 0.9])
    if rng.random() < 0.3:
        data["costs"] = {"hook": rng.choice([0, 10, 30]), "dock": rng.choice([0, 15]), "split": rng.choice([0, 5])}
    if rng.random() < 0.2:
        data["skim_radius"] = rng.choice([30, 80, 150])
    if rng.random() < 0.25 and mode != "pair-only":  # pair-only robots start docked, side by side
        data["robots"][0]["at"] = [rng.uniform(0, 100), rng.uniform(0, 100)]
    if rng.random() < 0.2:
        data["robots"][0]["tail_length"] = rng.choice([50, 120])
    return Instance.from_dict(data, source=f"<wide {i}>")


@pytest.mark.slow
@pytest.mark.parametrize("i", range(120))
def test_astar_equals_exact_on_wide_variants(i: int) -> None:
    """Tests that astar (with the bound) proves exact's optimum on random instances with overheads, radii, tails and two goals."""
    _assert_astar_equals_exact(_wide(i))

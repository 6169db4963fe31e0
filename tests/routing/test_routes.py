"""Tests of the route view, the route plans (PyVRP's routes as solo chains) and the direct plan."""

from __future__ import annotations

import itertools
import math
import random
from typing import Any

import pytest

from mocct_smt import Instance
from mocct_smt.api import solve
from mocct_smt.deadline import Deadline
from mocct_smt.generate import generate_instance
from mocct_smt.routing import route_plan, routes_to_steps, routing_view, trivial_plan
from mocct_smt.routing.realise import assign_trips
from mocct_smt.validate import validate_steps


def routing_data(n: int, k: int, cap: int, seed: int, *, hook: float = 0.0, away: bool = False) -> dict[str, Any]:
    """A CVRP as MOCCT: customers c1..cn of mass 1-4, k robots, integer distances (not always metric)."""
    rng = random.Random(seed)
    pts = [(rng.randint(0, 60), rng.randint(0, 60)) for _ in range(n + 1)]
    ids = ["depot", *[f"c{i}" for i in range(1, n + 1)]]
    matrix = [[round(math.dist(a, b)) + (3 if a != b and rng.random() < 0.2 else 0) for b in pts] for a in pts]
    robots = [{"id": f"r{i}", "at": "depot" if not (away and i == 0) else "c1"} for i in range(k)]
    return {
        "name": f"cvrp-{n}-{k}-{seed}",
        "mode": "single-only",
        "combine": "sum",
        "capacity": {"solo": cap, "pair": cap},
        "costs": {"hook": hook, "dock": 0, "split": 0},
        "goals": [{"id": "depot"}],
        "robots": robots,
        "objects": [{"id": f"c{i}", "mass": rng.randint(1, 4)} for i in range(1, n + 1)],
        "distances": {"sites": ids, "matrix": matrix},
        "goal": "forall o. at(o, depot)",
    }


def brute_force_tsp(inst: Instance, sites: list[int], depot: int) -> float:
    d = inst.dist
    best = math.inf
    for perm in itertools.permutations(sites):
        tour = [depot, *perm, depot]
        best = min(best, sum(d[a][b] for a, b in itertools.pairwise(tour)))
    return best


def test_view_of_a_routing_instance() -> None:
    """Tests that the paper's reduction of routing is seen as a pure route view with every customer."""
    inst = Instance.from_dict(routing_data(5, 2, 6, 0))
    view = routing_view(inst)
    assert view is not None and view.pure
    assert view.depot == inst.site_index["depot"]
    assert sorted(inst.site_ids[c] for c in view.customers) == [f"c{i}" for i in range(1, 6)]
    assert view.demand == tuple(inst.mass_units[inst.object_index[f"c{i}"]] for i in range(1, 6))


@pytest.mark.parametrize(
    ("change", "pure", "has_view"),
    [
        ({"combine": "max"}, False, True),
        ({"mode": "both"}, False, True),
        ({"mode": "pair-only", "pairs": [["r0", "r1"]]}, False, False),
        ({"goal": "num(depot) == 2"}, False, False),
        ({"capacity": {"solo": 1, "pair": 10}}, False, False),  # some customer weighs more than 1
    ],
)
def test_view_needs_its_conditions(change: dict[str, Any], pure: bool, has_view: bool) -> None:
    """Tests that an instance outside the routing subclass gets no view, or a view that is not pure."""
    data = routing_data(5, 2, 6, 3)
    data["objects"][0]["mass"] = 3
    data.update(change)
    view = routing_view(Instance.from_dict(data))
    assert (view is not None) is has_view
    if view is not None:
        assert view.pure is pure


def test_a_robot_away_from_the_depot_makes_the_view_impure() -> None:
    """Tests that a robot starting at a customer keeps the view but not its purity."""
    view = routing_view(Instance.from_dict(routing_data(5, 2, 6, 1, away=True)))
    assert view is not None and not view.pure


def test_routes_to_steps_is_a_valid_plan_with_the_routes_cost() -> None:
    """Tests that trips become chains of solo tows whose cost is the trips' length (pure view, no hook)."""
    inst = Instance.from_dict(routing_data(5, 2, 100, 2))
    view = routing_view(inst)
    assert view is not None
    c = list(view.customers)
    per_robot = assign_trips(inst, view, [c[:3], c[3:]])
    assert per_robot is not None
    steps = routes_to_steps(view, per_robot)
    d, g = inst.dist, view.depot
    length = sum(d[a][b] for t in (c[:3], c[3:]) for a, b in itertools.pairwise([g, *t, g]))
    assert validate_steps(inst, steps).cost == pytest.approx(length)
    assert len(steps) == 3  # the two robots run side by side


@pytest.mark.parametrize("seed", range(12))
def test_route_plan_is_valid_and_no_cheaper_than_the_optimum(seed: int) -> None:
    """Tests that route plans are valid, never below exact's optimum, and optimal for one robot with room for all."""
    k = 1 + seed % 3
    cap = 100 if seed % 2 == 0 else 5
    inst = Instance.from_dict(routing_data(4, k, cap, seed, hook=2.0 if seed % 4 == 3 else 0.0))
    got = route_plan(inst, deadline=Deadline.after(0.2), seed=seed)
    assert got is not None
    steps, cost = got
    assert validate_steps(inst, steps).cost == pytest.approx(cost)
    exact = solve(inst, "exact")
    assert exact.cost is not None and cost >= exact.cost - 1e-9
    if k == 1 and cap == 100:
        view = routing_view(inst)
        assert view is not None
        tour = brute_force_tsp(inst, list(view.customers), view.depot) + inst.costs.hook * view.n
        assert cost == pytest.approx(tour)
        assert exact.cost == pytest.approx(tour)


@pytest.mark.parametrize("seed", range(6))
def test_route_plan_outside_the_pure_subclass_is_valid(seed: int) -> None:
    """Tests route plans under max, in mode both, and with a robot away from the depot."""
    data = routing_data(6, 2, 8, seed, away=seed % 2 == 0)
    data["combine"] = "max" if seed % 3 else "sum"
    data["mode"] = "both"
    inst = Instance.from_dict(data)
    got = route_plan(inst, deadline=Deadline.after(0.1), seed=seed)
    assert got is not None
    assert validate_steps(inst, got[0]).cost == pytest.approx(got[1])
    assert len(got[0]) <= inst.horizon


@pytest.mark.parametrize("seed", range(20))
def test_a_plan_always_exists_with_many_robots_and_tight_capacities(seed: int) -> None:
    """Tests the direct plan on random instances with 5-10 robots and capacities just above the largest mass."""
    rng = random.Random(seed)
    robots = rng.randint(5, 10)
    mode = ("both", "single-only", "pair-only")[seed % 3]
    data = generate_instance(rng.randint(5, 30), robots - robots % 2, seed, mode=mode, combine=("max", "sum")[seed % 2])
    heaviest = max(o["mass"] for o in data["objects"])
    data["capacity"] = {"solo": heaviest, "pair": heaviest} if mode != "pair-only" else {"solo": 0.5, "pair": heaviest}
    inst = Instance.from_dict(data)
    got = trivial_plan(inst)
    assert got is not None
    assert validate_steps(inst, got[0]).cost == pytest.approx(got[1])


def test_direct_plan_uses_pairs_when_no_robot_can_tow_alone() -> None:
    """Tests that an object too heavy for any robot alone is towed by a pair that docks."""
    data = generate_instance(3, 2, 0, mode="both")
    data["capacity"] = {"solo": 0.1, "pair": 10}
    inst = Instance.from_dict(data)
    got = trivial_plan(inst)
    assert got is not None
    assert all(len(op.robots) == 2 for step in got[0] for op in step)
    validate_steps(inst, got[0])


def test_no_direct_plan_when_the_goal_needs_counts() -> None:
    """Tests that the direct plan is not offered for a goal it cannot read (a count)."""
    data = generate_instance(3, 2, 0)
    data["goal"] = "num(G1) == 2"
    assert trivial_plan(Instance.from_dict(data)) is None


@pytest.mark.parametrize("seed", range(8))
def test_every_heuristic_engine_returns_a_plan_with_many_robots(seed: int) -> None:
    """Tests that ons, basic (their search cut at one expansion), lns and auto return a valid plan on
    5-10 robots with capacities just above the largest mass: the direct plan is their floor."""
    rng = random.Random(100 + seed)
    robots = rng.randint(5, 10)
    mode = ("both", "single-only", "pair-only")[seed % 3]
    data = generate_instance(rng.randint(5, 20), robots - robots % 2, seed, mode=mode)
    heaviest = max(o["mass"] for o in data["objects"])
    data["capacity"] = {"solo": heaviest, "pair": heaviest} if mode != "pair-only" else {"solo": 0.5, "pair": heaviest}
    inst = Instance.from_dict(data)
    for engine, limits in (("ons", {"max_expanded": 1}), ("basic", {"max_expanded": 1}), ("lns", {"time_limit": 1}), ("auto", {"time_limit": 1})):
        res = solve(inst, engine, **limits)
        assert res.steps is not None, (engine, res.status, res.stats)
        assert validate_steps(inst, res.steps).cost == pytest.approx(res.cost)

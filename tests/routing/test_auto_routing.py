"""Tests of auto and lns on routing-shaped and many-object instances: a first plan always, proofs by the routing bound."""

from __future__ import annotations

import itertools
import random

import pytest

from mocct_smt import Instance
from mocct_smt.api import solve
from mocct_smt.engines.base import ProgressEvent
from mocct_smt.generate import generate_instance
from mocct_smt.routing import routing_view
from mocct_smt.validate import validate_steps
from tests.fake_clock import JumpClock

from .test_routes import routing_data


def held_karp(inst: Instance, sites: list[int], depot: int) -> float:
    """The shortest tour through ``depot`` and ``sites`` (dynamic programme over subsets; independent of HiGHS)."""
    d = inst.dist
    n = len(sites)
    best: dict[tuple[int, int], float] = {(1 << i, i): d[depot][sites[i]] for i in range(n)}
    for size in range(2, n + 1):
        for subset in itertools.combinations(range(n), size):
            mask = sum(1 << i for i in subset)
            for j in subset:
                prev = mask & ~(1 << j)
                best[(mask, j)] = min(best[(prev, i)] + d[sites[i]][sites[j]] for i in subset if i != j)
    full = (1 << n) - 1
    return min(best[(full, j)] + d[sites[j]][depot] for j in range(n))


@pytest.mark.parametrize("seed", range(3))
def test_auto_proves_a_tsp_by_the_routing_bound(seed: int) -> None:
    """Tests that auto proves a 10-city TSP (one robot holding everything) optimal by the routing bound, at Held-Karp's cost."""
    data = routing_data(10, 1, 100, seed)
    m = data["distances"]["matrix"]
    data["distances"]["matrix"] = [[min(m[a][b], m[b][a]) for b in range(len(m))] for a in range(len(m))]  # symmetric
    inst = Instance.from_dict(data)
    view = routing_view(inst)
    assert view is not None and view.pure
    res = solve(inst, "auto", time_limit=60)
    assert res.status.value == "optimal"
    assert res.stats["proved_by"] == "routing bound"
    assert res.cost == pytest.approx(held_karp(inst, list(view.customers), view.depot))
    assert res.steps is not None
    assert validate_steps(inst, res.steps).cost == pytest.approx(res.cost)


@pytest.mark.parametrize("seed", range(6))
def test_auto_and_lns_always_have_a_plan_with_many_objects(seed: int, clock: JumpClock) -> None:
    """Tests that auto and lns return a valid plan on 10-30 objects with 3-4 robots when the limit passes at once.

    The clock stands still until the engine reports its first plan and then
    jumps past the limit: the limit passes while the engine works on it (on
    a real clock, "within 2 s" was a guess at this machine's speed).
    """
    rng = random.Random(seed)
    data = generate_instance(rng.randint(10, 30), rng.choice((3, 4)), seed, combine=("max", "sum")[seed % 2])
    inst = Instance.from_dict(data)

    def limit_passes_at_the_first_plan(event: ProgressEvent) -> None:
        if event.incumbent is not None:
            clock.jump()

    for engine in ("auto", "lns"):
        res = solve(inst, engine, time_limit=2, progress=limit_passes_at_the_first_plan)
        assert res.status.value in ("feasible", "optimal"), (engine, res.status, res.stats)
        assert res.steps is not None
        validate_steps(inst, res.steps)
        if res.lower_bound is not None:
            assert res.lower_bound <= res.cost + 1e-9


def test_auto_reports_its_first_plan_before_anything_else() -> None:
    """Tests that auto's first progress event is an incumbent (the direct plan), before PyVRP's routes and the provers."""
    from mocct_smt.routing import trivial_plan

    inst = Instance.from_dict(routing_data(12, 2, 8, 5))
    events = []
    res = solve(inst, "auto", time_limit=3, progress=events.append)
    direct = trivial_plan(inst)
    assert direct is not None and events
    assert events[0].engine == "auto" and events[0].incumbent == pytest.approx(direct[1])
    assert res.cost is not None and res.cost <= direct[1] + 1e-9

"""Tests of the ``exact`` engine against known optima."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mocct_smt import Instance, Status, load_instance, solve, validate_steps
from mocct_smt.plan import plan_from_json, plan_steps_to_ids
from mocct_smt.validate import validate_plan

from ..conftest import DOMAINS, SPEC_EXAMPLES, spec_example_names, spec_expected

EXPECTED = spec_expected()


@pytest.mark.parametrize("name", spec_example_names())
def test_spec_examples(name: str) -> None:
    """Tests that exact reproduces each SPEC example's optimum (independent implementation) and its plan validates."""
    inst = load_instance(SPEC_EXAMPLES / f"{name}.yaml")
    result = solve(inst, "exact")
    want = EXPECTED[name]
    assert result.status.value == want["status"]
    if want["cost"] is None:
        assert result.steps is None
        return
    assert result.cost is not None and result.steps is not None
    assert math.isclose(result.cost, want["cost"], rel_tol=1e-6)
    assert math.isclose(validate_steps(inst, result.steps).cost, result.cost, rel_tol=1e-9)
    # the independent implementation's plan validates too, at the same cost
    assert math.isclose(validate_plan(inst, plan_from_json({"steps": want["one_optimal_plan"]})).cost, want["cost"], rel_tol=1e-6)


# Hand-computed optima of domains/tiny, with the arithmetic.
TINY = {
    # out and back along a 3-4-5 triangle: 50 + 50
    "one-solo": 100.0,
    # two solos in parallel, max(50+50, 60+60); a pair skim costs 50 + 2*36.06 + 50 = 172.1
    "two-solos-max": 120.0,
    # sum: 100 + 120, whether in parallel or one after the other; merging first costs 266
    "two-solos-sum": 220.0,
    # mass 2 > C1: the pair docks and tows, each robot 100 + 100
    "heavy-pair": 200.0,
    # one step: the docked pair loops o1-o2 (perimeter 2*60) from anchor o1: 200 + 120 + 200
    "skim-line": 520.0,
    # only the pink cylinder moves: 50 + 50
    "pink-only": 100.0,
    # r1 at (50,0): o1 to G1 (sqrt(3400) + 30), then from G1 o2 to G2 (sqrt(11600) + 40)
    "two-goals": math.sqrt(3400) + 30 + math.sqrt(11600) + 40,
}


@pytest.mark.parametrize("name", sorted(TINY))
def test_tiny_corpus(name: str) -> None:
    """Tests that exact finds each tiny instance's hand-computed optimum and the plan validates."""
    inst = load_instance(DOMAINS / "tiny" / f"{name}.yaml")
    result = solve(inst, "exact")
    assert result.status is Status.OPTIMAL
    assert result.cost is not None and result.steps is not None
    assert math.isclose(result.cost, TINY[name], rel_tol=1e-9)
    assert math.isclose(validate_steps(inst, result.steps).cost, TINY[name], rel_tol=1e-9)


def test_time_limit_gives_honest_status() -> None:
    """Tests that a node limit stops the search with feasible/unknown, never a false optimal."""
    inst = load_instance(SPEC_EXAMPLES / "ex08-f2.yaml")
    result = solve(inst, "exact", max_expanded=5)
    assert result.status in (Status.FEASIBLE, Status.UNKNOWN)
    assert result.stats["stopped"] == "node limit"
    full = solve(inst, "exact")
    if result.lower_bound is not None:
        assert full.cost is not None and result.lower_bound <= full.cost + 1e-9


def test_horizon_bounds_the_steps() -> None:
    """Tests that a horizon of 1 makes ex02 cost the skim (760), as ex02b shows."""
    inst = load_instance(SPEC_EXAMPLES / "ex02b-skim.yaml")
    assert solve(inst, "exact").cost == pytest.approx(760.0)
    assert solve(inst.with_overrides(horizon=3), "exact").cost < 760.0


@st.composite
def tiny_instances(draw: st.DrawFn) -> Instance:
    n = draw(st.integers(1, 4))
    mode = draw(st.sampled_from(["both", "single-only", "pair-only"]))
    combine = draw(st.sampled_from(["max", "sum"]))
    coord = st.integers(0, 300)
    objects = [
        {
            "id": f"o{i + 1}",
            "at": [draw(coord), draw(coord)],
            "mass": draw(st.sampled_from([1, 1, 1, 2])),
            "tags": [draw(st.sampled_from(["pink", "yellow"]))],
        }
        for i in range(n)
    ]
    goal = draw(
        st.sampled_from(
            [
                "forall o. at(o, G1)",
                "forall o. pink(o) -> at(o, G1)",
                f"num(G1) >= {min(n, 2)}",
                "exists o. at(o, G1)",
            ]
        )
    )
    return Instance.from_dict(
        {
            "mode": mode,
            "combine": combine,
            "tail_length": draw(st.sampled_from([50, 100, 150])),
            "capacity": {"solo": 1, "pair": 3},
            "costs": {"dock": draw(st.sampled_from([0, 25])), "split": draw(st.sampled_from([0, 10]))},
            "goals": [{"id": "G1", "at": [150, 150]}],
            "robots": [{"id": "r1", "at": "G1"}, {"id": "r2", "at": "G1"}],
            "objects": objects,
            "tags": ["pink", "yellow"],
            "goal": goal,
        },
        name="random-tiny",
    )


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(tiny_instances())
def test_exact_plans_validate(inst: Instance) -> None:
    """Tests that every plan exact returns on random tiny instances passes the validator at its cost."""
    result = solve(inst, "exact")
    assert result.status in (Status.OPTIMAL, Status.INFEASIBLE)
    if result.status is Status.OPTIMAL:
        assert result.steps is not None and result.cost is not None
        checked = validate_plan(inst, plan_from_json({"steps": plan_steps_to_ids(inst, result.steps)}))
        assert math.isclose(checked.cost, result.cost, rel_tol=1e-9, abs_tol=1e-9)

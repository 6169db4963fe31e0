"""Tests of mocct_smt.plan: a result cannot contradict its plan (SolveResult.__post_init__), and the JSON round trip."""

from __future__ import annotations

import json

import pytest

from mocct_smt import SolveResult, Status, load_instance, solve
from mocct_smt.plan import ops_from_ids, plan_from_json, result_to_json

TINY = "domains/tiny/two-solos-sum.yaml"


def _plan() -> SolveResult:
    return solve(load_instance(TINY), "exact", time_limit=60)


def test_a_result_with_a_plan_needs_its_steps_and_cost() -> None:
    """Tests that 'optimal' and 'feasible' without steps or a cost are refused."""
    for status in (Status.OPTIMAL, Status.FEASIBLE):
        with pytest.raises(ValueError, match="needs a plan"):
            SolveResult(status, None, None, None, "x", 3)
        with pytest.raises(ValueError, match="needs a plan"):
            SolveResult(status, (), None, None, "x", 3)


def test_a_result_without_a_plan_has_no_steps() -> None:
    """Tests that 'infeasible' and 'unknown' with steps or a cost are refused."""
    for status in (Status.INFEASIBLE, Status.UNKNOWN):
        with pytest.raises(ValueError, match="has no plan"):
            SolveResult(status, (), None, None, "x", 3)
        with pytest.raises(ValueError, match="has no plan"):
            SolveResult(status, None, 1.0, None, "x", 3)


def test_a_plan_longer_than_the_horizon_is_refused() -> None:
    """Tests that a plan of more steps than its horizon cannot be a result."""
    good = _plan()
    assert good.steps
    with pytest.raises(ValueError, match="more steps than the horizon"):
        SolveResult(Status.FEASIBLE, good.steps, good.cost, None, "x", len(good.steps) - 1)


def test_an_optimal_lower_bound_above_the_cost_is_refused() -> None:
    """Tests that an optimal result cannot claim a lower bound above its cost, and an infeasible one no bound at all."""
    with pytest.raises(ValueError, match="lower bound exceeds"):
        SolveResult(Status.OPTIMAL, (), 1.0, 2.0, "x", 1)
    SolveResult(Status.OPTIMAL, (), 1.0, 1.0, "x", 1)  # equal is fine
    with pytest.raises(ValueError, match="no lower bound"):
        SolveResult(Status.INFEASIBLE, None, None, 0.0, "x", 1)


def test_a_result_round_trips_through_its_json_plan() -> None:
    """Tests that result_to_json's document reads back (plan_from_json) to the same status, cost and steps."""
    inst = load_instance(TINY)
    res = _plan()
    doc = json.loads(json.dumps(result_to_json(inst, res)))
    back = plan_from_json(doc)
    assert back.status == res.status.value and back.engine == "exact" and back.declared_horizon == res.horizon
    assert back.declared_cost == pytest.approx(res.cost)
    assert ops_from_ids(inst, back.steps) == res.steps

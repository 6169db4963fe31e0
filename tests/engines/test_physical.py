"""Tests that reproduce the paper's Section 6.2.4 result on the shipped physical-experiment scenario."""

from __future__ import annotations

import pytest

from mocct_smt import Status, load_instance, solve, validate_steps

from ..conftest import DOMAINS

MODES = ("both", "pair-only", "single-only")


def fewest_steps(mode: str) -> tuple[int, float]:
    """The fewest steps of any plan in ``mode`` (proven by astar: none within one step less) and that plan's optimal cost."""
    path = DOMAINS / "paper" / f"physical-{mode}.yaml"
    for horizon in range(1, 8):
        inst = load_instance(path, horizon=horizon)
        result = solve(inst, "astar", time_limit=120)
        assert result.status in (Status.OPTIMAL, Status.INFEASIBLE), result.stats
        if result.status is Status.OPTIMAL:
            assert result.steps is not None and result.cost is not None
            # validated here too, not only inside solve()
            assert validate_steps(inst, result.steps).cost == pytest.approx(result.cost)
            return len(result.steps), result.cost
    raise AssertionError(f"no plan within 7 steps in {mode}")


def test_section_624_fewer_steps_with_both_unit_kinds() -> None:
    """Tests that the optimal plans need 2 steps in both, 3 in pair-only and 4 in single-only (paper: 2, 3, 4), each proven minimal and validated."""
    steps = {mode: fewest_steps(mode)[0] for mode in MODES}
    assert steps["both"] < steps["pair-only"] < steps["single-only"]
    assert steps == {"both": 2, "pair-only": 3, "single-only": 4}


@pytest.mark.parametrize(("mode", "n_steps"), [("both", 2), ("pair-only", 3), ("single-only", 4)])
def test_physical_plans_of_ons_validate(mode: str, n_steps: int) -> None:
    """Tests that ons (the paper's planner for the physical runs) plans every mode in 2, 3 and 4 steps as in the paper, and its plan validates."""
    inst = load_instance(DOMAINS / "paper" / f"physical-{mode}.yaml")
    result = solve(inst, "ons", time_limit=60)
    assert result.status is Status.FEASIBLE
    assert result.steps is not None
    assert validate_steps(inst, result.steps).cost == pytest.approx(result.cost)
    assert len(result.steps) == n_steps

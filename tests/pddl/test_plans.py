"""Tests of the map from sequential plans back to step plans."""

from __future__ import annotations

import math

import pytest

from mocct_smt import load_instance, solve, validate_steps
from mocct_smt.pddl.plans import group_steps
from mocct_smt.steps import Operation, apply_step, initial_state, unit_lengths

from ..conftest import SPEC_EXAMPLES, spec_example_names, spec_expected


def _serialise(inst, steps):  # type: ignore[no-untyped-def]
    """A step plan as a sequence of (operation, what the robots drive, step number)."""
    state = initial_state(inst)
    out: list[tuple[Operation, float, int]] = []
    for k, step in enumerate(steps, start=1):
        for op in step:
            out.append((op, sum(unit_lengths(inst, state, op)), k))
        state = apply_step(state, step)
    return out


# exact takes 10-25 s on the F2/F3 examples: those run with --runslow
EXAMPLES = [
    pytest.param(n, marks=pytest.mark.slow) if n in ("ex08-f2", "ex09-f3") else n
    for n in spec_example_names()
    if spec_expected()[n]["status"] != "infeasible"  # no plan to serialise
]


@pytest.mark.parametrize("name", EXAMPLES)
def test_every_step_plan_serialises_and_groups_back_at_the_same_cost(name: str) -> None:
    """Tests that exact's plan, serialised unit by unit, groups back into a valid plan of equal sum cost and no more steps."""
    inst = load_instance(SPEC_EXAMPLES / f"{name}.yaml")
    result = solve(inst, "exact")
    assert result.steps is not None
    # under combine: sum a plan costs the sum of its units' path lengths, however grouped
    inst_sum = inst.with_overrides(combine="sum")
    grouped = group_steps(inst_sum, _serialise(inst_sum, result.steps))
    assert len(grouped) <= len(result.steps)
    want = validate_steps(inst_sum, result.steps).cost
    assert math.isclose(validate_steps(inst_sum, grouped).cost, want, rel_tol=1e-9, abs_tol=1e-9)


def test_chained_units_go_to_separate_steps() -> None:
    """Tests that a unit whose source is the previous unit's destination opens a new step (no chaining)."""
    inst = load_instance(SPEC_EXAMPLES / "ex02-merge-then-tow.yaml", combine="sum")
    o1, o2, g1 = (inst.site_index[s] for s in ("o1", "o2", "G1"))
    seq = [
        (Operation((0,), (o2,), o2, g1), 0.0, 1),
        (Operation((1,), (g1,), g1, o1), 0.0, 1),
    ]
    state = initial_state(inst)
    paid = []
    for op, _, _ in seq:
        paid.append(sum(unit_lengths(inst, state, op)))
        state = apply_step(state, (op,))
    grouped = group_steps(inst, [(op, p, k) for (op, _, _), p, k in zip(seq, paid, (1, 2), strict=True)])
    assert [len(s) for s in grouped] == [1, 1]

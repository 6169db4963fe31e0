"""Tests of the independent plan validator: a valid plan and a family of broken variants."""

from __future__ import annotations

import math

import pytest

from mocct_smt.errors import PlanError
from mocct_smt.model import Instance
from mocct_smt.plan import PlanOp, plan_from_json
from mocct_smt.validate import validate_plan

BASE = {
    "combine": "max",
    "tail_length": 60,
    "goals": [{"id": "G1", "at": [0, 0]}],
    "robots": [{"id": "r1", "at": "G1"}, {"id": "r2", "at": "G1"}, {"id": "r3", "at": [0, 10]}],
    "pairs": [["r1", "r2"]],
    "objects": [
        {"id": "o1", "at": [300, 0]},
        {"id": "o2", "at": [300, 40]},
        {"id": "o3", "at": [300, -40]},
        {"id": "o4", "at": [340, 0]},
    ],
    "goal": "num(G1) >= 3",
}


def make(**patch: object) -> Instance:
    data = dict(BASE)
    data.update(patch)
    return Instance.from_dict(data, source="validator-test")


def op(robots: str, sources: str, to: str, anchor: str | None = None) -> PlanOp:
    src = tuple(sources.split(","))
    return PlanOp(tuple(robots.split("+")), src, anchor or src[0], to)


# r1 and r3 (from (0, 10)) merge o2 and o3 into o1 (r1 splits from r2), then r1 and r2 dock again
# and tow the merged bundle home.
VALID = [
    [op("r1", "o2", "o1"), op("r3", "o3", "o1")],
    [op("r1+r2", "o1", "G1")],
]


def test_valid_plan_and_its_cost() -> None:
    """Tests that the valid plan passes and its cost is recomputed from the instance."""
    inst = make()
    checked = validate_plan(inst, VALID)
    step1 = max(math.hypot(300, 40) + 40, math.hypot(300, 50) + 40)
    # step 2: r1 drives 300 from o1; r2 drives back from G1 to o1 first: 300 + 300
    step2 = max(0 + 300, 300 + 300)
    assert math.isclose(checked.cost, step1 + step2)
    assert checked.final.partner == (1, 0, 2)


BROKEN = [
    (
        "over pair capacity",
        [VALID[0], [op("r1+r2", "o1,o4", "G1")]],
        {"tail_length": 100},
        "step 2, unit r1+r2: mass 4 exceeds pair capacity 3",
    ),
    (
        "over solo capacity",
        [VALID[0], [op("r1", "o1", "G1")]],
        {},
        "step 2, unit r1: mass 3 exceeds solo capacity 1 of r1",
    ),
    (
        "out of reach",
        [[op("r1+r2", "o2,o3", "G1")]],
        {},
        "step 1, unit r1+r2: source o3 is 80 from anchor o2, beyond reach 60",
    ),
    (
        "robot used twice",
        [[op("r1", "o2", "o1"), op("r1", "o3", "o1")]],
        {},
        "step 1: robot r1 is in two units (r1 and r1)",
    ),
    (
        "source used twice",
        [[op("r1", "o2", "o1"), op("r3", "o2", "G1")]],
        {},
        "step 1: source o2 is used by two units (r1 and r3)",
    ),
    (
        "chained bundles",
        [[op("r1", "o2", "o1"), op("r3", "o1", "G1")]],
        {},
        "step 1, unit r1: destination o1 is a source of unit r3 in the same step (bundles do not chain)",
    ),
    (
        "pair never docked",
        [[op("r1+r3", "o1", "G1")]],
        {},
        "step 1, unit r1+r3: r1 and r3 were never docked to each other, and r1 is docked to r2 "
        "(a pair unit needs robots docked to each other, or both solo to dock)",
    ),
    (
        "solo op in pair-only",
        [[op("r1", "o2", "o1")]],
        {"mode": "pair-only", "robots": BASE["robots"][:2]},
        "step 1, unit r1: solo units are not allowed in pair-only mode",
    ),
    (
        "pair op in single-only",
        [[op("r1+r2", "o1", "G1")]],
        {"mode": "single-only"},
        "step 1, unit r1+r2: pair units are not allowed in single-only mode",
    ),
    (
        "goal not reached",
        [VALID[0]],
        {},
        "the goal is not satisfied after the last step: num(G1) >= 3",
    ),
    (
        "too many steps",
        VALID,
        {"horizon": 1},
        "the plan has 2 steps, more than the horizon 1",
    ),
    (
        "empty source",
        [VALID[0], [op("r1+r2", "o2", "G1")]],
        {},
        "step 2, unit r1+r2: source o2 holds no bundle",
    ),
    (
        "unknown robot",
        [[op("r9", "o2", "o1")]],
        {},
        "step 1, unit r9: unknown robot 'r9'",
    ),
    (
        "anchor not a source",
        [[op("r1+r2", "o1", "G1", anchor="o2")]],
        {},
        "step 1, unit r1+r2: anchor o2 is not among its sources",
    ),
    (
        "destination is a robot start site",
        [[op("r1", "o2", "r3")]],
        {},
        "step 1, unit r1: destination r3 is a robot start site; bundles go to object or goal sites",
    ),
    (
        "destination among the sources",
        [[op("r1+r2", "o1,o2", "o2")]],
        {"tail_length": 100},
        "step 1, unit r1+r2: destination o2 is one of its own sources",
    ),
    (
        "empty step",
        [[]],
        {},
        "step 1: no unit acts (a step needs at least one unit)",
    ),
]


@pytest.mark.parametrize(("label", "steps", "patch", "message"), BROKEN, ids=[b[0] for b in BROKEN])
def test_broken_variant_rejected(label: str, steps: list, patch: dict, message: str) -> None:
    """Tests that each broken variant of the valid plan is rejected with its own message."""
    inst = make(**patch)
    with pytest.raises(PlanError) as info:
        validate_plan(inst, steps)
    assert str(info.value) == message


def test_declared_cost_must_match() -> None:
    """Tests that a plan file declaring a wrong cost is rejected."""
    inst = make()
    doc = {
        "cost": 1.0,
        "steps": [
            [{"robots": list(o.robots), "from": list(o.sources), "anchor": o.anchor, "to": o.dest} for o in s]
            for s in VALID
        ],
    }
    with pytest.raises(PlanError, match="declares cost 1.000000, but its steps cost"):
        validate_plan(inst, plan_from_json(doc))


def test_declared_flags_checked() -> None:
    """Tests that a dock flag contradicting the state is rejected."""
    inst = make()
    doc = {"steps": [[{"robots": ["r1", "r2"], "from": ["o1"], "anchor": "o1", "to": "G1", "dock": True}]]}
    with pytest.raises(PlanError, match="marked dock: true, but the robots were already docked"):
        validate_plan(inst, plan_from_json(doc))

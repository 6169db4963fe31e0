"""The crossing bound (mocct_smt/bounds/crossing.py): hand-computed values, and at most exact's optimum on the cooperative shape."""

from __future__ import annotations

import math
import random
from typing import Any

import pytest

from mocct_smt import Instance, Status, solve
from mocct_smt.bounds import obtain
from mocct_smt.engines.base import EngineOptions
from mocct_smt.engines.exact import run as run_exact
from mocct_smt.steps import initial_state


def _line(mass: float, combine: str, robot_at: Any = "G1") -> Instance:
    data = {
        "mode": "both", "combine": combine, "capacity": {"solo": 1, "pair": 3},
        "goals": [{"id": "G1", "at": [0, 0]}],
        "robots": [{"id": "r1", "at": robot_at}, {"id": "r2", "at": "G1"}],
        "objects": [{"id": "o1", "at": [100, 0], "mass": mass}],
        "goal": "forall o. at(o, G1)",
    }
    return Instance.from_dict(data)


@pytest.mark.parametrize(
    ("mass", "combine", "robot_at", "value"),
    [
        (1, "sum", "G1", 200.0),  # one solo crossing in, one out
        (2, "sum", "G1", 400.0),  # heavier than C1: a pair, two robots each way
        (2, "max", "G1", 200.0),  # the same walks over two robots
        (1, "sum", "o1", 100.0),  # a robot that starts beyond every level only comes in
    ],
)
def test_hand_computed_values(mass: float, combine: str, robot_at: Any, value: float) -> None:
    """Tests the bound on one object 100 from the goal against the walks worked out by hand (and exact's optimum)."""
    inst = _line(mass, combine, robot_at)
    bound = obtain(inst, "crossing")
    assert bound is not None
    assert math.isclose(bound(initial_state(inst)), value)
    opt = run_exact(inst, EngineOptions())
    assert opt.status is Status.OPTIMAL and opt.cost is not None and opt.cost >= value - 1e-9


def _cooperative(i: int) -> Instance:
    """A small instance of the cooperative shape: a cluster or two inside the tail's reach, heavy and light objects."""
    rng = random.Random(4200 + i)
    n = rng.choice([3, 4, 4])
    centres = [(rng.uniform(-300, 300), rng.uniform(-300, 300)) for _ in range(rng.choice([1, 2]))]
    objects = []
    for k in range(n):
        cx, cy = centres[k % len(centres)]
        mass = rng.choice([1, 1, 1, 2, 0.5])
        objects.append({"id": f"o{k + 1}", "at": [round(cx + rng.uniform(-45, 45), 1), round(cy + rng.uniform(-45, 45), 1)],
                        "mass": mass})
    robots = [{"id": f"r{j + 1}", "at": "G1" if rng.random() < 0.7 else [rng.uniform(-300, 300), rng.uniform(-300, 300)]}
              for j in range(2)]
    data = {"mode": "both", "combine": rng.choice(["max", "sum"]), "capacity": {"solo": 1, "pair": 3},
            "tail_length": 100, "goals": [{"id": "G1", "at": [0, 0]}], "robots": robots, "objects": objects,
            "goal": "forall o. at(o, G1)"}
    return Instance.from_dict(data, source=f"<cooperative {i}>")


@pytest.mark.parametrize("i", range(12))
def test_at_most_the_optimum_on_the_cooperative_shape(i: int) -> None:
    """Tests crossing(s0) <= the optimum (astar, cross-checked by exact where it ends) on small cooperative instances."""
    inst = _cooperative(i)
    bound = obtain(inst, "crossing")
    assert bound is not None
    value = bound(initial_state(inst))
    opt = solve(inst, "astar", max_expanded=100_000)  # (a count, not a time: the same on a loaded machine)
    assert opt.status is Status.OPTIMAL and opt.cost is not None
    assert value <= opt.cost + 1e-6
    if inst.n_objects <= 3:
        ref = run_exact(inst, EngineOptions())
        assert ref.cost is not None and math.isclose(ref.cost, opt.cost, rel_tol=1e-9)

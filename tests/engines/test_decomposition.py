"""Tests of operator decomposition (robot-by-robot steps) in the shared search core.

* the steps built robot by robot are exactly the joint steps of
  :func:`mocct_smt.steps.successors` (and, with the twin rule, the same up to
  the canonical key, at the same costs);
* the f value of intermediate nodes never exceeds the optimum through their
  partial step (brute force over every completion on tiny cases);
* decomposed ``astar`` finds smt's and the joint-product ``astar``'s optima
  on seeded instances with 3-5 robots and 3-5 objects (heterogeneous robots,
  robots docked at the start, both combines, all modes);
* the memory limit stops the search with an honest status.
"""

from __future__ import annotations

import math
import random
from typing import Any

import pytest

from mocct_smt import Instance, Status, solve, validate_steps
from mocct_smt.bounds import obtain
from mocct_smt.bounds.heuristic import astar_heuristic
from mocct_smt.deadline import Deadline
from mocct_smt.engines.base import EngineOptions
from mocct_smt.engines.decompose import (
    PartialStep,
    StepDecomposition,
    decomposed_successors,
    partial_h,
    robot_classes,
)
from mocct_smt.engines.exact import run as run_exact
from mocct_smt.engines.search import canonical_key
from mocct_smt.generate import F1, generate_instance
from mocct_smt.model import Combine
from mocct_smt.steps import State, initial_state, successors

from ._random import random_instance

MODES = ("both", "single-only", "pair-only")
COMBINES = ("max", "sum")
F3_SMALL = "0 < num(G2) < num(G1) & num(G3) == num(G1) - num(G2) - 1"


def many_robots_case(i: int) -> Instance:
    """The ``i``-th seeded instance with 3-5 robots and 3-5 objects.

    Combine, mode and goal form cycle with ``i``; odd seeds make the robots
    heterogeneous (tail lengths and solo capacities differ), every third seed
    docks the first two robots at the start.
    """
    combine = COMBINES[i % 2]
    mode = MODES[(i // 2) % 3]
    robots = 3 + (i // 6) % 3
    objects = 3 + (i // 3) % 3
    if mode == "pair-only" and robots % 2:
        robots += 1 if robots < 5 else -1
    if i % 5 == 4:
        data = generate_instance(3, robots, seed=i, side=200, goals=3, goal_at="random", mode=mode,
                                 combine=combine, goal=F3_SMALL)
    else:
        data = generate_instance(objects, robots, seed=i, side=200, mode=mode, combine=combine, goal=F1,
                                 tags=["pink", "yellow"])
    if i % 2:
        for k, r in enumerate(data["robots"]):
            r["tail_length"] = (60, 100, 80)[k % 3]
            r["solo_capacity"] = (1, 2)[k % 2]
        data["capacity"] = {"solo": 1, "pair": 3}
    if i % 3 == 0 and mode != "pair-only":
        data["pairs"] = [["r1", "r2"]]
    # short horizons keep smt and the joint product (the reference) fast
    data["horizon"] = 2 if robots >= 4 else 3
    return Instance.from_dict(data, source=f"<many robots {i}>")


def _walk(inst: Instance, rng: random.Random, steps: int) -> list[State]:
    """States on a random walk from the initial state."""
    s = initial_state(inst)
    out = [s]
    for _ in range(steps):
        succ = sorted(successors(inst, s))
        if not succ:
            break
        s = rng.choice(succ)
        out.append(s)
    return out


@pytest.mark.parametrize("i", range(24))
def test_decomposed_steps_are_the_joint_steps(i: int) -> None:
    """Tests that the steps built robot by robot equal the joint product's (states, cheapest costs), and with the twin rule equal it up to the canonical key."""
    inst = random_instance(i) if i < 12 else many_robots_case(i)
    key = canonical_key(inst)
    classes = robot_classes(inst)
    for s in _walk(inst, random.Random(i), 2):
        joint = successors(inst, s)
        plain = decomposed_successors(inst, s)
        assert set(plain) == set(joint)
        for nxt, (cost, _) in joint.items():
            assert math.isclose(plain[nxt][0], cost, abs_tol=1e-9)
        twin = decomposed_successors(inst, s, classes, symmetry=True)
        assert set(twin) <= set(joint)
        by_key: dict[Any, float] = {}
        for nxt, (cost, _) in joint.items():
            by_key[key(nxt)] = min(by_key.get(key(nxt), math.inf), cost)
        got: dict[Any, float] = {}
        for nxt, (cost, _) in twin.items():
            got[key(nxt)] = min(got.get(key(nxt), math.inf), cost)
        assert got.keys() == by_key.keys()
        for k, v in by_key.items():
            assert math.isclose(got[k], v, abs_tol=1e-9)


def test_twin_rule_removes_permutations() -> None:
    """Tests that four interchangeable robots at one site generate far fewer steps with the twin rule (and at least one per canonical successor)."""
    data = generate_instance(3, 4, seed=3, side=200)
    inst = Instance.from_dict(data)
    s = initial_state(inst)
    plain = decomposed_successors(inst, s)
    twin = decomposed_successors(inst, s, robot_classes(inst), symmetry=True)
    key = canonical_key(inst)
    assert {key(x) for x in twin} == {key(x) for x in plain}
    assert len(twin) < len(plain)


def _from_state(inst: Instance, s: State, steps_left: int) -> Instance:
    """The instance whose initial state is ``s``, with ``steps_left`` steps."""
    import dataclasses

    objects = tuple(dataclasses.replace(o, site=x) for o, x in zip(inst.objects, s.obj_site, strict=True))
    robots = tuple(dataclasses.replace(r, start=p) for r, p in zip(inst.robots, s.robot_pos, strict=True))
    return inst.replace(objects=objects, robots=robots, initial_partner=s.partner, horizon=steps_left,
                        horizon_auto=False)


def _completions(dec: StepDecomposition, p: PartialStep) -> list[PartialStep]:
    """Every complete step extending ``p``."""
    out, stack = [], [p]
    while stack:
        for c in dec.children(stack.pop()):
            (out if dec.complete(c) else stack).append(c)
    return out


@pytest.mark.parametrize("i", range(36))
def test_intermediate_nodes_admissible(i: int) -> None:
    """Tests that on random partial steps of tiny cases g + h of the intermediate node never exceeds the optimum through that partial step (brute force: every completion, then exact from its successor)."""
    inst = random_instance(i) if i < 24 else many_robots_case(i)
    inst = inst.replace(horizon=min(inst.horizon, 2), horizon_auto=False)
    rng = random.Random(1000 + i)
    h = astar_heuristic(inst)
    combine_max = inst.combine is Combine.MAX
    classes = robot_classes(inst)
    last = obtain(inst, "last_step")
    memo: dict[tuple[State, int], float] = {}

    def optimum_from(s: State, steps_left: int) -> float:
        k = (s, steps_left)
        if k not in memo:
            if inst.goal_test(s.obj_site):
                memo[k] = 0.0
            elif steps_left == 0:
                memo[k] = math.inf
            else:
                r = run_exact(_from_state(inst, s, steps_left), EngineOptions(Deadline.after(60)))
                assert r.status in (Status.OPTIMAL, Status.INFEASIBLE)
                memo[k] = r.cost if r.cost is not None else math.inf
        return memo[k]

    checked = 0
    for s in _walk(inst, rng, 1)[: inst.horizon]:
        left = inst.horizon - (0 if s == initial_state(inst) else 1)
        if left <= 0:
            continue
        hb = h(s)
        for symmetry in (False, True):
            dec = StepDecomposition(inst, s, classes, symmetry)
            # a random path of decisions: every intermediate node on it
            p = dec.root()
            while True:
                kids = [c for c in dec.children(p) if not dec.complete(c)]
                if not kids:
                    break
                p = rng.choice(kids)
                best = min(
                    (c.cost + optimum_from(c.state, left - 1) for c in _completions(dec, p)),
                    default=math.inf,
                )
                bound = partial_h(combine_max, p.cost, h(p.state), hb)
                assert bound <= best + 1e-6, (p, bound, best)
                if last is not None and left == 1:
                    # the plan's last step: the bound on the units still to commit
                    undecided = ((1 << inst.n_robots) - 1) & ~p.decided
                    lb = last(p.state, undecided, p.dst)
                    assert partial_h(combine_max, p.cost, lb, hb) <= best + 1e-6, (p, lb, best)
                checked += 1
    # (two robots in pair-only mode decide in one move: no intermediate node)
    assert checked > 0 or not (inst.mode.allows_solo or inst.n_robots >= 4)


def _same(a: Any, b: Any) -> None:
    assert a.status is b.status, (a.status, b.status)
    if a.cost is None:
        assert b.cost is None
    else:
        assert b.cost is not None
        assert math.isclose(a.cost, b.cost, rel_tol=1e-6, abs_tol=1e-6)


def _check_many_robots(i: int) -> None:
    inst = many_robots_case(i)
    od = solve(inst, "astar", time_limit=120)
    assert od.status in (Status.OPTIMAL, Status.INFEASIBLE)
    joint = solve(inst, "astar", decompose=False, time_limit=120)
    _same(od, joint)
    smt = solve(inst, "smt", time_limit=120)
    _same(od, smt)
    if od.steps is not None:
        assert od.cost is not None
        assert math.isclose(validate_steps(inst, od.steps).cost, od.cost, rel_tol=1e-9)
    assert solve(inst, "exact", time_limit=120).cost == pytest.approx(od.cost)


@pytest.mark.parametrize("i", range(12))
def test_many_robots_decomposed_astar_equals_smt_and_joint(i: int) -> None:
    """Tests that on seeded instances with 3-5 robots and 3-5 objects decomposed astar, joint-product astar, exact and smt find the same optimum (or all infeasible)."""
    _check_many_robots(i)


@pytest.mark.slow
@pytest.mark.parametrize("i", range(12, 40))
def test_many_robots_decomposed_astar_equals_smt_and_joint_slow(i: int) -> None:
    """Tests the same agreement on the remaining 28 of the 40 seeded many-robot instances."""
    _check_many_robots(i)


def test_memory_limit_stops_with_honest_status() -> None:
    """Tests that a memory limit below the process's size stops the solve at once (the heuristic's construction is under the limit too), or at the latest at the search's first expansion: 'memory limit', with the dive's plan (feasible, valid) or none (unknown), never 'optimal'."""
    inst = many_robots_case(6)
    res = solve(inst, "astar", memory_limit=1.0, time_limit=60)
    assert res.stats["stopped"] == "memory limit"
    # at most the bounded dive for an early incumbent, then the first expansion of the search
    assert res.stats["expanded"] <= res.stats.get("dive_expanded", 0) + 1
    if res.steps is None:
        assert res.status is Status.UNKNOWN
    else:
        assert res.status is Status.FEASIBLE
        assert res.cost is not None and res.lower_bound is not None and res.lower_bound <= res.cost
    joint = solve(inst, "exact", memory_limit=1.0, decompose=False, time_limit=60)
    assert joint.status is Status.UNKNOWN and joint.steps is None
    assert joint.stats["stopped"] == "memory limit"
    free = solve(inst, "astar", memory_limit=math.inf, time_limit=60)
    assert "stopped" not in free.stats


def test_non_boolean_decompose_is_refused() -> None:
    """Tests that exact refuses a decompose option that is not a boolean, naming it."""
    inst = random_instance(0)
    with pytest.raises(ValueError, match="decompose must be true or false"):
        solve(inst, "exact", decompose="no")

"""Tests of the ``astar`` engine: optimality against ``exact``, and its heuristic."""

from __future__ import annotations

import dataclasses
import math
import random

import pytest

from mocct_smt import Instance, Status, load_instance, solve, validate_steps
from mocct_smt.bounds.heuristic import astar_heuristic
from mocct_smt.bounds.requirements import site_requirements
from mocct_smt.bounds.steps_needed import steps_lower_bound
from mocct_smt.deadline import Deadline
from mocct_smt.engines.base import EngineOptions
from mocct_smt.engines.exact import run as run_exact
from mocct_smt.steps import State, initial_state, successors

from ..conftest import DOMAINS, SPEC_EXAMPLES, spec_example_names, spec_expected
from ._random import random_instance

EXPECTED = spec_expected()


@pytest.mark.parametrize("i", range(60))
def test_random_instances_astar_equals_exact(i: int) -> None:
    """Tests that on 60 seeded random instances (both combines, all modes, F1/F2/F3 forms) astar's optimum is exact's, and that basic and ons plans validate, cost no less, and exist where the goal is reachable."""
    inst = random_instance(i)
    ref = solve(inst, "exact")
    got = solve(inst, "astar")
    assert got.status is ref.status
    assert ref.status in (Status.OPTIMAL, Status.INFEASIBLE)
    if ref.status is Status.INFEASIBLE:
        assert got.steps is None
    else:
        assert ref.cost is not None and got.cost is not None and got.steps is not None
        assert math.isclose(got.cost, ref.cost, rel_tol=1e-9, abs_tol=1e-9)
        assert math.isclose(validate_steps(inst, got.steps).cost, ref.cost, rel_tol=1e-9, abs_tol=1e-9)
    for engine in ("basic", "ons"):
        res = solve(inst, engine)
        if ref.status is Status.OPTIMAL:
            assert ref.cost is not None
            assert res.status is Status.FEASIBLE, engine
            assert res.steps is not None and res.cost is not None
            assert validate_steps(inst, res.steps).cost >= ref.cost - 1e-9
        else:
            assert res.steps is None


@pytest.mark.parametrize("name", spec_example_names())
def test_spec_examples(name: str) -> None:
    """Tests that astar reproduces each SPEC example's independently computed optimum."""
    inst = load_instance(SPEC_EXAMPLES / f"{name}.yaml")
    result = solve(inst, "astar")
    want = EXPECTED[name]
    assert result.status.value == want["status"]
    if want["cost"] is None:
        assert result.steps is None
    else:
        assert result.cost is not None
        assert math.isclose(result.cost, want["cost"], rel_tol=1e-6)


def _from_state(inst: Instance, s: State, steps_left: int) -> Instance:
    """The instance whose initial state is ``s``, with ``steps_left`` steps."""
    objects = tuple(dataclasses.replace(o, site=x) for o, x in zip(inst.objects, s.obj_site, strict=True))
    robots = tuple(dataclasses.replace(r, start=p) for r, p in zip(inst.robots, s.robot_pos, strict=True))
    return inst.replace(
        objects=objects, robots=robots, initial_partner=s.partner, horizon=steps_left, horizon_auto=False
    )


def _random_states(inst: Instance, rng: random.Random, count: int) -> list[tuple[State, int]]:
    """States met on random walks from the initial state, with their depth."""
    out: list[tuple[State, int]] = []
    for _ in range(count):
        s, t = initial_state(inst), 0
        for _ in range(rng.randrange(0, inst.horizon)):
            succ = sorted(successors(inst, s).items())
            if not succ:
                break
            s, t = rng.choice(succ)[0], t + 1
        out.append((s, t))
    return out


@pytest.mark.parametrize("i", range(0, 60, 3))
def test_heuristic_admissible_and_consistent(i: int) -> None:
    """Tests that on random states h(s) <= the true optimal cost-to-go computed by exact, that h(s) <= c + h(s') on every step, and that the step bound never exceeds the true number of steps needed."""
    inst = random_instance(i)
    h = astar_heuristic(inst)
    need = steps_lower_bound(inst)
    rng = random.Random(i)
    for s, t in _random_states(inst, rng, 4):
        left = inst.horizon - t
        if left < 1:
            continue
        true = run_exact(_from_state(inst, s, left), EngineOptions())
        if true.status is Status.OPTIMAL:
            assert true.cost is not None and true.steps is not None
            assert h(s) <= true.cost + 1e-9
            assert need(s) <= len(true.steps)
        for nxt, (cost, _) in successors(inst, s).items():
            assert h(s) <= cost + h(nxt) + 1e-9


def test_heuristic_on_the_initial_state_of_fig1() -> None:
    """Tests that h at the start of fig1 is at most its optimum and positive (the goal is false there)."""
    inst = load_instance(DOMAINS / "paper" / "fig1.yaml")
    opt = solve(inst, "astar")
    assert opt.status is Status.OPTIMAL and opt.cost is not None
    h0 = astar_heuristic(inst)(initial_state(inst))
    assert 0 < h0 <= opt.cost + 1e-9


def test_site_requirements_read_with_polarity() -> None:
    """Tests that at, !at, &, | and -> give the expected necessary sites, and that comparisons give none."""
    base = random_instance(0).replace
    inst = random_instance(0)
    g1 = inst.site_index["G1"]
    o1, o2 = inst.object_index["o1"], inst.object_index["o2"]
    from mocct_smt.goals import parse_goal

    def req(text: str) -> dict[int, frozenset[int]]:
        goal = parse_goal(text, inst.goal_vocabulary)
        r = site_requirements(base(goal=goal, goal_text=text))
        assert not r.impossible
        return r.allowed

    assert req("at(o1, G1) & at(o2, o3)") == {o1: frozenset({g1}), o2: frozenset({inst.site_index["o3"]})}
    assert req("at(o1, G1) | at(o1, o2)") == {o1: frozenset({g1, inst.site_index["o2"]})}
    assert req("at(o1, G1) | at(o2, G1)") == {}
    assert req("!at(o1, o1)") == {o1: frozenset(inst.bundle_sites) - {inst.site_index["o1"]}}
    assert req("!(at(o1, G1) -> at(o2, G1))")[o1] == frozenset({g1})
    assert req("num(G1) == 3") == {}
    goal = parse_goal("at(o1, G1) & at(o1, o2)", inst.goal_vocabulary)
    assert site_requirements(base(goal=goal, goal_text="x")).impossible


def test_unsatisfiable_goal_is_infeasible_without_search() -> None:
    """Tests that a goal whose necessary sites contradict is proven infeasible with no expansion."""
    inst = random_instance(0)
    from mocct_smt.engines import get_engine
    from mocct_smt.engines.base import EngineOptions
    from mocct_smt.goals import parse_goal

    goal = parse_goal("at(o1, G1) & at(o1, o2)", inst.goal_vocabulary)
    false = inst.replace(goal=goal, goal_text="at(o1, G1) & at(o1, o2)")
    # the engine itself (api.solve answers such a goal before any engine: tests/test_api.py)
    result = get_engine("astar")(false, EngineOptions(Deadline.after(60)))
    assert result.status is Status.INFEASIBLE
    assert result.stats["expanded"] == 0
    assert solve(false, "astar").stats["proof"] == "no goal state"


def test_time_limit_returns_honest_status() -> None:
    """Tests that at a node limit astar returns a feasible plan with a lower bound below its cost, or unknown."""
    inst = random_instance(12)
    result = solve(inst, "astar", max_expanded=3)
    assert result.status in (Status.FEASIBLE, Status.UNKNOWN)
    assert result.stats["stopped"] == "node limit"
    if result.status is Status.FEASIBLE:
        assert result.lower_bound is not None and result.cost is not None
        assert result.lower_bound <= result.cost


@pytest.mark.parametrize("i", range(0, 60, 6))
@pytest.mark.parametrize("horizon", [1, 2])
def test_short_horizons_agree_with_exact(i: int, horizon: int) -> None:
    """Tests that with a short horizon (where the step bound prunes) astar and exact agree on status and cost."""
    inst = random_instance(i).with_overrides(horizon=horizon)
    ref, got = solve(inst, "exact"), solve(inst, "astar")
    assert got.status is ref.status
    if ref.cost is not None:
        assert got.cost is not None and math.isclose(got.cost, ref.cost, rel_tol=1e-9, abs_tol=1e-9)


@pytest.mark.parametrize("combine", ["max", "sum"])
@pytest.mark.parametrize("mode", ["both", "pair-only"])
def test_walk_and_pair_bounds_admissible_on_figure5_setting(combine: str, mode: str) -> None:
    """Tests that in the Figure 5 setting (where the walk bound applies) h(s) <= the optimal cost-to-go from random states, h(s) <= c + h(s') on every step, and h is tight enough to be positive at the start."""
    from mocct_smt.bounds import obtain
    from mocct_smt.generate import generate_instance

    for seed in range(2):
        inst = Instance.from_dict(generate_instance(3, 2, seed, combine=combine, mode=mode))
        assert obtain(inst, "walk") is not None
        h = astar_heuristic(inst)
        assert h(initial_state(inst)) > 0
        rng = random.Random(seed)
        for s, t in _random_states(inst, rng, 3):
            left = inst.horizon - t
            if left < 1:
                continue
            true = run_exact(_from_state(inst, s, left), EngineOptions())
            if true.status is Status.OPTIMAL:
                assert true.cost is not None
                assert h(s) <= true.cost + 1e-9
            for nxt, (cost, _) in successors(inst, s).items():
                assert h(s) <= cost + h(nxt) + 1e-9

"""Tests of the paper's planners ``basic`` (Algorithm 1) and ``ons`` (Section 5.2)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mocct_smt import Instance, Status, load_instance, solve, validate_steps
from mocct_smt.bounds.requirements import goal_named_sites
from mocct_smt.engines.paper import (
    _assign,
    _assign_scipy,
    _assign_small,
    _prefixes,
    paper_heuristic,
    paper_successors,
)
from mocct_smt.generate import generate_instance
from mocct_smt.steps import apply_step, bundle_masses, initial_state, step_cost, successors

from ..conftest import DOMAINS

# Figure 4 of the paper: o1 is the anchor; o5, o4, o3, o2 are ever farther.
FIG4 = {
    "capacity": {"solo": 1, "pair": 5},
    "tail_length": 100,
    "goals": [{"id": "G1", "at": [0, 0]}],
    "robots": [{"id": "r1", "at": "G1"}, {"id": "r2", "at": "G1"}],
    "objects": [
        {"id": "o1", "at": [300, 300]},
        {"id": "o2", "at": [380, 300]},
        {"id": "o3", "at": [360, 340]},
        {"id": "o4", "at": [330, 310]},
        {"id": "o5", "at": [310, 300]},
    ],
    "goal": "forall o. at(o, G1)",
}


def test_skim_prefixes_follow_figure4() -> None:
    """Tests that skim sets are the distance-ordered prefixes [o1], [o1,o5], [o1,o5,o4], ... of Figure 4."""
    inst = Instance.from_dict(FIG4)
    s = initial_state(inst)
    masses = bundle_masses(inst, s.obj_site)
    ix = inst.site_index
    pres = _prefixes(inst, ix["o1"], sorted(masses), masses, 100.0)
    names = [sorted(inst.site_ids[x] for x in p) for p in pres]
    assert names == [
        ["o1"],
        ["o1", "o5"],
        ["o1", "o4", "o5"],
        ["o1", "o3", "o4", "o5"],
        ["o1", "o2", "o3", "o4", "o5"],
    ]


def test_prefixes_stop_at_capacity() -> None:
    """Tests that the prefix stops at the first neighbour exceeding C2 (here C2 = 3: three sites)."""
    inst = Instance.from_dict({**FIG4, "capacity": {"solo": 1, "pair": 3}})
    s = initial_state(inst)
    masses = bundle_masses(inst, s.obj_site)
    pres = _prefixes(inst, inst.site_index["o1"], sorted(masses), masses, 100.0)
    assert [len(p) for p in pres] == [1, 2, 3]


def test_ons_keeps_only_the_largest_prefix() -> None:
    """Tests that ons's pair steps gather, per destination, the largest prefix that can go there, while basic's also include the smaller ones."""
    inst = Instance.from_dict(FIG4).with_overrides(mode="pair-only")
    s = initial_state(inst)
    ix = inst.site_index
    o1, g1 = ix["o1"], ix["G1"]
    masses = bundle_masses(inst, s.obj_site)
    prefixes = _prefixes(inst, o1, sorted(masses), masses, 100.0)

    def skims(largest: bool) -> dict[int, set[tuple[int, ...]]]:
        out: dict[int, set[tuple[int, ...]]] = {}
        for _, _, step in paper_successors(inst, largest_only=largest, all_dests=False)(s):
            for op in step:
                if op.anchor == o1:
                    out.setdefault(op.dest, set()).add(op.sources)
        return out

    ons, basic = skims(True), skims(False)
    assert ons[g1] == {prefixes[-1]}  # all five to the goal
    assert {len(x) for x in basic[g1]} == {1, 2, 3, 4, 5}
    for dest, sets in ons.items():
        # a skim set cannot hold its destination: the largest prefix before it
        want = next(p for p in reversed(prefixes) if dest not in p)
        assert sets == {want}, inst.site_ids[dest]
        assert want in basic[dest]
    assert len(ons) > 1  # merges too, onto sites outside the prefix


def test_paper_steps_are_steps_of_the_model() -> None:
    """Tests that every step basic generates is a valid step of the full model, at its cheapest-or-higher cost."""
    inst = Instance.from_dict(generate_instance(4, 3, seed=5, side=200))
    s = initial_state(inst)
    full = successors(inst, s)
    full_steps = {step for _, step in full.values()}
    n = 0
    for nxt, cost, step in paper_successors(inst, largest_only=False, all_dests=True)(s):
        n += 1
        assert step_cost(inst, s, step) == pytest.approx(cost)
        # the full model reaches the same objects' state no more expensively
        assert min(c for m, (c, _) in full.items() if m.obj_site == nxt.obj_site) <= cost + 1e-9
        assert step in full_steps or any(
            m.obj_site == nxt.obj_site for m in full
        )
    assert n > 0


def test_paper_heuristic_is_the_sum_of_goal_distances() -> None:
    """Tests that on objects at distinct sites both counts give the paper's sum of distances to the nearest goal (Section 5.1)."""
    inst = Instance.from_dict(FIG4)
    s = initial_state(inst)
    want = sum(inst.dist[x][inst.site_index["G1"]] for x in s.obj_site)
    assert paper_heuristic(inst)(s) == pytest.approx(want)
    assert paper_heuristic(inst, "objects")(s) == pytest.approx(want)


def test_paper_heuristic_counts_a_merged_bundle_once_per_site() -> None:
    """Tests that after a merge the site count charges the bundle once and the object count once per object."""
    inst = Instance.from_dict(FIG4)
    s = initial_state(inst)
    ix = inst.site_index
    o1, o2 = ix["o1"], ix["o2"]
    # o2's object merged onto o1's site
    merged = s._replace(obj_site=tuple(o1 if x == o2 else x for x in s.obj_site))
    dist = inst.dist
    g = ix["G1"]
    by_site = sum(dist[x][g] for x in set(merged.obj_site))
    assert paper_heuristic(inst)(merged) == pytest.approx(by_site)
    assert paper_heuristic(inst, "objects")(merged) == pytest.approx(by_site + dist[o1][g])
    with pytest.raises(ValueError, match="heuristic count must be 'sites' or 'objects', not 'bundles'"):
        paper_heuristic(inst, "bundles")


@pytest.mark.parametrize("engine", ["ons", "basic"])
def test_ten_objects_four_robots(engine: str) -> None:
    """Tests that ons and basic plan n = 10 objects with 4 robots (paper Section 6.3 size) and the plan validates."""
    inst = Instance.from_dict(generate_instance(10, 4, seed=3))
    result = solve(inst, engine, time_limit=60)
    assert result.status is Status.FEASIBLE
    assert result.steps is not None
    assert validate_steps(inst, result.steps).cost == pytest.approx(result.cost)


def test_fallback_to_every_destination() -> None:
    """Tests that when the goal needs a destination that is neither a goal, nor named, nor a merge, ons still finds a plan (tier 2)."""
    data = {
        "goals": [{"id": "G1", "at": [0, 0]}],
        "robots": [{"id": "r1", "at": "G1"}],
        "capacity": {"solo": 2, "pair": 3},
        "objects": [{"id": "o1", "at": [100, 0]}, {"id": "o2", "at": [200, 0]}],
        "goal": "num(o1) == 0 & num(G1) == 0",
    }
    inst = Instance.from_dict(data)
    assert goal_named_sites(inst) == frozenset({inst.site_index["o1"], inst.site_index["G1"]})
    # with merges, tier 1 already moves o1 onto o2
    merged = solve(inst, "ons")
    assert merged.status is Status.FEASIBLE and merged.stats["tier"] == 1
    assert merged.steps is not None
    assert validate_steps(inst, merged.steps).cost == pytest.approx(200.0)
    result = solve(inst, "ons", merge_sites=0)
    assert result.status is Status.FEASIBLE
    assert result.stats["tier"] == 2
    assert result.steps is not None
    assert validate_steps(inst, result.steps).cost == pytest.approx(200.0)


def test_paper_engines_reject_unknown_options() -> None:
    """Tests that a misspelt engine option is an error naming it, not silently ignored."""
    inst = Instance.from_dict(FIG4)
    with pytest.raises(ValueError, match="engine .ons. has no option .merge."):
        solve(inst, "ons", merge=1)


def test_infeasible_is_proven_only_on_the_full_model() -> None:
    """Tests that ons reports infeasible (tier 3, the full model exhausted) for a goal no plan reaches."""
    inst = load_instance(DOMAINS / "tiny" / "one-solo.yaml").with_overrides(mode="single-only")
    from mocct_smt.goals import parse_goal

    text = "num(G1) == 2"
    goal = parse_goal(text, inst.goal_vocabulary)
    result = solve(inst.replace(goal=goal, goal_text=text), "ons")
    assert result.status is Status.INFEASIBLE
    assert result.stats["tier"] == 3


def test_motions_merge_onto_the_two_nearest_sites() -> None:
    """Tests that ons/basic motions may merge a bundle onto the two nearest non-empty sites (either direction) that some unit can still tow from, no others, and that such steps are steps of the model."""
    data = {
        "capacity": {"solo": 1, "pair": 3},
        "tail_length": 10,
        "goals": [{"id": "G1", "at": [0, 0]}],
        "robots": [{"id": "r1", "at": "G1"}, {"id": "r2", "at": "G1"}],
        "objects": [
            {"id": "o1", "at": [100, 0]},
            {"id": "o2", "at": [200, 0]},
            {"id": "o3", "at": [300, 0]},
            {"id": "o4", "at": [400, 0]},
            {"id": "o5", "at": [530, 0], "mass": 3},
        ],
        "goal": "forall o. at(o, G1)",
    }
    inst = Instance.from_dict(data)
    ix = inst.site_index
    o1, o2, o3, o4, o5, g1 = (ix[k] for k in ("o1", "o2", "o3", "o4", "o5", "G1"))
    s = initial_state(inst)
    full = successors(inst, s)
    for largest_only in (False, True):
        moves = {
            (src, op.dest)
            for _, _, step in paper_successors(inst, largest_only=largest_only, all_dests=False)(s)
            for op in step
            for src in op.sources
        }
        merges = {(src, dest) for src, dest in moves if dest != g1}
        # o4: o3 and o2 (o5 is nearer than o2, but o5 + o4 = 4 exceeds C2 = 3)
        assert merges == {(o1, o2), (o1, o3), (o2, o1), (o2, o3), (o3, o2), (o3, o4), (o4, o3), (o4, o2)}
        assert {(x, g1) for x in (o1, o2, o3, o4, o5)} <= moves
        for nxt, cost, step in paper_successors(inst, largest_only=largest_only, all_dests=False)(s):
            assert nxt in full and cost == pytest.approx(step_cost(inst, s, step))


@pytest.mark.parametrize("n", [4, 5])
def test_ons_near_optimal_on_figure5_setting(n: int) -> None:
    """Tests that on the Figure 5 setting (seeds 0-9) ons plans validate and cost on average within 2% of astar's optimum (measured: 1.0003 at n = 4, 1.0000 at n = 5; the per-object heuristic gave 1.098 at n = 5)."""
    ratios = []
    for seed in range(10):
        inst = Instance.from_dict(generate_instance(n, 2, seed))
        opt, got = solve(inst, "astar"), solve(inst, "ons")
        assert opt.status is Status.OPTIMAL and opt.cost is not None
        assert got.status is Status.FEASIBLE and got.steps is not None and got.cost is not None
        assert validate_steps(inst, got.steps).cost == pytest.approx(got.cost)
        assert got.cost >= opt.cost - 1e-9
        ratios.append(got.cost / opt.cost)
    assert sum(ratios) / len(ratios) <= 1.02


def test_time_limit_stops_inside_one_huge_expansion() -> None:
    """Tests that --time-limit ends ons even while one expansion builds for much longer (50 objects, 10 robots, every merge site, a budget of a million steps per expansion), honestly reported."""
    inst = Instance.from_dict(generate_instance(50, 10, seed=0))
    result = solve(inst, "ons", time_limit=0.5, merge_sites=None, step_budget=10**6)
    # the search has no plan at its limit; the registry entry then hands out the direct plan
    assert (result.status is Status.UNKNOWN and result.steps is None) or result.stats.get("fallback") == "direct"
    assert result.stats["stopped"] == "time limit"
    assert result.stats["time_s"] < 5.0


def test_paper_heuristic_is_zero_where_the_goal_holds() -> None:
    """Tests that h is 0 on a configuration satisfying F even with objects left away from the goal (F2-like goals)."""
    inst = Instance.from_dict({**FIG4, "goal": "num(G1) >= 1"})
    s = initial_state(inst)
    g1, o1 = inst.site_index["G1"], inst.site_index["o1"]
    done = s._replace(obj_site=tuple(g1 if x == o1 else x for x in s.obj_site))
    for count in ("sites", "objects"):
        h = paper_heuristic(inst, count)
        assert h(done) == 0.0
        assert h(s) > 0.0


def _mixed_team(seed: int) -> dict:  # type: ignore[type-arg]
    """A random instance with robots of mixed tail lengths and capacities sharing sites, ties on a grid, overheads, maybe a docked start."""
    import random

    rng = random.Random(seed)
    data = generate_instance(rng.randint(3, 5), rng.randint(3, 4), seed)
    data["combine"] = rng.choice(["max", "sum"])
    spots = [[x, y] for x in range(0, 400, 100) for y in range(0, 400, 100) if [x, y] != [150, 150]]
    for o, at in zip(data["objects"], rng.sample(spots, len(data["objects"])), strict=False):
        o["at"] = at
    for r in data["robots"]:
        if rng.random() < 0.5:
            r["tail_length"] = rng.choice([50, 100, 200])
        if rng.random() < 0.3:
            r["solo_capacity"] = rng.choice([1, 2])
    if rng.random() < 0.5:
        data["costs"] = {"hook": rng.choice([0, 5]), "dock": rng.choice([0, 7]), "split": rng.choice([0, 3])}
    if rng.random() < 0.4:
        data["pairs"] = [["r1", "r2"]]
    return data


@pytest.mark.parametrize("seed", range(24))
def test_steps_built_unit_by_unit_are_steps_of_the_model(seed: int) -> None:
    """Tests that every step ons/basic build unit by unit is a step of the full model at the model's cost, along random walks: mixed robot classes on one site, grid ties, overheads, docked pairs, both combines."""
    import random

    rng = random.Random(seed + 1000)
    inst = Instance.from_dict(_mixed_team(seed))
    s = initial_state(inst)
    for _ in range(3):
        full = successors(inst, s)
        for all_dests in (False, True):
            succ = paper_successors(inst, largest_only=seed % 2 == 0, all_dests=all_dests)
            n = 0
            for nxt, cost, step in succ(s):
                n += 1
                assert nxt in full
                assert cost == pytest.approx(step_cost(inst, s, step))
                assert cost >= full[nxt][0] - 1e-9
            # every single-unit motion is a step of its own (the seeds)
            assert n > 0 or not full
        nexts = sorted(full)
        if not nexts:
            break
        s = rng.choice(nexts)  # a random next state of the full model


def test_steps_use_many_robots_at_once() -> None:
    """Tests that with 10 robots at the goal and 50 objects, one expansion builds steps where every robot acts (five pairs), never the joint product, and its cheapest step to each state is the model's."""
    inst = Instance.from_dict(generate_instance(50, 10, seed=2))
    s = initial_state(inst)
    out = list(paper_successors(inst, largest_only=True, all_dests=False)(s))
    assert 0 < len(out) <= 4000
    most = max(sum(len(op.robots) for op in step) for _, _, step in out)
    assert most == 10
    for nxt, cost, step in out:
        assert cost == pytest.approx(step_cost(inst, s, step))
        assert apply_step(s, step) == nxt


def test_assignment_without_an_all_finite_matching_is_dropped_not_a_crash() -> None:
    """Tests that ons plans when no solo robot can take every motion (scipy refuses such matrices): r1 alone can tow mass 2."""
    data = {
        "goals": [{"id": "G1", "at": [0, 0]}],
        "robots": [{"id": "r1", "at": "G1", "solo_capacity": 2}, {"id": "r2", "at": [5, 5]}],
        "objects": [{"id": "o1", "at": [0, 100], "mass": 2}, {"id": "o2", "at": [100, 0], "mass": 2}],
        "goal": "forall o. at(o, G1)",
        "mode": "single-only",
    }
    inst = Instance.from_dict(data)
    for engine in ("ons", "basic"):
        got = solve(inst, engine)
        assert got.status is Status.FEASIBLE and got.steps is not None
        assert validate_steps(inst, got.steps).cost == pytest.approx(solve(inst, "astar").cost)


def test_merge_sites_must_be_a_count() -> None:
    """Tests that merge_sites other than a whole number >= 0 or None is refused with the rule."""
    inst = Instance.from_dict(FIG4)
    with pytest.raises(ValueError, match="merge_sites must be a whole number >= 0 or None"):
        solve(inst, "ons", merge_sites=-1)


@pytest.mark.parametrize("engine", ["ons", "basic"])
def test_twenty_objects_six_robots(engine: str) -> None:
    """Tests that ons and basic plan 20 objects with 6 robots (issue 11; the joint-product expansion never finished one state) within a 10 s backstop, and the plan validates."""
    inst = Instance.from_dict(generate_instance(20, 6, seed=1))
    result = solve(inst, engine, time_limit=10)
    assert result.status is Status.FEASIBLE and result.steps is not None
    assert validate_steps(inst, result.steps).cost == pytest.approx(result.cost)
    assert result.stats["stopped"] == "finished"  # its search ran to the end, not to the limit


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("engine", ["ons", "basic"])
def test_fifty_objects_ten_robots(engine: str, seed: int) -> None:
    """Tests that ons and basic plan 50 objects with 10 robots within --time-limit 10 (issue 11's target), and the plan validates."""
    inst = Instance.from_dict(generate_instance(50, 10, seed=seed))
    result = solve(inst, engine, time_limit=10)
    assert result.status is Status.FEASIBLE and result.steps is not None
    assert validate_steps(inst, result.steps).cost == pytest.approx(result.cost)


@pytest.mark.parametrize("engine", ["basic", "ons"])
def test_a_limit_that_runs_out_before_the_first_tier_is_said(engine: str) -> None:
    """Tests that basic and ons, whose limit ran out before their first tier's search, say stopped: time limit
    themselves (ons once returned its fallback without a reason; issue 34, item 5)."""
    from mocct_smt.deadline import Deadline
    from mocct_smt.engines import EngineOptions, get_engine

    inst = Instance.from_dict(generate_instance(20, 2, 3))
    res = get_engine(engine)(inst, EngineOptions(Deadline.after(1e-6)))
    assert res.stats["stopped"] == "time limit"
    assert res.stats["fallback"] == "direct"


@settings(max_examples=500, deadline=None)
@given(
    rows=st.integers(1, 8), cols=st.integers(1, 8),
    entries=st.lists(st.one_of(st.integers(0, 6).map(float), st.floats(0, 100, allow_nan=False), st.just(math.inf)),
                     min_size=64, max_size=64),
)
def test_the_small_assignment_is_scipys_whenever_it_answers(rows: int, cols: int, entries: list[float]) -> None:
    """Tests that ons's assignment without scipy (_assign_small, a port of scipy's) gives scipy's pairs on
    small matrices, tall and wide: small whole entries make ties (robots at one site tie on every
    assignment), where another choice of equally cheap pairs would change ons's plans; infinite entries
    follow the rule of the test above."""
    cost = np.array(entries[: rows * cols]).reshape(rows, cols)
    want = _assign_scipy(cost)
    assert _assign_small(cost) == want
    finite = all(math.isfinite(cost[r, c]) for r, c in want)
    assert _assign(cost) == (want if finite else None)


def test_the_small_assignment_leaves_an_overflowing_matrix_to_scipy() -> None:
    """Tests that finite entries whose sum overflows (no finite stand-in for the infinite ones) go to scipy."""
    cost = np.array([[1e308, 1e308], [1e308, math.inf]])
    assert _assign_small(cost) is None
    assert _assign_small(np.array([[1.0, 2.0], [3.0, math.inf]])) == _assign_scipy(np.array([[1.0, 2.0], [3.0, math.inf]]))

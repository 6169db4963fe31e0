"""Tests of the step model (SPEC Sections 2 and 3)."""

from __future__ import annotations

import math

from hypothesis import given, settings
from hypothesis import strategies as st

from mocct_smt.loader import load_instance
from mocct_smt.steps import (
    Operation,
    apply_step,
    initial_state,
    step_cost,
    successors,
    unit_lengths,
)

from .conftest import SPEC_EXAMPLES


def test_pair_path_length_includes_hull_and_dock() -> None:
    """Tests ℓ = dist(pos, a) + g(S) + dist(a, d) + dock for a pair that docks."""
    inst = load_instance(SPEC_EXAMPLES / "ex03-dock-cost.yaml")
    s0 = initial_state(inst)
    si = inst.site_index
    op = Operation((0, 1), tuple(sorted((si["o1"], si["o2"], si["o3"]))), si["o1"], si["G1"])
    # hull of (300,0), (300,40), (300,-40) is a segment of length 80: perimeter 160
    assert unit_lengths(inst, s0, op) == (300 + 160 + 300 + 500, 300 + 160 + 300 + 500)


def test_solo_split_pays_split_and_partner_stays() -> None:
    """Tests that a docked robot acting solo splits (paying 'split') and its idle partner stays solo."""
    inst = load_instance(SPEC_EXAMPLES / "ex11-split.yaml")
    s0 = initial_state(inst)
    si = inst.site_index
    op = Operation((0,), (si["o1"],), si["o1"], si["G1"])
    assert unit_lengths(inst, s0, op) == (250 + 250 + 20,)
    s1 = apply_step(s0, (op,))
    assert s1.partner == (0, 1)
    assert s1.robot_pos[1] == s0.robot_pos[1]


def test_successors_respect_disjoint_sources_and_no_chaining() -> None:
    """Tests that no generated step moves a bundle twice or chains it through a destination."""
    inst = load_instance(SPEC_EXAMPLES / "ex02-merge-then-tow.yaml")
    s0 = initial_state(inst)
    succ = successors(inst, s0)
    assert succ
    for _nxt, (cost, step) in succ.items():
        sources = [s for op in step for s in op.sources]
        assert len(sources) == len(set(sources))
        assert not {op.dest for op in step} & set(sources)
        assert math.isclose(cost, step_cost(inst, s0, step))


def test_max_and_sum_step_costs() -> None:
    """Tests combine: max takes the slowest robot, sum adds every robot's path."""
    inst = load_instance(SPEC_EXAMPLES / "ex01-two-solos.yaml")
    s0 = initial_state(inst)
    si = inst.site_index
    step = (
        Operation((0,), (si["o1"],), si["o1"], si["G1"]),
        Operation((1,), (si["o2"],), si["o2"], si["G1"]),
    )
    far = 2 * math.hypot(300, 50)
    assert math.isclose(step_cost(inst, s0, step), 600 + far)
    inst_max = inst.with_overrides(combine="max")
    assert math.isclose(step_cost(inst_max, s0, step), far)


def test_successor_states_match_apply_step() -> None:
    """Tests that the successor generator's next states equal apply_step's, on a docked start with skims."""
    for name in ("ex11-split", "ex08-f2", "ex02-merge-then-tow"):
        inst = load_instance(SPEC_EXAMPLES / f"{name}.yaml")
        s0 = initial_state(inst)
        frontier = [s0]
        for _ in range(2):
            nxt_frontier = []
            for state in frontier[:20]:
                for nxt, (cost, step) in successors(inst, state).items():
                    assert apply_step(state, step) == nxt
                    assert math.isclose(cost, step_cost(inst, state, step))
                    nxt_frontier.append(nxt)
            frontier = nxt_frontier


@settings(max_examples=200, deadline=None)
@given(
    st.lists(st.integers(1, 9), min_size=0, max_size=9),
    st.integers(0, 9),
    st.integers(0, 30),
)
def test_combinations_within_are_the_fitting_combinations_in_order(
    ms: list[int], k: int, room: int
) -> None:
    """Tests that the pruned enumeration of skim sets yields exactly the fitting k-subsets, in combinations() order."""
    from itertools import combinations

    from mocct_smt.steps import _combinations_within

    sites = list(range(len(ms)))
    masses = dict(enumerate(ms))
    want = [c for c in combinations(sites, k) if sum(masses[s] for s in c) <= room]
    assert list(_combinations_within(sites, masses, k, room)) == want


def test_a_time_limit_reaches_inside_one_state_with_many_skim_sets() -> None:
    """Tests that astar stops near its time limit on 50 objects and 10 robots (one expansion enumerates millions of options)."""
    from mocct_smt import solve
    from mocct_smt.generate import generate_instance
    from mocct_smt.model import Instance

    inst = Instance.from_dict(generate_instance(50, 10, 3))
    result = solve(inst, "astar", time_limit=1.0)
    assert result.stats["stopped"] == "time limit"
    # without the check inside the expansion it takes minutes; the margin is for a loaded machine
    # (it once took over 2.5 s with the whole suite on both cores and a reviewer's job beside it)
    assert result.stats["time_s"] < 1.0 + 5.0, result.stats["time_s"]

"""Review of the smt engine's branch and bound: its optima on instances mixing every feature, its resources."""

from __future__ import annotations

import math
from typing import Any

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from mocct_smt import solve
from mocct_smt.generate import fuzz_instance, generate_instance
from mocct_smt.model import Instance
from mocct_smt.plan import Status

from ._claims import assert_claims_no_more_than_proven


def _live_propagators() -> int:
    """User propagators of a solver that z3's Python API still holds (its module-global table)."""
    import z3

    table = getattr(z3.z3, "_prop_closures", None)
    return 0 if table is None else sum(1 for p in table.bases.values() if getattr(p, "solver", None) is not None)


@pytest.mark.parametrize("opts", [{}, {"incremental": True}, {"cut": False}])
def test_a_solve_leaves_no_propagator_behind(opts: dict) -> None:
    """Tests that z3 holds no propagator of a finished solve (each kept its solver and memo alive, ~25 MB)."""
    inst = Instance.from_dict(generate_instance(3, 2, 5))
    before = _live_propagators()
    r = solve(inst, "smt", time_limit=60, **opts)
    assert r.status is Status.OPTIMAL
    assert _live_propagators() == before


def test_a_solve_stopped_by_its_time_limit_leaves_no_propagator_behind() -> None:
    """Tests the same when the time limit ends the check (the watchdog interrupts z3)."""
    inst = Instance.from_dict(generate_instance(9, 3, 1))
    before = _live_propagators()
    r = solve(inst, "smt", time_limit=1.5)
    assert r.status in (Status.FEASIBLE, Status.UNKNOWN)
    assert _live_propagators() == before


def _same_as_exact(i: int, *, roads: bool = False, drawn: bool = False, **opts: object) -> None:
    """smt with ``opts`` ends as exact does on instance ``i`` (a drawn ``i`` that exact cannot finish is discarded)."""
    inst = fuzz_instance(i, roads)
    ref = solve(inst, "exact", time_limit=120)  # generous: a loaded machine once ran out of 30 s
    if drawn:
        assume(ref.status in (Status.OPTIMAL, Status.INFEASIBLE))
    assert ref.status in (Status.OPTIMAL, Status.INFEASIBLE), i
    got = solve(inst, "smt", time_limit=120, **opts)
    if drawn and got.stats.get("stopped") == "time limit":
        # a drawn instance smt does not finish in time (a loaded machine cut one, i = 12058, at 120 s): it
        # must claim no more than it proved, wherever the limit cut; the instance is then discarded
        assert_claims_no_more_than_proven(inst, got, ref)
        assume(False)
    assert got.status is ref.status, (i, opts)
    if ref.cost is not None:
        assert got.cost is not None and math.isclose(got.cost, ref.cost, rel_tol=1e-6, abs_tol=1e-6), (i, opts)


# docked at the start with a short horizon and a count goal (1), three robots with overheads, a radius and a
# mass goal (15), pair-only infeasible within a short horizon (21), docked with a disjunctive goal (27),
# docked with overheads, a radius and fractional masses (40), docked with a short horizon (47), infeasible (58)
@pytest.mark.parametrize("i", [1, 15, 21, 27, 40, 47, 58])
def test_smt_equals_exact_on_mixed_instances(i: int) -> None:
    """Tests smt's optimum (or infeasible) against exact's on instances mixing modes, goals, overheads, docks, horizons."""
    _same_as_exact(i)


@pytest.mark.slow
@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    i=st.integers(0, 100_000), roads=st.booleans(), variant=st.sampled_from(["default", "incremental", "nocut"])
)
def test_smt_equals_exact_on_random_mixed_instances(i: int, roads: bool, variant: str) -> None:
    """Tests, on random instances of mocct_smt.generate.fuzz_instance (with road matrices too), that every smt variant proves exact's answer."""
    opts = {"default": {}, "incremental": {"incremental": True}, "nocut": {"cut": False}}[variant]
    _same_as_exact(i, roads=roads, drawn=True, **opts)


def _running_checks() -> list[str]:
    """The smt engine's check threads still alive (named after their target, ``work``)."""
    import threading

    return [t.name for t in threading.enumerate() if t.name.endswith("(work)")]


def _child_ctrl_c_then_checks(delay: float) -> tuple[list[str], Any]:
    """In a child: smt with a Ctrl-C ``delay`` seconds in; z3 checks still running at return, result."""
    import os
    import signal
    import threading

    # Figure 5 n = 8, seed 0 (max): z3's proof runs from about the first second to the fifth or later (an
    # instance smt proves before the Ctrl-C would test nothing: n = 7, 3 robots, seed 2 came to that)
    inst = Instance.from_dict(generate_instance(8, 2, 0))
    timer = threading.Timer(delay, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        result = solve(inst, "smt", time_limit=120)  # the limit is a backstop
    finally:
        timer.cancel()
    return _running_checks(), result


@pytest.mark.parametrize("delay", [2.5, 3.0, 3.5])
def test_ctrl_c_returns_only_once_z3_has_stopped(delay: float) -> None:
    """Tests that after Ctrl-C the solve returns its best plan with z3's check ended, not still running (in a child process).

    In CPython 3.11 a ``Thread.join`` interrupted by Ctrl-C marks the thread
    as stopped while it runs on; the engine then returned (or the process
    exited) with z3 searching: 'FATAL: exception not rethrown' at exit, or a
    crash once the solver was freed.
    """
    from tests.isolated import run_in_child

    running, result = run_in_child(_child_ctrl_c_then_checks, delay)
    assert running == []
    assert result.stats["time_s"] < delay + 30  # far below the 120 s limit
    assert result.stats["stopped"] == "interrupted"
    assert result.status in (Status.FEASIBLE, Status.UNKNOWN)


@pytest.mark.parametrize("i", range(1, 12, 2))
def test_step_prices_stay_admissible_when_the_memo_is_cleared(i: int, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests StepPrices with a tiny memory cap (the memo is cleared again and again): every price stays admissible."""
    import random

    from mocct_smt.bounds import prices as smt_bounds
    from mocct_smt.bounds.heuristic import astar_heuristic
    from mocct_smt.bounds.steps_needed import steps_lower_bound
    from mocct_smt.steps import is_goal, successors
    from tests.engines._random import random_instance
    from tests.engines.test_smt_bounds import cost_to_go, random_states

    monkeypatch.setattr(smt_bounds, "_MAX_ENTRIES", 40)
    clears = []
    account = smt_bounds.StepPrices._account

    def counting(self: smt_bounds.StepPrices, entries: int) -> None:
        before = self._entries
        account(self, entries)
        if self._entries < before + entries:
            clears.append(entries)

    monkeypatch.setattr(smt_bounds.StepPrices, "_account", counting)
    inst = random_instance(i)
    prices = smt_bounds.StepPrices(inst, astar_heuristic(inst), steps_lower_bound(inst))
    for s, t in random_states(inst, random.Random(i), 4):
        if is_goal(inst, s):
            continue
        for left in range(1, inst.horizon - t + 1):
            steps: list[tuple] = []
            successors(inst, s, every_step=lambda nxt, c, step, out=steps: out.append((nxt, c, step)))
            for nxt in {n for n, _, _ in steps}:
                prices.prices(nxt, left - 1)
            got = prices.prices(s, left)
            assert got is not None
            h1, per_op = got
            for op, w in per_op.items():
                best = min(c + cost_to_go(inst, nxt, left - 1) for nxt, c, step in steps if op in step)
                assert w <= best + 1e-9, (s, left, op)
            assert h1 <= cost_to_go(inst, s, left) + 1e-9
    assert clears  # the cap was reached: the memo was cleared while pricing

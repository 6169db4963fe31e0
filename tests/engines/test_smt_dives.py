"""Review of the smt engine's dives and proof by the bound: their time, their soundness, their statistics."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from mocct_smt import solve
from mocct_smt.bounds import heuristic
from mocct_smt.bounds import prices as step_prices
from mocct_smt.bounds.heuristic import astar_heuristic
from mocct_smt.bounds.prices import StepPrices
from mocct_smt.bounds.steps_needed import steps_lower_bound
from mocct_smt.deadline import Deadline
from mocct_smt.engines import smt_bounds
from mocct_smt.engines.smt import _dive, _stalled
from mocct_smt.errors import DeadlineReached
from mocct_smt.generate import fuzz_instance, generate_instance
from mocct_smt.model import Instance
from mocct_smt.plan import Status
from mocct_smt.steps import State, initial_state, is_goal

from ._claims import assert_claims_no_more_than_proven

#: seconds each heuristic call sleeps in the slow-heuristic tests: the initial state of
#: generate_instance(6, 2, 1) has 782 next states, so one expansion takes about 4 s
SLOW_H = 0.005
#: the next states of that initial state: an expansion that ran to its end priced them all
NEXT_STATES = 782


def _slow(h: Callable[[State], float], calls: list[int] | None = None) -> Callable[[State], float]:
    """``h``, each call taking SLOW_H seconds (as the walk bound does on 15 objects: 40,000 next states, 70 s), counted in ``calls``."""

    def slow(s: State) -> float:
        if calls is not None:
            calls.append(1)
        time.sleep(SLOW_H)
        return h(s)

    return slow


def _six_objects() -> Instance:
    return Instance.from_dict(generate_instance(6, 2, 1))


def test_pricing_a_state_stops_at_the_deadline_while_it_prices_the_next_states() -> None:
    """Tests that StepPrices' pricing raises DeadlineReached at its deadline inside the next states' heuristic, not after it.

    The expansion keeps the steps; each next state's heuristic is computed
    when the pricing first asks for it (the dives' lazily), each after a look
    at the deadline.
    """
    inst = _six_objects()
    calls: list[int] = []
    prices = StepPrices(inst, _slow(astar_heuristic(inst), calls), steps_lower_bound(inst), deadline=Deadline.after(0.3))
    s0 = initial_state(inst)
    with pytest.raises(DeadlineReached):
        prices.h1(s0, inst.horizon)
    assert 0 < len(calls) < NEXT_STATES  # cut short inside the loop, not after pricing every next state
    assert (s0, inst.horizon) not in prices._prices  # a pricing cut short keeps no price


def test_the_dives_keep_to_their_own_time_without_a_time_limit() -> None:
    """Tests that the dives end near dive_seconds with no time limit, even inside one expansion
    (a dive on 15 objects and 2 robots took 70 s, and with --time-limit 5 the solve took 38 s)."""
    inst = _six_objects()
    calls: list[int] = []
    h = _slow(astar_heuristic(inst), calls)
    prices = StepPrices(inst, h, steps_lower_bound(inst))
    before = prices.guard
    best, lower, info = _dive(inst, prices, 0.0, 0.3, Deadline(), True, None)
    assert 0 < len(calls) < NEXT_STATES  # the first expansion was cut short at dive_seconds
    assert best is None and info["trials"] == 1
    # the dives' time does not outlive them: the propagator keeps the deadline it had, with no time limit
    assert prices.guard is before and prices.guard.at is None


def test_a_solve_keeps_its_time_limit_when_one_expansion_is_slow(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests solve(..., 'smt', time_limit) through the dives with a slow heuristic: it ends on time, honestly."""
    fast = heuristic.astar_heuristic
    calls: list[int] = []
    monkeypatch.setattr(heuristic, "astar_heuristic", lambda inst, core="python": _slow(fast(inst, core), calls))
    r = solve(_six_objects(), "smt", time_limit=1.5)
    assert len(calls) < 2 * NEXT_STATES  # not two whole expansions: each stopped at the limit
    assert r.stats["time_s"] < 30
    assert r.status in (Status.FEASIBLE, Status.UNKNOWN) and r.stats["stopped"] == "time limit"


def _count_clears(monkeypatch: pytest.MonkeyPatch, memo: int, entries: int) -> list[int]:
    """Caps StepPrices' memo at ``memo`` states and ``entries`` entries; the list grows at every clear."""
    monkeypatch.setattr(step_prices, "_MAX_MEMO", memo)
    monkeypatch.setattr(smt_bounds, "_MAX_MEMO", memo)
    monkeypatch.setattr(step_prices, "_MAX_ENTRIES", entries)
    clears: list[int] = []
    account = StepPrices._account

    def counting(self: StepPrices, added: int) -> None:
        before = self._entries
        account(self, added)
        if self._entries < before + added:
            clears.append(added)

    monkeypatch.setattr(StepPrices, "_account", counting)
    return clears


def _agrees_with_exact(inst: Instance, cut_ok: bool = False, **opts: object) -> bool:
    """smt (dives, proof by the bound) against exact: the same status and optimum, a lower bound at most
    the optimum, and a proof by the bound that claims no scaled optimum. False when exact cannot finish,
    and (``cut_ok``: a drawn instance) when smt's limit cut it, after checking it claims no more than it proved."""
    ref = solve(inst, "exact", time_limit=120)
    if ref.status not in (Status.OPTIMAL, Status.INFEASIBLE):
        return False
    got = solve(inst, "smt", time_limit=120, **opts)
    if cut_ok and got.stats.get("stopped") == "time limit":
        assert_claims_no_more_than_proven(inst, got, ref)
        return False
    assert got.status is ref.status, (inst.source, opts)
    if ref.cost is not None:
        assert got.cost is not None and math.isclose(got.cost, ref.cost, rel_tol=1e-6, abs_tol=1e-6), (inst.source, opts)
        assert got.lower_bound is not None and got.lower_bound <= ref.cost * (1 + 1e-9) + 1e-9, (inst.source, opts)
        assert got.stats["proof"] in ("bound", "search")
        # both questions of the export in every optimal result; equal only where z3 proved K (or K = 0)
        low, k = got.stats["scaled_lower_bound"], got.stats["scaled_cost"]
        assert 0 <= low <= k, (inst.source, opts)
        if got.stats["proof"] == "search" or got.steps == ():
            assert low == k, (inst.source, opts)
        if "dive" in got.stats:
            assert got.stats["dive"]["lower_bound"] <= ref.cost * (1 + 1e-9) + 1e-9
            assert got.stats["dive"].get("cost", math.inf) >= ref.cost * (1 - 1e-9) - 1e-9
    return True


# seeds of mocct_smt.generate.fuzz_instance: count and mass goals, short horizons, docked starts, overheads,
# zero-cost steps (robots starting on sites), a goal from the start (31), roads
FUZZ_SEEDS = [0, 1, 2, 5, 9, 15, 21, 27, 31, 40, 47, 58]


@pytest.mark.parametrize("i", FUZZ_SEEDS)
def test_dives_and_the_bound_proof_agree_with_exact(i: int) -> None:
    """Tests smt with its dives and close_gap against exact on mixed random instances (optimum, bound, proof)."""
    assert _agrees_with_exact(fuzz_instance(i)), i


@pytest.mark.parametrize("i", FUZZ_SEEDS[::2])
def test_dives_agree_with_exact_when_the_memo_is_cleared_mid_dive(i: int, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests the same with a memo of 7 states and 60 entries: the learned bounds are forgotten during every dive."""
    clears = _count_clears(monkeypatch, 7, 60)
    inst = fuzz_instance(i, roads=i % 4 == 0)
    assert _agrees_with_exact(inst)
    assert clears or is_goal(inst, initial_state(inst))  # a goal from the start: nothing to price


@pytest.mark.parametrize("i", range(0, 24, 2))
def test_dives_with_a_tiny_memo_give_plans_and_bounds_on_either_side_of_the_optimum(
    i: int, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Tests StepPrices.dive with the memo cleared mid-dive: each plan costs at least the optimum (by brute
    force), the initial state's price stays at most it, and a trial that meets the bound is optimal."""
    from mocct_smt.engines.smt import _meets
    from mocct_smt.validate import validate_steps
    from tests.engines._random import random_instance
    from tests.engines.test_smt_bounds import cost_to_go

    clears = _count_clears(monkeypatch, 5, 40)
    inst = random_instance(i)
    s0 = initial_state(inst)
    best = cost_to_go(inst, s0, inst.horizon)
    prices = StepPrices(inst, astar_heuristic(inst), steps_lower_bound(inst))
    incumbent = math.inf
    for _ in range(30):
        got = prices.dive(s0, inst.horizon, incumbent)
        if got is not None:
            plan, cost = got
            assert validate_steps(inst, plan).cost == pytest.approx(cost, rel=1e-9)
            assert cost >= best * (1 - 1e-9) - 1e-9 and cost <= incumbent  # equal: the initial state is a goal
            incumbent = cost
        root = prices.h1(s0, inst.horizon)
        assert root is not None and root <= best * (1 + 1e-9) + 1e-9
        if incumbent < math.inf and _meets(incumbent, root):
            assert math.isclose(incumbent, best, rel_tol=1e-6, abs_tol=1e-9)
    assert clears or is_goal(inst, s0)  # a goal from the start: nothing to price


def _one_step_of_eight() -> Instance:
    """Eight objects, two robots, one step: the initial state's price is inf (no plan within the horizon)."""
    return Instance.from_dict({**generate_instance(8, 2, 1), "horizon": 1})


def test_an_initial_state_priced_inf_is_infeasible_by_the_bound() -> None:
    """Tests that when the dives price the initial state inf, smt says infeasible at once (as exact does),
    rather than encoding it (and, at a time limit, an unknown with a lower bound of inf)."""
    inst = _one_step_of_eight()
    ref = solve(inst, "exact", time_limit=60)
    # the dives' own budget (1 s by default) is time: on a loaded machine it may end before they
    # price the root inf, so they get ample time here (they stop at once when they do)
    got = solve(inst, "smt", time_limit=60, dive_seconds=30)
    assert ref.status is got.status is Status.INFEASIBLE
    assert got.stats["proof"] == "bound" and got.stats["horizons"] == [] and "actions" not in got.stats
    off = solve(inst, "smt", time_limit=60, close_gap=False)
    assert off.status is Status.INFEASIBLE and off.stats["proof"] == "search"


def test_the_json_result_has_no_infinity(tmp_path: pytest.TempPathFactory) -> None:
    """Tests that `mocct-smt solve --json` writes strict JSON when a bound in the statistics is inf
    (the dives' lower bound was written as `Infinity`, which JSON parsers other than Python's reject)."""
    import json
    import subprocess
    import sys

    from mocct_smt.plan import result_to_json

    inst = _one_step_of_eight()
    r = solve(inst, "smt", time_limit=60, dive_seconds=30)  # ample: see the test above
    assert r.stats["dive"]["lower_bound"] == math.inf
    doc = result_to_json(inst, r)
    assert doc["stats"]["dive"]["lower_bound"] is None
    json.dumps(doc, allow_nan=False)
    path = tmp_path / "one-step.yaml"  # type: ignore[operator]
    import yaml

    path.write_text(yaml.safe_dump({**generate_instance(8, 2, 1), "horizon": 1}))
    out = subprocess.run(
        [str(Path(sys.executable).parent / "mocct-smt"), "solve", str(path), "--engine", "smt", "--time-limit", "60", "--json"],
        capture_output=True, text=True, timeout=120,
    )
    assert out.returncode == 3, out.stderr
    assert "Infinity" not in out.stdout

    def strict(name: str) -> None:
        raise ValueError(f"not JSON: {name}")

    assert json.loads(out.stdout, parse_constant=strict)["status"] == "infeasible"


@pytest.mark.slow
@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(i=st.integers(0, 100_000), roads=st.booleans(), memo=st.sampled_from([None, (7, 60), (3, 20), (50, 400)]))
def test_dives_and_the_bound_proof_agree_with_exact_on_random_instances(
    i: int, roads: bool, memo: tuple[int, int] | None, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Tests, on random instances of mocct_smt.generate.fuzz_instance, the dives and close_gap against exact,
    with the memo capped (cleared mid-dive) or not; an instance exact cannot finish is discarded."""
    with monkeypatch.context() as m:
        if memo is not None:
            m.setattr(step_prices, "_MAX_MEMO", memo[0])
            m.setattr(smt_bounds, "_MAX_MEMO", memo[0])
            m.setattr(step_prices, "_MAX_ENTRIES", memo[1])
        assume(_agrees_with_exact(fuzz_instance(i, roads), cut_ok=True))


def test_the_fallback_to_the_horizons_in_turn_keeps_the_dives_statistics(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that when the single check falls back to a fresh solve of the horizons in turn (which does not
    dive), the result still says the dives ran (stats.dive), and still proves exact's optimum."""
    import mocct_smt.engines.smt as smt

    monkeypatch.setattr(smt, "FIRST_PLAN_SECONDS", 0.001)  # every first check "finds no plan in time"
    monkeypatch.setattr(StepPrices, "dive", lambda self, s, left, cutoff=math.inf: None)  # dives find no plan
    inst = Instance.from_dict(generate_instance(4, 2, 0, combine="sum"))
    got = solve(inst, "smt", time_limit=120, warm_start="off", close_gap=False)
    ref = solve(inst, "exact", time_limit=120)
    assert "first_plan_fallback" in got.stats
    assert got.stats["dive"]["trials"] >= 1 and "cost" not in got.stats["dive"]
    assert got.status is ref.status is Status.OPTIMAL
    assert got.cost is not None and ref.cost is not None and math.isclose(got.cost, ref.cost, rel_tol=1e-6)


def test_the_dives_stall_when_their_bound_would_not_meet_the_incumbent_in_the_time_left() -> None:
    """Tests _stalled's rule: the bound's mean rate so far, over the time left, must reach the incumbent."""
    # risen 10 in 0.1 s (100 a second): 0.5 s left reach 950 + 50 = 1000, short of 1001, not of 999
    assert _stalled(940.0, 950.0, 1001.0, 0.1, 0.5)
    assert not _stalled(940.0, 950.0, 999.0, 0.1, 0.5)
    assert not _stalled(940.0, 950.0, 1001.0, 0.1, None)  # no time limit on the dives
    assert not _stalled(940.0, 950.0, None, 0.1, 0.5)  # no incumbent: the dives are its source
    assert not _stalled(940.0, 950.0, 1001.0, 0.0, 0.5)  # no time measured yet
    assert _stalled(950.0, 950.0, 951.0, 0.1, 10.0)  # a bound that has not risen never meets it
    assert not _stalled(950.0, 1001.0, 1001.0, 0.1, 0.0)  # met already (the dives stop for the proof)


@pytest.mark.parametrize(("n", "stalls"), [(6, False), (8, True)])
def test_stalled_dives_end_early_and_closing_dives_do_not(n: int, stalls: bool, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests the dives with stall (another source gives the incumbent) on Figure 5's setting under max, on a fake
    clock (each reading 10 µs later): at n = 6 they close the gap to the optimum and are not stopped; at n = 8
    the bound's rise would not reach it in their second, and they end after fewer trials, their bound still
    admissible (at most astar's optimum)."""
    from mocct_smt import deadline
    from mocct_smt.bounds import obtain

    tick = iter(range(10**9))
    monkeypatch.setattr(deadline, "clock", lambda: next(tick) * 1e-5)
    inst = Instance.from_dict(generate_instance(n, 2, 0, combine="max"))
    opt = solve(inst, "astar", time_limit=120).cost
    assert opt is not None
    runs = {}
    for stall in (False, True):
        h = obtain(inst, "astar", core="compiled")
        prices = obtain(inst, "prices", h=h, steps_needed=obtain(inst, "steps"), pricing="threshold", core="compiled")
        runs[stall] = _dive(inst, prices, h(initial_state(inst)), 1.0, Deadline(), True, opt, stall=stall)
    for _, lower, _ in runs.values():
        assert lower <= opt * (1 + 1e-9)
    (_, lower_off, off), (_, lower_on, on) = runs[False], runs[True]
    assert on.get("stalled", False) is stalls
    if stalls:
        assert on["trials"] < off["trials"] and lower_on <= lower_off
    else:
        assert on["trials"] == off["trials"] and lower_on == lower_off == pytest.approx(opt)


def test_a_proof_by_the_bound_loads_neither_z3_nor_ons() -> None:
    """Tests that smt imports z3 and its warm start's engine only when it needs them: a solve the dives prove
    by the bound (Figure 5's setting under sum) never loads them (their imports were a fifth of its CPU time)."""
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from mocct_smt import Instance, solve\n"
        "from mocct_smt.generate import generate_instance\n"
        "inst = Instance.from_dict(generate_instance(6, 2, 0, combine='sum'))\n"
        "r = solve(inst, 'smt', time_limit=120, dive_seconds=60)\n"  # ample: the dives end when they prove it
        "print(r.status.value, r.stats['proof'], r.cost)\n"
        "print(sorted(m for m in ('z3', 'mocct_smt.engines.paper', 'mocct_smt.engines.smt_bounds') if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, check=True)
    status, proof, cost = out.stdout.splitlines()[0].split()
    assert (status, proof) == ("optimal", "bound")
    inst = Instance.from_dict(generate_instance(6, 2, 0, combine="sum"))
    assert float(cost) == pytest.approx(solve(inst, "astar", time_limit=120).cost)
    assert out.stdout.splitlines()[1] == "[]"

"""Tests of the ``smt`` engine: optima equal to ``exact``'s, horizons, statuses."""

from __future__ import annotations

import math
from typing import Any

import pytest

from mocct_smt import deadline as deadline_module
from mocct_smt import solve
from mocct_smt.cli import main
from mocct_smt.engines.smt import CLOSE_TOLERANCE
from mocct_smt.generate import F1, F2, F3, generate_instance
from mocct_smt.loader import load_instance
from mocct_smt.model import Instance
from mocct_smt.plan import Status
from mocct_smt.validate import validate_steps
from tests.conftest import SPEC_EXAMPLES, spec_expected

from ._claims import assert_claims_no_more_than_proven

#: smt's options for z3's own search: no dive for a first plan, no proof by the bound
Z3_ONLY: dict[str, Any] = {"dive_seconds": 0, "close_gap": False}

MODES = ("both", "single-only", "pair-only")
COMBINES = ("max", "sum")


def random_case(seed: int, large: bool = False) -> dict[str, Any]:
    """A seeded small instance; the goal form, mode and combine cycle with the seed."""
    mode = MODES[seed % 3]
    combine = COMBINES[(seed // 3) % 2]
    form = ("F1", "F2", "F3")[(seed // 6) % 3]
    robots = 3 if (mode != "pair-only" and seed % 4 == 1) else 2
    # The fast suite keeps the paper's forms with counts that fit 2-4 objects
    # (F2 itself needs four objects at G1, F3 six); the larger
    # suite uses the paper's formulas verbatim, with five objects.
    if form == "F1":
        objects = (2 + seed % 2) if not large else 5
        goal, goals, tags = F1, 1, ["pink", "yellow"]
    elif form == "F2":
        objects = 3 if not large else 5
        goal = F2 if large else "count(o. pink(o) & at(o, G1)) >= 1 & num(G1) == 2"
        goals, tags = 1, ["pink", "yellow"]
    else:
        # with five objects F3 (1 + 2 + 3) is infeasible: the engines must agree on that too
        objects = 3 if not large else 5
        goal = F3 if large else "0 < num(G2) < num(G1) & num(G3) == num(G1) - num(G2) - 1"
        goals, tags = 3, None
    if large:
        robots = 3 if mode != "pair-only" else 2
    elif objects >= 4:
        robots = 2
    return generate_instance(
        objects, robots, seed, goals=goals, mode=mode, combine=combine, goal=goal, tags=tags
    )


def assert_same_optimum(data: dict[str, Any], reference: str = "exact", **options: Any) -> Any:
    """smt with ``options`` proves the optimum (or infeasibility) of ``reference``; smt's result."""
    inst = Instance.from_dict(data)
    smt = solve(inst, "smt", **options)
    exact = solve(inst, reference)
    assert smt.status == exact.status
    assert smt.status in (Status.OPTIMAL, Status.INFEASIBLE)
    if smt.status is Status.OPTIMAL:
        assert smt.steps is not None and exact.steps is not None
        assert smt.cost is not None and exact.cost is not None
        assert math.isclose(smt.cost, exact.cost, rel_tol=1e-6, abs_tol=1e-9)
        assert validate_steps(inst, smt.steps).cost == pytest.approx(smt.cost, rel=1e-9)
        validate_steps(inst, exact.steps)
        # the proven lower bound is below the plan, by at most the rounding slack
        # (z3's proof) or the float tolerance (a plan that met the bound)
        assert smt.lower_bound is not None
        slack = smt.stats["rounding_slack"] if smt.stats["proof"] == "search" else CLOSE_TOLERANCE * max(1.0, smt.cost)
        assert smt.cost - slack <= smt.lower_bound <= smt.cost
    return smt


@pytest.mark.parametrize("seed", range(60))
def test_same_optimum_as_exact(seed: int) -> None:
    """Tests that smt and exact report the same optimum (or both infeasible) on random cases."""
    assert_same_optimum(random_case(seed))


@pytest.mark.parametrize("seed", range(60))
def test_same_optimum_as_exact_by_z3_alone(seed: int) -> None:
    """Tests the same with z3's proof alone (no dives, no proof by the bound): every optimum is z3's unsat."""
    assert_same_optimum(random_case(seed), **Z3_ONLY)


#: option sets that reach the goal literal both ways: assumed at every check, asserted at the
#: last horizon only after the earlier ones were assumed (incremental), with and without the propagator
GOAL_WAYS: list[dict[str, Any]] = [
    {"bounds": "static", "goal_asserted": False, **Z3_ONLY},
    {"bounds": "static", "incremental": True, "warm_start": "off", **Z3_ONLY},
    {"incremental": True, "warm_start": "off", **Z3_ONLY},
    {"goal_asserted": False, **Z3_ONLY},
]


@pytest.mark.parametrize("seed", range(24))
def test_same_optimum_as_exact_with_the_goal_assumed_or_asserted(seed: int) -> None:
    """Tests that smt and exact agree whether the goal literal is assumed or, at the last horizon, asserted."""
    assert_same_optimum(random_case(seed), **GOAL_WAYS[seed % len(GOAL_WAYS)])


@pytest.mark.parametrize("seed", range(4))
def test_incremental_asserts_the_goal_of_the_last_horizon_only(seed: int) -> None:
    """Tests the horizons in turn against exact on Figure 5 n = 3, whose optima take two or three acting steps."""
    data = generate_instance(3, 2, seed, combine=COMBINES[seed % 2])
    exact = solve(Instance.from_dict(data), "exact")
    assert exact.steps is not None and len(exact.steps) >= 2
    assert_same_optimum(data, incremental=True, warm_start="off", **({"bounds": "static"} if seed < 2 else {}), **Z3_ONLY)


#: exact's expansions on the five-object cases: a count, not a time. exact does not finish most of them in
#: its 240 s backstop on a 2-core machine (seed 63: 20 000 expansions, 12 s of CPU, no plan yet; it cannot
#: prove the infeasible F3 ones), so the optimum is astar's, and exact is held to what it has proven by then.
EXACT_EXPANSIONS = 5_000
#: The cases smt does not prove within the suite's budget: seed 63 (both, sum, the paper's F2 verbatim,
#: three robots) had no proof after 68 s of CPU (astar: 7 s). smt gets a limit there, and is held to its claims.
SMT_PAST_THE_SUITE = (63,)
SMT_LIMIT_S = 30.0


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(60, 78))
def test_same_optimum_as_astar_larger_and_exact_never_contradicts_it(seed: int) -> None:
    """Tests that smt and astar (equal to exact on every smaller case of this suite) agree on five-object cases
    with up to three robots (on SMT_PAST_THE_SUITE, that smt cut by a limit claims no more than it proved),
    and that exact, cut at a count of expansions, agrees where it finished and otherwise claims no more than
    its search proved."""
    data = random_case(seed, large=True)
    inst = Instance.from_dict(data)
    if seed in SMT_PAST_THE_SUITE:
        ref = solve(inst, "astar")
        assert ref.status in (Status.OPTIMAL, Status.INFEASIBLE)
        assert_claims_no_more_than_proven(inst, solve(inst, "smt", time_limit=SMT_LIMIT_S), ref)
    else:
        ref = assert_same_optimum(data, reference="astar")
    assert_claims_no_more_than_proven(inst, solve(inst, "exact", max_expanded=EXACT_EXPANSIONS), ref)


SLOW_SPEC = ("ex08-f2", "ex09-f3")
CHEAP_SPEC = [n for n in sorted(spec_expected()) if n not in SLOW_SPEC]


@pytest.mark.parametrize("name", CHEAP_SPEC)
def test_spec_examples(name: str) -> None:
    """Tests that smt reproduces the SPEC's worked examples."""
    expected = spec_expected()[name]
    inst = load_instance(SPEC_EXAMPLES / f"{name}.yaml")
    result = solve(inst, "smt")
    assert result.status.value == expected["status"]
    if expected.get("cost") is not None:
        assert result.cost == pytest.approx(expected["cost"], rel=1e-6)
        assert result.steps is not None
        validate_steps(inst, result.steps)


@pytest.mark.slow
@pytest.mark.parametrize("name", SLOW_SPEC)
def test_spec_examples_slow(name: str) -> None:
    """Tests that smt proves the optima of the F2 and F3 examples."""
    expected = spec_expected()[name]
    result = solve(load_instance(SPEC_EXAMPLES / f"{name}.yaml"), "smt")
    assert result.status is Status.OPTIMAL
    assert result.cost == pytest.approx(expected["cost"], rel=1e-6)


def test_auto_goes_past_first_satisfiable_horizon() -> None:
    """Tests that horizon auto finds a 2-step optimum cheaper than the 1-step plan."""
    path = SPEC_EXAMPLES / "ex02-merge-then-tow.yaml"
    one = solve(load_instance(path, horizon=1), "smt")
    # z3's own search (no dive, no proof by the bound): what this test is about
    auto = solve(load_instance(path), "smt", incremental=True, warm_start="off", **Z3_ONLY)
    direct = solve(load_instance(path), "smt", **Z3_ONLY)
    assert one.status is Status.OPTIMAL and one.cost == pytest.approx(760.0)
    for res in (auto, direct):
        assert res.status is Status.OPTIMAL and res.cost == pytest.approx(642.6549190084311)
        assert res.steps is not None and len(res.steps) == 2
    # horizon 1 was satisfiable, yet the search went on and improved at horizon 2
    horizons = auto.stats["horizons"]
    assert horizons[0]["plans"] >= 1 and horizons[1]["plans"] >= 1
    # the default checks the full horizon once
    assert [h["horizon"] for h in direct.stats["horizons"]] == [direct.stats["horizon_reached"]]


@pytest.mark.parametrize("seed", range(6))
def test_warm_start_keeps_the_optimum_and_says_where_the_incumbent_came_from(seed: int) -> None:
    """Tests smt's warm start from ons: same optimum as without it and as astar, and its statistics."""
    from mocct_smt.generate import generate_instance

    inst = Instance.from_dict(generate_instance(4, 2, seed))  # combine: max, where it is on by default
    warm = solve(inst, "smt", time_limit=120, **Z3_ONLY)
    cold = solve(inst, "smt", time_limit=120, warm_start="off", **Z3_ONLY)
    ref = solve(inst, "astar", time_limit=120)
    assert warm.status is cold.status is ref.status is Status.OPTIMAL
    assert warm.cost == pytest.approx(ref.cost, rel=1e-6) and cold.cost == pytest.approx(ref.cost, rel=1e-6)
    info = warm.stats["warm_start"]
    assert info["engine"] == "ons" and info["cost"] >= ref.cost - 1e-6
    assert "warm_start" not in cold.stats
    summed = inst.with_overrides(combine="sum")
    assert "warm_start" not in solve(summed, "smt", time_limit=120, **Z3_ONLY).stats
    # without the propagator (no dives) the warm start is on under sum too, and keeps the optimum
    static = solve(summed, "smt", time_limit=120, bounds="static", **Z3_ONLY)
    assert static.stats["warm_start"]["engine"] == "ons" and static.status is Status.OPTIMAL
    assert static.cost == pytest.approx(solve(summed, "astar", time_limit=120).cost, rel=1e-6)


def test_warm_start_plan_longer_than_the_horizon_is_not_used(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that a warm-start plan is no incumbent when it has more steps than the horizon allows.

    Its cost (642.65, two steps) is below the optimum within one step (760):
    taken as the budget, it would make horizon 1 look infeasible.
    """
    import mocct_smt.engines.smt as smt

    path = SPEC_EXAMPLES / "ex02-merge-then-tow.yaml"
    two_steps = solve(load_instance(path), "smt")
    assert two_steps.steps is not None and len(two_steps.steps) == 2
    real = smt.get_engine
    asked: list[str] = []

    def lookup(name: str) -> Any:
        """The registry, with ons answering the two-step plan."""
        asked.append(name)
        return (lambda inst, opts: two_steps) if name == "ons" else real(name)

    monkeypatch.setattr(smt, "get_engine", lookup)  # smt runs ons through the registry lookup
    got = solve(load_instance(path, horizon=1), "smt", warm_start="on", **Z3_ONLY)
    assert asked == ["ons"] and "cost" not in got.stats["warm_start"]
    assert got.status is Status.OPTIMAL and got.cost == pytest.approx(760.0)


@pytest.mark.parametrize(("seed", "combine"), [(0, "max"), (1, "sum"), (2, "sum")])
def test_no_first_plan_at_the_bound_falls_back_to_the_horizons_in_turn(
    seed: int, combine: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Tests that when the single check finds no plan in its first seconds, the horizons in turn prove the optimum."""
    import mocct_smt.engines.smt as smt
    from mocct_smt.generate import generate_instance

    monkeypatch.setattr(smt, "FIRST_PLAN_SECONDS", 0.001)  # every first check "finds no plan in time"
    inst = Instance.from_dict(generate_instance(4, 2, seed, combine=combine))
    got = solve(inst, "smt", time_limit=120, warm_start="off", **Z3_ONLY)
    ref = solve(inst, "astar", time_limit=120)
    assert "first_plan_fallback" in got.stats
    assert [h["horizon"] for h in got.stats["horizons"]][:1] == [1]  # a fresh solve from horizon 1
    assert got.status is ref.status is Status.OPTIMAL
    assert got.cost == pytest.approx(ref.cost, rel=1e-6)


def test_model_cancelled_at_the_deadline_is_a_time_limit(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that a model whose evaluation z3 cancels (the watchdog fired as the check ended) ends as a time limit.

    Found by running a fuzz instance with a 60 s limit: a traceback from
    ``model.eval`` ("canceled") instead of the best plan so far. The second
    decode moves the engine's clock past the deadline (no sleep: a loaded
    machine reached the limit before the first plan) and raises as z3 does.
    """
    import time

    import z3

    from mocct_smt.encode import Encoding
    from mocct_smt.generate import generate_instance

    real = Encoding.decode
    calls = {"n": 0}
    late = {"by": 0.0}

    def clock() -> float:
        """The deadlines' clock (every deadline reads it), jumping past any deadline once the second decode asks."""
        return time.perf_counter() + late["by"]

    def late_decode(self: Encoding, is_true: Any) -> Any:
        calls["n"] += 1
        if calls["n"] == 1:
            return real(self, is_true)  # the first plan is kept
        late["by"] = 10_000.0  # past the limit: the watchdog has interrupted the context
        raise z3.Z3Exception(b"canceled")

    monkeypatch.setattr(Encoding, "decode", late_decode)
    monkeypatch.setattr(deadline_module, "clock", clock)
    inst = Instance.from_dict(generate_instance(5, 2, 1))
    got = solve(inst, "smt", time_limit=120, warm_start="off", **Z3_ONLY)
    assert calls["n"] == 2
    assert got.stats["stopped"] == "time limit"
    assert got.status is Status.FEASIBLE and got.steps is not None  # the first plan, validated


def solo_three() -> dict[str, Any]:
    return {
        "name": "solo-three",
        "mode": "single-only",
        "goals": [{"id": "G1", "at": [0, 0]}],
        "robots": [{"id": "r1", "at": "G1"}, {"id": "r2", "at": "G1"}],
        "objects": [
            {"id": "o1", "at": [100, 0]},
            {"id": "o2", "at": [0, 100]},
            {"id": "o3", "at": [-100, 0]},
        ],
        "goal": "forall o. at(o, G1)",
    }


def test_horizon_one_infeasible_auto_not() -> None:
    """Tests that two solo robots cannot gather three objects in one step, but can in two."""
    one = solve(Instance.from_dict({**solo_three(), "horizon": 1}), "smt")
    auto = solve(Instance.from_dict(solo_three()), "smt")
    exact = solve(Instance.from_dict(solo_three()), "exact")
    assert one.status is Status.INFEASIBLE
    assert auto.status is Status.OPTIMAL
    assert auto.cost == pytest.approx(exact.cost, rel=1e-6)
    assert auto.steps is not None and len(auto.steps) == 2


def write(tmp_path: Any, data: dict[str, Any]) -> str:
    import json

    p = tmp_path / "inst.json"
    p.write_text(json.dumps(data))
    return str(p)


def test_heavy_bundle_is_infeasible(tmp_path: Any, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a bundle heavier than every capacity gives infeasible and exit code 3."""
    data = solo_three()
    data["mode"] = "both"
    data["objects"][1]["mass"] = 5
    code = main(["solve", write(tmp_path, data), "--engine", "smt", "--json"])
    assert code == 3
    assert '"status": "infeasible"' in capsys.readouterr().out


def test_unsatisfiable_goal_is_infeasible(tmp_path: Any) -> None:
    """Tests that a goal no arrangement satisfies gives infeasible and exit code 3."""
    data = {**solo_three(), "mode": "both", "goal": "num(G1) == 2 & num(o1) == 2"}
    assert main(["solve", write(tmp_path, data), "--engine", "smt"]) == 3


def test_time_limit_is_honest() -> None:
    """Tests that at a time limit the result is feasible with a lower bound, or unknown."""
    inst = Instance.from_dict(generate_instance(7, 2, 3))
    result = solve(inst, "smt", time_limit=1.5)
    assert result.status in (Status.FEASIBLE, Status.UNKNOWN, Status.OPTIMAL)
    if result.status is Status.FEASIBLE:
        assert result.steps is not None and result.cost is not None
        validate_steps(inst, result.steps)
        assert result.lower_bound is not None and result.lower_bound <= result.cost
        assert result.stats["stopped"] == "time limit"


def _child_smt_with_ctrl_c(inst: Instance, delay: float) -> Any:
    """In a child: smt on ``inst`` with a Ctrl-C ``delay`` seconds in; the result."""
    import os
    import signal
    import threading

    timer = threading.Timer(delay, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        # the time limit is a backstop: Ctrl-C must stop the solve long before it
        return solve(inst, "smt", time_limit=120)
    finally:
        timer.cancel()


def test_ctrl_c_is_like_the_time_limit() -> None:
    """Tests that Ctrl-C stops the search promptly with an honest status (in a child process)."""
    from tests.isolated import run_in_child

    # n = 8, seed 0: smt's proof takes about a minute (the dives prove n = 7, seed 3 in a second)
    inst = Instance.from_dict(generate_instance(8, 2, 0))
    result = run_in_child(_child_smt_with_ctrl_c, inst, 1.5)
    assert result.stats["time_s"] < 1.5 + 30  # far below the 120 s limit
    assert result.stats["stopped"] == "interrupted"
    assert result.status in (Status.FEASIBLE, Status.UNKNOWN)
    if result.steps is not None:
        validate_steps(inst, result.steps)


def test_goal_true_initially() -> None:
    """Tests that a goal that already holds gives the empty plan at cost 0."""
    result = solve(Instance.from_dict({**solo_three(), "goal": "num(o1) == 1"}), "smt")
    assert result.status is Status.OPTIMAL and result.cost == 0.0 and result.steps == ()


def test_time_limit_reaches_inside_the_encoding_of_a_horizon() -> None:
    """Tests that the time limit holds while a large step is encoded (seconds of Python for 9 objects, 3 robots).

    Before, the deadline was only seen between z3 checks: a 5 s limit ran 10 s.
    """
    inst = Instance.from_dict(generate_instance(9, 3, 5))
    result = solve(inst, "smt", time_limit=0.5)
    # no plan of z3 by then; a plan of the dives (before the encoding) may come back as feasible
    assert result.status in (Status.UNKNOWN, Status.FEASIBLE)
    assert result.stats["stopped"] == "time limit"
    # before, the step's whole encoding ran (a 5 s limit took 10 s); generous for a loaded machine
    assert result.stats["time_s"] < 0.5 + 5.0, result.stats["time_s"]


def test_ctrl_c_during_the_dives_returns_the_best_plan_so_far(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that a Ctrl-C during the dives ends the solve as the time limit would: the dives' plan, feasible."""
    from mocct_smt.bounds.prices import StepPrices
    from mocct_smt.generate import generate_instance

    real = StepPrices.dive
    calls = {"n": 0}

    def interrupted(self: StepPrices, *args: Any, **kwargs: Any) -> Any:
        calls["n"] += 1
        if calls["n"] == 2:
            raise KeyboardInterrupt
        return real(self, *args, **kwargs)

    monkeypatch.setattr(StepPrices, "dive", interrupted)
    # a frozen clock: the dives' own time (a share of the limit) never runs out before the second dive, however
    # slow the machine (on the real clock, a first dive past that share left no second one to interrupt)
    monkeypatch.setattr(deadline_module, "clock", lambda: 0.0)
    inst = Instance.from_dict(generate_instance(6, 2, 0))  # combine max: the first dive finds a plan, not the optimum
    got = solve(inst, "smt", time_limit=120)
    ref = solve(inst, "astar", time_limit=120)
    assert calls["n"] == 2 and got.stats["stopped"] == "interrupted"
    assert got.status is Status.FEASIBLE and got.steps is not None and got.cost is not None
    assert ref.cost is not None and got.cost >= ref.cost - 1e-6
    assert got.lower_bound is not None and got.lower_bound <= ref.cost + 1e-6

"""The ``auto`` engine: the same optimum as astar, says which engine proved it, kills its children."""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

import psutil
import pytest

from mocct_smt import solve
from mocct_smt.cli import main
from mocct_smt.engines.auto import GRACE_SECONDS
from mocct_smt.generate import generate_instance
from mocct_smt.model import Instance
from tests.engines._random import random_instance


@pytest.mark.parametrize("i", range(36))
def test_auto_equals_astar_on_random_suite(i: int) -> None:
    """Tests that auto proves astar's optimum (or infeasibility) and names the engine that proved it."""
    inst = random_instance(i)
    astar = solve(inst, "astar")
    auto = solve(inst, "auto", time_limit=120)
    assert auto.engine == "auto"
    assert auto.status is astar.status
    # a goal with no goal state is answered before any engine runs (mocct_smt/api.py)
    assert auto.stats["proved_by"] in ("astar", "smt", "no goal state")
    if astar.cost is not None:
        assert auto.cost is not None and math.isclose(auto.cost, astar.cost, rel_tol=1e-6, abs_tol=1e-9)


@pytest.mark.parametrize(("seed", "combine"), [(0, "max"), (3, "sum")])
def test_race_of_astar_and_smt(seed: int, combine: str) -> None:
    """Tests the race itself (no in-process pass): the first proof wins, with the same optimum."""
    inst = Instance.from_dict(generate_instance(3, 2, seed, combine=combine))
    astar = solve(inst, "astar")
    auto = solve(inst, "auto", time_limit=120, quick=0.0, cores=2)
    assert auto.status.value == "optimal"
    assert auto.stats["proved_by"] in ("astar", "smt")
    assert set(auto.stats["engines"]) >= {"astar", "smt"} - {auto.stats["proved_by"]} | {auto.stats["proved_by"]}
    assert auto.cost is not None and astar.cost is not None
    assert math.isclose(auto.cost, astar.cost, rel_tol=1e-6)


def test_smt_alone_proves_the_quick_plan_optimal() -> None:
    """Tests that smt, given the quick pass's plan as upper bound, proves that plan optimal."""
    inst = Instance.from_dict(generate_instance(3, 2, 1))
    astar = solve(inst, "astar")
    # one expansion gives astar no proof; smt, started with its plan's cost (if any), finishes
    auto = solve(inst, "auto", time_limit=120, race=("smt",), cores=2, quick=0.0)
    assert auto.status.value == "optimal"
    assert auto.stats["proved_by"] == "smt"
    assert auto.cost is not None and astar.cost is not None
    assert math.isclose(auto.cost, astar.cost, rel_tol=1e-6)


def test_time_limit_kills_the_children() -> None:
    """Tests that at the time limit auto returns the best plan honestly and leaves no child running."""
    # far from provable in 4 s (astar proves n = 8 of this setting in seconds)
    inst = Instance.from_dict(generate_instance(12, 2, 0))
    r = solve(inst, "auto", time_limit=4.0, quick=0.5, cores=2)
    # at the limit, not at the 300 s the race would take; generous for a loaded machine (once 19.8 s)
    assert r.stats["time_s"] < 4.0 + GRACE_SECONDS + 30.0
    assert r.status.value in ("feasible", "unknown")
    assert r.stats["proved_by"] is None
    if r.cost is not None and r.lower_bound is not None:
        # a bound only where one was proven (astar's root heuristic may not finish in time)
        assert r.lower_bound <= r.cost
    # multiprocessing's own resource tracker may stay; no engine may (killed children are reaped:
    # waited for up to 30 s, however loaded the machine, not a fixed half second)
    end = time.monotonic() + 30
    while True:
        left = [
            c
            for c in psutil.Process().children(recursive=True)
            if c.is_running() and c.status() != psutil.STATUS_ZOMBIE and "resource_tracker" not in " ".join(c.cmdline())
        ]
        if not left or time.monotonic() > end:
            break
        time.sleep(0.2)
    assert left == []


def test_cli_default_engine_is_auto(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that solve without --engine runs auto and prints which engine proved the result."""
    path = tmp_path / "i.json"
    path.write_text(json.dumps(generate_instance(3, 2, 0)))
    assert main(["solve", str(path), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["engine"] == "auto" and doc["status"] == "optimal"
    assert doc["stats"]["proved_by"] == "astar"
    assert main(["solve", str(path)]) == 0
    assert "(engine auto, proved by astar)" in capsys.readouterr().out


def _child_race_with_ctrl_c() -> tuple[object, list[str]]:
    """In a child: the race on an instance astar cannot prove at once, a Ctrl-C 4 s in; result, processes left."""
    import os
    import signal
    import threading

    inst = Instance.from_dict(generate_instance(12, 2, 1))
    timer = threading.Timer(4.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        r = solve(inst, "auto", time_limit=120, quick=0.5, cores=2)
    finally:
        timer.cancel()
    end = time.monotonic() + 30
    while True:  # the killed helpers are reaped: generous on a loaded machine
        left = [
            " ".join(c.cmdline())
            for c in psutil.Process().children(recursive=True)
            if c.is_running() and c.status() != psutil.STATUS_ZOMBIE and "resource_tracker" not in " ".join(c.cmdline())
        ]
        if not left or time.monotonic() > end:
            return r, left
        time.sleep(0.2)


def test_ctrl_c_stops_the_race() -> None:
    """Tests that Ctrl-C during the race returns promptly, honestly, with no engine left running (in a child process: the signal never reaches the test run)."""
    from tests.isolated import run_in_child

    r, left = run_in_child(_child_race_with_ctrl_c)
    assert r.stats["time_s"] < 4.0 + 30.0  # far below the 120 s limit
    assert r.stats["stopped"] == "interrupted"
    assert r.status.value in ("feasible", "unknown")
    assert left == []


def test_stop_request_ends_astar_like_a_time_limit() -> None:
    """Tests that a stop request of EngineOptions.deadline, asked at every expansion, ends astar with its best plan and no proof (how auto stops it)."""
    from mocct_smt.deadline import Deadline
    from mocct_smt.engines import get_engine
    from mocct_smt.engines.base import EngineOptions
    from mocct_smt.validate import validate_steps

    inst = Instance.from_dict(generate_instance(6, 2, 0))
    asked = []

    def stop() -> bool:
        asked.append(1)
        return len(asked) > 50

    r = get_engine("astar")(inst, EngineOptions(Deadline.after(60, stop=stop)))
    assert r.stats["stopped"] == "stop requested"
    assert r.status.value in ("feasible", "unknown")
    full = get_engine("astar")(inst, EngineOptions(Deadline.after(60)))
    assert full.status.value == "optimal"
    # the stop came early: far fewer expansions than the proof needs (the dive for a first plan does not ask)
    assert len(asked) == 51 and r.stats["expanded"] < full.stats["expanded"] / 3
    if r.steps is not None:
        assert r.cost is not None and math.isclose(validate_steps(inst, r.steps).cost, r.cost, rel_tol=1e-9)


@pytest.mark.parametrize("cores", [1, 2])
def test_a_limit_that_runs_out_before_astar_searched_is_said(cores: int) -> None:
    """Tests that auto, whose limit ran out after its first plan and before astar searched (a 400-site file, a
    loaded machine), returns that plan saying stopped: time limit, itself, not 'ran to the end' (issue 34, item 5)."""
    from mocct_smt.deadline import Deadline
    from mocct_smt.engines import EngineOptions, engine_options, get_engine
    from mocct_smt.plan import Status

    inst = Instance.from_dict(generate_instance(20, 2, 3))
    res = get_engine("auto")(inst, EngineOptions(Deadline.after(1e-6), engine_options("auto", {"cores": cores})))
    assert res.status is Status.FEASIBLE and res.steps is not None
    assert res.stats["stopped"] == "time limit"


def test_a_gap_reached_through_a_helper_hands_over_its_plan(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that when --gap is reached during the race, astar stops and the helpers are asked for their best plans at
    once (outcome 'stop'), not awaited until the time limit (issue 34, item 4)."""
    from mocct_smt.engines import auto

    outcomes: list[str] = []
    done = auto._Helpers.main_done
    monkeypatch.setattr(auto._Helpers, "main_done", lambda self, outcome: (outcomes.append(outcome), done(self, outcome)))
    inst = Instance.from_dict(generate_instance(20, 2, 3))
    res = solve(inst, "auto", time_limit=600, gap=0.95, cores=2, quick=0.0)
    assert outcomes == ["stop"]
    assert res.stats["stopped"] == "gap"
    assert res.lower_bound is not None and res.cost is not None and (res.cost - res.lower_bound) / res.cost <= 0.95

"""Tests of the shared deadline (mocct_smt.deadline): one object decides "stop now" for every computation of a solve."""

from __future__ import annotations

import os
import signal
import threading
import time
from collections.abc import Callable
from typing import Any

import pytest

from mocct_smt import deadline as dl
from mocct_smt.api import solve
from mocct_smt.bounds import heuristic
from mocct_smt.deadline import Deadline, active, current
from mocct_smt.engines import get_engine
from mocct_smt.errors import DeadlineReached
from mocct_smt.generate import generate_instance
from mocct_smt.interrupt import _st, acknowledge, sigint_guard
from mocct_smt.model import Instance
from mocct_smt.plan import Status
from mocct_smt.steps import State

from .engines._random import routing_instance
from .isolated import run_in_child

Heuristic = Callable[[State], float]


def test_each_limit_raises_with_its_reason() -> None:
    """Tests that check() raises DeadlineReached naming the limit: a past instant, a stop request, a memory limit below the process's size."""
    with pytest.raises(DeadlineReached) as exc:
        Deadline(time.perf_counter() - 1).check()
    assert exc.value.reason == "time limit"
    with pytest.raises(DeadlineReached) as exc:
        Deadline(stop=lambda: True).check()
    assert exc.value.reason == "stop requested"
    with pytest.raises(DeadlineReached) as exc:
        Deadline(memory_mb=1.0).check()
    assert exc.value.reason == "memory limit"
    Deadline().check()  # no limit: never raises
    Deadline.after(3600).check()


def test_a_recorded_ctrl_c_stops_a_solve_deadline_in_other_threads() -> None:
    """Tests that a Ctrl-C recorded by the guard makes a solve's deadline say 'interrupted' in a thread that never sees the KeyboardInterrupt (z3's callbacks), while in the main thread (where the exception itself arrives) and outside a solve it says nothing."""
    solve_deadline = Deadline()
    seen: list[str | None] = []
    with sigint_guard():
        _st.event.set()  # as after a KeyboardInterrupt swallowed by a finalizer (no public setter: a real SIGINT would reach the test run)
        try:
            worker = threading.Thread(target=lambda: seen.extend([solve_deadline.reason(), dl.NEVER.reason()]))
            worker.start()
            worker.join()
            main = solve_deadline.reason()
        finally:
            acknowledge()  # the public way to clear it
    assert seen == ["interrupted", None]
    assert main is None


def test_an_active_deadline_is_never_looser_than_the_enclosing_one() -> None:
    """Tests that activating a later deadline inside an earlier one keeps the earlier instant, the smaller memory limit and both stop requests, and that the block's end restores the outer one."""
    outer = Deadline.after(10, memory_mb=500)
    with active(outer) as a:
        assert current() is a
        with active(Deadline.after(100, memory_mb=900, stop=lambda: False)) as b:
            assert b.at == a.at and b.memory_mb == 500 and b.stop is not None
        with active(Deadline.after(1)) as c:
            assert c.at is not None and a.at is not None and c.at < a.at
        assert current() is a
    assert current() is dl.NEVER


def test_a_share_is_a_fraction_of_the_time_left() -> None:
    """Tests that share(f, cap) ends within f of the time left, at most cap seconds, and that without a time limit it is the cap."""
    d = Deadline.after(100)
    s = d.share(0.1)
    assert s.at is not None and d.at is not None and s.at <= d.at - 80
    assert d.share(0.5, cap=1.0).at is not None
    assert Deadline().share(0.1, cap=2.0).at is not None
    assert Deadline().share(0.1).at is None


def test_the_deadline_is_active_inside_an_engine_and_gone_after() -> None:
    """Tests that api.solve makes a deadline active for the engine (the bounds ask it) and removes it afterwards."""
    seen: list[Deadline] = []
    inst = Instance.from_dict(generate_instance(2, 1, 0))
    real = heuristic.astar_heuristic

    def spy(i: Instance, **kwargs: Any) -> Heuristic:
        seen.append(current())
        return real(i, **kwargs)

    mp = pytest.MonkeyPatch()
    mp.setattr(heuristic, "astar_heuristic", spy)  # the catalog's builder, read at every obtain()
    try:
        res = solve(inst, "astar", time_limit=60)
    finally:
        mp.undo()
    assert res.status is Status.OPTIMAL
    assert seen and seen[0].at is not None and seen[0].interruptible
    assert current() is dl.NEVER


def _sigint_on_first_call(real: Callable[[Instance], Heuristic]) -> Callable[[Instance], Heuristic]:
    """``real``'s heuristic, except that its first call (the root) receives a Ctrl-C and keeps computing."""
    calls = [0]

    def wrap(inst: Instance, **kwargs: Any) -> Heuristic:
        h = real(inst, **kwargs)

        def h2(s: State) -> float:
            calls[0] += 1
            if calls[0] == 1:
                os.kill(os.getpid(), signal.SIGINT)
                end = time.perf_counter() + 30
                while time.perf_counter() < end:  # a root heuristic that would run on
                    time.sleep(0.001)
            return h(s)

        return h2

    return wrap


def _child_ctrl_c_in_the_root_heuristic(engine: str) -> object:
    """In a child: ``engine`` with a root heuristic that receives a Ctrl-C and would run on 30 s; the result."""
    wrapped = _sigint_on_first_call(heuristic.astar_heuristic)
    heuristic.astar_heuristic = wrapped  # type: ignore[assignment]  # every engine's, through the catalog
    inst = Instance.from_dict(generate_instance(4, 2, 0))
    return solve(inst, engine)


@pytest.mark.parametrize("engine", ["astar", "smt"])
def test_ctrl_c_in_the_root_heuristic_returns_a_result(engine: str) -> None:
    """Tests that a SIGINT while the root heuristic h(s0) runs ends the solve with a result ('unknown', stopped: interrupted), never a KeyboardInterrupt out of api.solve (in a child process)."""
    res = run_in_child(_child_ctrl_c_in_the_root_heuristic, engine)
    assert res.stats["time_s"] < 29  # not the 30 s the heuristic would take
    assert res.status is Status.UNKNOWN and res.steps is None
    assert res.stats["stopped"] == "interrupted"


def _child_solve_with_ctrl_c(inst: Instance, engine: str, delay: float) -> object:
    """In a child: ``engine`` on ``inst`` (no time limit), a Ctrl-C ``delay`` seconds into the engine's run.

    The engine is imported first: on a loaded machine z3's and scipy's imports alone took more
    than the delay, and the signal then landed in the import, not in the phase under test.
    """
    get_engine(engine)
    timer = threading.Timer(delay, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        return solve(inst, engine)
    finally:
        timer.cancel()


@pytest.mark.slow
def test_ctrl_c_during_a_real_root_heuristic_on_many_sites() -> None:
    """Tests that a SIGINT half a second into astar on a 20-customer routing instance (no time limit: the root's bound is the long part) returns a result, not a KeyboardInterrupt."""
    res = run_in_child(_child_solve_with_ctrl_c, routing_instance(20, 1), "astar", 0.5)
    assert res.stats["stopped"] == "interrupted"
    assert res.status in (Status.UNKNOWN, Status.FEASIBLE)


def test_ctrl_c_while_smt_builds_a_large_encoding_returns_a_result() -> None:
    """Tests that a SIGINT while smt enumerates the actions of 100 objects and 10 robots (once minutes and gigabytes before any check) returns a result with stopped 'interrupted', not only the word."""
    inst = Instance.from_dict(generate_instance(100, 10, 0))
    res = run_in_child(_child_solve_with_ctrl_c, inst, "smt", 1.5)
    assert res.stats["stopped"] == "interrupted"
    assert res.status in (Status.UNKNOWN, Status.FEASIBLE)


def test_smt_encoding_stops_at_the_memory_limit() -> None:
    """Tests that smt's encoding of 100 objects and 10 robots stops at a memory limit 30 MB above the process's size, with stopped 'memory limit' and an honest status."""
    inst = Instance.from_dict(generate_instance(100, 10, 0))
    res = solve(inst, "smt", memory_limit=dl.rss_mb() + 30, time_limit=120)
    assert res.stats["stopped"] == "memory limit"
    assert res.status in (Status.UNKNOWN, Status.FEASIBLE)


def _spin(steps: int = 10**9) -> int:
    """Pure-Python work that asks no deadline (a parser's inner loop)."""
    n = 0
    for _ in range(steps):
        n += 1
    return n


def test_preempting_stops_code_that_never_asks() -> None:
    """Tests that preempting raises DeadlineReached inside a loop that never asks the deadline, once its deadline is
    past (a deadline already past: at once), and puts SIGALRM's handler back (issue 34, item 3)."""
    before = signal.getsignal(signal.SIGALRM)
    with pytest.raises(DeadlineReached) as info, dl.preempting(Deadline(time.perf_counter() - 1.0)):
        _spin()
    assert info.value.reason == "time limit"
    assert signal.getsignal(signal.SIGALRM) is before
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)


def test_preempting_without_a_time_limit_changes_nothing() -> None:
    """Tests that a deadline without a time limit arms no timer."""
    with dl.preempting(Deadline(None)):
        assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
        assert _spin(1000) == 1000

"""Ctrl-C is never lost, whenever garbage collection runs (issue 10, item 6)."""

from __future__ import annotations

import gc
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
import yaml

from mocct_smt.api import solve
from mocct_smt.generate import generate_instance
from mocct_smt.interrupt import requested, sigint_guard
from mocct_smt.model import Instance
from mocct_smt.plan import Status
from mocct_smt.validate import validate_steps

ROOT = Path(__file__).resolve().parents[1]
CLI = [sys.executable, "-m", "mocct_smt.cli"]


def _sigint_default() -> None:
    """In the child: SIGINT as an interactive shell leaves it (a background job inherits it ignored)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _sigint_inside_a_finalizer() -> None:
    """Ctrl-C arriving while the main thread runs a finalizer: its KeyboardInterrupt is swallowed."""

    class Finalized:
        def __del__(self) -> None:
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)  # the handler runs here, inside __del__

    Finalized()  # dropped at once: __del__ runs now


def test_an_interrupt_swallowed_by_a_finalizer_is_raised_again() -> None:
    """Tests that a KeyboardInterrupt lost in ``__del__`` reaches the code that runs next."""
    with sigint_guard(), pytest.raises(KeyboardInterrupt):
        _sigint_inside_a_finalizer()
        assert requested()
        deadline = time.perf_counter() + 10
        while time.perf_counter() < deadline:  # without the guard, this loop runs to the end
            time.sleep(0.01)
    assert not requested()


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")
def test_without_the_guard_the_finalizer_swallows_it() -> None:
    """Tests the premise of the test above: Python's own handler loses this interrupt."""
    _sigint_inside_a_finalizer()
    time.sleep(0.1)  # no KeyboardInterrupt: it was printed as 'Exception ignored' and dropped


@pytest.fixture
def sigint_in_gc_after() -> Iterator[threading.Event]:
    """After the returned event is set, the next garbage collection sends SIGINT and swallows its exception."""
    armed = threading.Event()

    def callback(phase: str, info: dict) -> None:
        if phase == "start" and armed.is_set():
            armed.clear()
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)  # KeyboardInterrupt raised in the gc callback: printed and dropped

    gc.callbacks.append(callback)
    try:
        yield armed
    finally:
        gc.callbacks.remove(callback)


@pytest.mark.parametrize("engine", ["astar", "exact"])
def test_ctrl_c_lost_in_garbage_collection_still_stops_the_search(
    engine: str, sigint_in_gc_after: threading.Event
) -> None:
    """Tests that a search stops as interrupted when the SIGINT lands in a gc callback."""
    # an instance neither engine can finish in the second before the SIGINT
    # (astar proves n = 7 of this setting in about a second)
    inst = Instance.from_dict(generate_instance(12 if engine == "astar" else 7, 2, 3))
    timer = threading.Timer(1.0, sigint_in_gc_after.set)
    timer.start()
    try:
        result = solve(inst, engine, time_limit=60)  # the backstop: without the fix it ends here
    finally:
        timer.cancel()
    assert result.stats["stopped"] == "interrupted"
    assert result.status in (Status.FEASIBLE, Status.UNKNOWN)
    if result.steps is not None:
        validate_steps(inst, result.steps)


def test_a_second_ctrl_c_ends_the_process() -> None:
    """Tests that with hard_exit a second SIGINT kills the process, even if the first was ignored."""
    script = textwrap.dedent(
        """
        import time
        from mocct_smt.interrupt import sigint_guard
        with sigint_guard(hard_exit=True):
            end = time.time() + 60
            ready = False
            while time.time() < end:
                try:
                    if not ready:  # inside the try: a Ctrl-C right after it is caught
                        ready = True
                        print("ready", flush=True)
                    time.sleep(0.01)
                except KeyboardInterrupt:
                    print("first", flush=True)  # an engine that carries on
        print("not killed", flush=True)
        """
    )
    proc = subprocess.Popen(
        [sys.executable, "-c", script],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=ROOT,
        preexec_fn=_sigint_default,
    )
    assert proc.stdout is not None
    assert proc.stdout.readline().strip() == "ready"
    proc.send_signal(signal.SIGINT)
    assert proc.stdout.readline().strip() == "first"
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=30)
    assert proc.returncode == -signal.SIGINT
    assert "not killed" not in out
    assert err.strip() == "mocct-smt: interrupted again, stopping at once"


def test_cli_ctrl_c_prints_the_best_plan_so_far(tmp_path: Path) -> None:
    """Tests that Ctrl-C during ``solve`` ends with the result so far, no traceback."""
    inst = tmp_path / "seven.yaml"
    inst.write_text(yaml.safe_dump(generate_instance(7, 2, 3)))
    out = tmp_path / "plan.json"
    proc = subprocess.Popen(
        [*CLI, "solve", str(inst), "--engine", "exact", "--time-limit", "60", "--json", "-o", str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=ROOT,
        preexec_fn=_sigint_default,
    )
    time.sleep(4)  # the imports and the load are done; the search runs
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=60)
    assert "Traceback" not in stderr
    import json

    doc = json.loads(stdout)
    assert doc["stats"]["stopped"] == "interrupted"
    assert proc.returncode == (0 if doc["status"] == "feasible" else 4)
    assert json.loads(out.read_text()) == doc

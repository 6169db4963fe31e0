"""Run signalled code in a child process, so that no signal can reach the test run itself.

A test that sends SIGINT to its own process (``os.kill(os.getpid(), ...)``)
ends the whole pytest session when the :class:`KeyboardInterrupt` lands
outside the code under test (before the guard is installed, after it is
removed, in pytest's own code): under xdist the worker goes down with
"keyboard-interrupt" and the session stops halfway (issue 23, item 7). The
helpers here run such code in a fresh ``python`` in a session of its own, and
hand back what it returns; a leaked interrupt fails that one test.
"""

from __future__ import annotations

import contextlib
import os
import pickle
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import psutil
import pytest

ROOT = Path(__file__).resolve().parents[1]

#: Seconds a child may take before the test fails (well below pytest-timeout's 300 s).
CHILD_TIMEOUT_S = 240.0

_SCRIPT = """
import importlib, pickle, signal, sys
signal.signal(signal.SIGINT, signal.default_int_handler)  # a background job inherits SIGINT ignored
from tests.fake_clock import speed_up_deadlines
speed_up_deadlines()  # make test-slow-clock reaches the children too
with open(sys.argv[1], "rb") as fh:
    module, name, args = pickle.load(fh)
result = getattr(importlib.import_module(module), name)(*args)
with open(sys.argv[2], "wb") as fh:
    pickle.dump(result, fh)
"""


def child_env() -> dict[str, str]:
    """The environment of a child: this source tree first on ``PYTHONPATH``."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, (str(ROOT), env.get("PYTHONPATH"))))
    return env


def kill_session(proc: subprocess.Popen[Any]) -> None:
    """Kill a child started with ``start_new_session`` and everything in its session."""
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(proc.pid, signal.SIGKILL)
    with contextlib.suppress(Exception):
        proc.wait(timeout=10)


def run_in_child(target: Callable[..., Any], *args: Any, timeout: float = CHILD_TIMEOUT_S) -> Any:
    """``target(*args)`` in a fresh Python process; its return value (pickled back).

    ``target`` is a module-level function of an importable module (a test
    module, say); it may signal its own process freely. An exception in the
    child, or a child that dies, fails the calling test with its stderr.
    """
    with tempfile.TemporaryDirectory(prefix="mocct-isolated-") as d:
        spec, out = Path(d) / "call.pickle", Path(d) / "result.pickle"
        spec.write_bytes(pickle.dumps((target.__module__, target.__qualname__, args)))
        proc = subprocess.Popen(
            [sys.executable, "-c", _SCRIPT, str(spec), str(out)],
            cwd=ROOT, env=child_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
            start_new_session=True,  # nothing it sends to its group reaches the test run
        )
        try:
            _, err = proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            kill_session(proc)
            pytest.fail(f"{target.__qualname__} did not return within {timeout:g} s")
        finally:
            kill_session(proc)
        if proc.returncode != 0 or not out.exists():
            pytest.fail(f"{target.__qualname__} failed in its child (exit {proc.returncode}):\n{err[-3000:]}")
        return pickle.loads(out.read_bytes())


def live(procs: Sequence[psutil.Process]) -> list[psutil.Process]:
    """The processes of ``procs`` still running (zombies are dead)."""
    alive = []
    for p in procs:
        with contextlib.suppress(psutil.Error):
            if p.is_running() and p.status() != psutil.STATUS_ZOMBIE:
                alive.append(p)
    return alive


def left_behind(procs: Sequence[psutil.Process], within: float = 30.0) -> list[psutil.Process]:
    """The processes of ``procs`` still running after up to ``within`` seconds (polled; generous on a loaded machine)."""
    end = time.monotonic() + within
    while True:
        alive = live(procs)
        if not alive or time.monotonic() >= end:
            return alive
        time.sleep(0.2)


def tree_of(pid: int) -> list[psutil.Process]:
    """A process and all its descendants (those still there)."""
    try:
        root = psutil.Process(pid)
        return [root, *root.children(recursive=True)]
    except psutil.Error:
        return []


def wait_for_children(pid: int, pred: Callable[[list[psutil.Process]], bool], within: float = 60.0) -> list[psutil.Process]:
    """The descendants of ``pid`` once ``pred`` holds for them (or after ``within`` seconds, whatever they are)."""
    end = time.monotonic() + within
    while True:
        below = tree_of(pid)[1:]
        if pred(below) or time.monotonic() >= end:
            return below
        time.sleep(0.2)

"""Rules of the test suite itself: no test can end the session, whatever the machine's load (issue 23, item 7)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parent

#: Calls that signal the calling process: in a test's own process they can end the pytest session.
SELF_SIGNALS = ("interrupt_main", "raise_signal", "pthread_kill")


def _signals_itself(call: ast.Call) -> bool:
    """``os.kill(os.getpid(), ...)`` (a lambda's or a Timer's too), ``_thread.interrupt_main()``, ``signal.raise_signal()``."""
    name = call.func.attr if isinstance(call.func, ast.Attribute) else getattr(call.func, "id", "")
    if name in SELF_SIGNALS:
        return True
    args = call.args
    if name == "Timer" and len(args) >= 3 and isinstance(args[1], ast.Attribute) and args[1].attr == "kill":
        args = args[2].elts if isinstance(args[2], ast.Tuple) else []
    elif name != "kill":
        return False
    return bool(args) and isinstance(args[0], ast.Call) and getattr(args[0].func, "attr", "") == "getpid"


def _offenders(path: Path, root: Path = TESTS) -> list[str]:
    """The tests and fixtures of ``path`` that signal the test run's own process."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out = []
    for top in tree.body:
        if not isinstance(top, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            continue
        runs_in_pytest = top.name.startswith(("test_", "Test")) or any(
            "fixture" in ast.unparse(d) for d in getattr(top, "decorator_list", [])
        )
        if runs_in_pytest and any(isinstance(n, ast.Call) and _signals_itself(n) for n in ast.walk(top)):
            out.append(f"{path.relative_to(root)}::{top.name}")
    return out


def test_the_rule_sees_a_test_that_signals_itself(tmp_path: Path) -> None:
    """Tests the checker on the pattern that once crashed an xdist worker (a Timer sending SIGINT to the test's process)."""
    bad = tmp_path / "test_bad.py"
    bad.write_text(
        "import os, signal, threading\n"
        "def test_a():\n    threading.Timer(4.0, lambda: os.kill(os.getpid(), signal.SIGINT)).start()\n"
        "def test_b():\n    threading.Timer(1, os.kill, (os.getpid(), signal.SIGINT)).start()\n"
        "def _child_c():\n    os.kill(os.getpid(), signal.SIGINT)\n"
    )
    assert _offenders(bad, tmp_path) == ["test_bad.py::test_a", "test_bad.py::test_b"]


@pytest.mark.parametrize("path", sorted(TESTS.rglob("test_*.py")), ids=lambda p: str(p.relative_to(TESTS)))
def test_no_test_signals_its_own_process(path: Path) -> None:
    """Tests that no test or fixture sends a signal to the pytest process: signalled code runs in a child (tests/isolated.py)."""
    assert _offenders(path) == []

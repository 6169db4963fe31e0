"""Rules of the test suite itself, checked on its source.

- No test can end the session, whatever the machine's load: signalled code runs in a child.
- Every test checks something: an assert, ``pytest.raises``/``fail``, or a helper or fixture that does.
- No test judges a time limit by a stopwatch around the code (how fast the machine is), only by the
  result's ``stats["time_s"]`` against generous bounds.
"""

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


# ----------------------------------------------------------------- every test asserts something

#: Calls that are checks in themselves: ``pytest.raises``, ``pytest.warns``, ``pytest.fail``, ...
CHECKING_CALLS = ("raises", "warns", "fail", "deprecated_call")

_Function = ast.FunctionDef | ast.AsyncFunctionDef


def _checks_itself(fn: ast.AST) -> bool:
    """Whether ``fn`` holds an ``assert`` or a checking call (``pytest.raises(...)``, ``pytest.fail(...)``)."""
    for node in ast.walk(fn):
        if isinstance(node, ast.Assert):
            return True
        if isinstance(node, ast.Call):
            name = node.func.attr if isinstance(node.func, ast.Attribute) else getattr(node.func, "id", "")
            if name in CHECKING_CALLS:
                return True
    return False


def _names(fn: ast.AST) -> set[str]:
    """Every name ``fn`` mentions: called, passed on (``run_in_child(_child)``) or taken as a fixture."""
    out = {n.id for n in ast.walk(fn) if isinstance(n, ast.Name)}
    if isinstance(fn, _Function):
        out |= {a.arg for a in fn.args.args + fn.args.kwonlyargs}
    return out


def _silent_tests(paths: list[Path], root: Path = TESTS) -> list[str]:
    """The test functions of ``paths`` that check nothing: no assert, no pytest.raises/fail, no helper or fixture that does.

    A helper counts where it is visible: defined in the test's module, imported from another module
    of ``paths`` (``from .isolated import run_in_child``), or a fixture of a ``conftest.py``. The
    helpers' own checks are found to a fixpoint (a helper that calls a checking helper checks).
    """
    trees = {p: ast.parse(p.read_text(encoding="utf-8")) for p in paths}
    defined = {p: {n.name: n for n in ast.walk(t) if isinstance(n, _Function)} for p, t in trees.items()}
    by_stem = {p.stem: p for p in paths}
    shared = {name: (p, name) for p in paths if p.name == "conftest.py" for name in defined[p]}
    visible: dict[Path, dict[str, tuple[Path, str]]] = {}
    for p, tree in trees.items():
        seen = dict(shared) | {name: (p, name) for name in defined[p]}
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[-1] in by_stem:
                src = by_stem[node.module.split(".")[-1]]
                seen |= {a.asname or a.name: (src, a.name) for a in node.names if a.name in defined[src]}
        visible[p] = seen
    checking = {(p, name) for p in paths for name, fn in defined[p].items() if _checks_itself(fn)}
    grew = True
    while grew:
        grew = False
        for p in paths:
            for name, fn in defined[p].items():
                if (p, name) not in checking and any(visible[p].get(n) in checking for n in _names(fn)):
                    checking.add((p, name))
                    grew = True
    out = []
    for p, tree in trees.items():
        if not p.name.startswith("test_"):
            continue
        tops = [n for t in tree.body for n in ([t] if isinstance(t, _Function) else t.body if isinstance(t, ast.ClassDef) else [])]
        for fn in tops:
            if isinstance(fn, _Function) and fn.name.startswith("test_") and (p, fn.name) not in checking:
                out.append(f"{p.relative_to(root)}::{fn.name}")
    return sorted(out)


def test_the_rule_sees_a_test_that_asserts_nothing(tmp_path: Path) -> None:
    """Tests the checker: a test that only calls the code is silent; asserts, pytest.raises, checking helpers (local or imported) and checking fixtures are not."""
    (tmp_path / "helpers.py").write_text("def expect_one(x):\n    assert x == 1\n")
    (tmp_path / "conftest.py").write_text("import pytest\n@pytest.fixture\ndef checked():\n    yield\n    assert True\n")
    bad = tmp_path / "test_bad.py"
    bad.write_text(
        "import pytest\nfrom .helpers import expect_one\n"
        "def _run(x):\n    return x + 1\n"
        "def _check(x):\n    expect_one(x)\n"
        "def test_silent():\n    _run(1)\n"
        "def test_asserts():\n    assert _run(0) == 1\n"
        "def test_raises():\n    with pytest.raises(ZeroDivisionError):\n        1 / 0\n"
        "def test_by_helper():\n    _check(1)\n"
        "def test_by_imported_helper():\n    expect_one(1)\n"
        "def test_by_fixture(checked):\n    _run(1)\n"
        "class TestGroup:\n    def test_silent_method(self):\n        _run(2)\n"
    )
    paths = sorted(tmp_path.glob("*.py"))
    assert _silent_tests(paths, tmp_path) == ["test_bad.py::test_silent", "test_bad.py::test_silent_method"]


def test_every_test_asserts_something() -> None:
    """Tests that every test function of the suite checks a property (an assert, pytest.raises, or a helper or fixture that asserts)."""
    assert _silent_tests(sorted(TESTS.rglob("*.py"))) == []


# ----------------------------------------------------------------- no test judges a limit by the machine's speed

#: The clocks a stopwatch reads.
CLOCKS = ("perf_counter", "monotonic", "time", "perf_counter_ns", "monotonic_ns", "time_ns")


def _reads_a_clock(node: ast.AST) -> bool:
    """``time.perf_counter()``, ``time.monotonic()``, ``time.time()`` (or the bare names) somewhere in ``node``."""
    for n in ast.walk(node):
        if isinstance(n, ast.Call) and not n.args:
            f = n.func
            if (isinstance(f, ast.Attribute) and f.attr in CLOCKS and getattr(f.value, "id", "") == "time") or (
                isinstance(f, ast.Name) and f.id in CLOCKS[:2]
            ):
                return True
    return False


def _is_elapsed(node: ast.AST) -> bool:
    """``clock() - start``: a stopwatch's elapsed time (``clock() - 1.0``, a past deadline, is not one)."""
    if isinstance(node, ast.Tuple):
        return any(_is_elapsed(e) for e in node.elts)
    return (
        isinstance(node, ast.BinOp) and isinstance(node.op, ast.Sub)
        and _reads_a_clock(node.left) and not isinstance(node.right, ast.Constant)
    )


def _elapsed(node: ast.AST) -> bool:
    """Whether an elapsed time is computed anywhere in ``node`` (an assert's comparison)."""
    return any(_is_elapsed(n) for n in ast.walk(node))


def _names_in(node: ast.AST) -> set[str]:
    """The names ``node`` is or holds directly (``took``, ``(took, result)``)."""
    if isinstance(node, ast.Tuple):
        return {n.id for n in node.elts if isinstance(n, ast.Name)}
    return {node.id} if isinstance(node, ast.Name) else set()


def _stopwatches(path: Path, root: Path = TESTS) -> list[str]:
    """The functions of ``path`` that assert on, or return, a time measured by a clock around the code."""
    out = []
    for fn in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if not isinstance(fn, _Function):
            continue
        timed = {
            t.id for n in ast.walk(fn) if isinstance(n, ast.Assign) and _is_elapsed(n.value) for t in n.targets if isinstance(t, ast.Name)
        }
        for n in ast.walk(fn):
            asserted = isinstance(n, ast.Assert) and (_elapsed(n.test) or bool(_names(n.test) & timed))
            returned = (
                isinstance(n, ast.Return) and n.value is not None and (_is_elapsed(n.value) or bool(_names_in(n.value) & timed))
            )
            if asserted or returned:
                out.append(f"{path.relative_to(root)}::{fn.name}")
                break
    return out


def test_the_rule_sees_a_stopwatch(tmp_path: Path) -> None:
    """Tests the checker: an assert on perf_counter() - t, on a name holding it, and a helper returning it are stopwatches; stats['time_s'] and a polling loop are not."""
    bad = tmp_path / "test_clock.py"
    bad.write_text(
        "import time\n"
        "def test_direct():\n    t = time.perf_counter()\n    work()\n    assert time.perf_counter() - t < 1.5\n"
        "def test_named():\n    t0 = time.monotonic()\n    work()\n    took = time.monotonic() - t0\n    assert took < 30\n"
        "def _child():\n    start = time.perf_counter()\n    r = work()\n    return time.perf_counter() - start, r\n"
        "def test_stats():\n    r = work()\n    assert r.stats['time_s'] < 30\n"
        "def test_polls():\n    end = time.monotonic() + 30\n    while time.monotonic() < end:\n        time.sleep(0.2)\n    assert done()\n"
        "def test_past_deadline():\n    b = bound(deadline=time.perf_counter() - 1.0)\n    assert b > 0\n"
        "def engine():\n    start = time.perf_counter()\n    stats = {'time_s': time.perf_counter() - start}\n    return Result(stats)\n"
    )
    assert _stopwatches(bad, tmp_path) == ["test_clock.py::test_direct", "test_clock.py::test_named", "test_clock.py::_child"]


@pytest.mark.parametrize("path", sorted(TESTS.rglob("*.py")), ids=lambda p: str(p.relative_to(TESTS)))
def test_no_test_times_the_code_with_a_stopwatch(path: Path) -> None:
    """Tests that no test asserts on a wall-clock time it measured: a time limit is judged by the result's stats['time_s'] (the engine's own clock), with generous bounds."""
    assert _stopwatches(path) == []

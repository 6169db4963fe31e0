"""Shared fixtures and options of the test suite."""

from __future__ import annotations

import importlib.util
import json
import signal
import sys
from pathlib import Path
from types import ModuleType

import pytest

from tests.fake_clock import CLOCK_SPEED, JumpClock, sped_up

ROOT = Path(__file__).resolve().parents[1]
DATA = Path(__file__).resolve().parent / "data"
SPEC_EXAMPLES = DATA / "spec_examples"
DOMAINS = ROOT / "domains"
BAD = Path(__file__).resolve().parent / "fixtures" / "bad"


def load_bench_script(name: str) -> ModuleType:
    """The script ``bench/NAME.py`` as a module (``bench/`` is not a package), registered as ``bench_NAME``."""
    spec = importlib.util.spec_from_file_location(f"bench_{name}", ROOT / "bench" / f"{name}.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules[f"bench_{name}"] = mod
    spec.loader.exec_module(mod)
    return mod


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--runslow", action="store_true", default=False, help="run the larger suites")


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", "slow: larger suites, run with --runslow")
    _signals_as_a_terminal_delivers_them()


def _signals_as_a_terminal_delivers_them() -> None:
    """Undo the ignored SIGINT and SIGHUP a suite can inherit, in this process (and each xdist worker).

    The signal tests start the command line in a child and send it Ctrl-C,
    SIGTERM or SIGHUP. A suite started in the background by a shell
    (``make test &``: SIGINT ignored) or under ``nohup`` (SIGHUP ignored)
    would hand those ignores on to every child, across ``exec``, and the
    children would rightly keep them (the guard leaves an ignored SIGHUP
    ignored). A Python handler is reset to the default at ``exec``, so the
    children start as from a terminal.
    """
    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    if signal.getsignal(signal.SIGHUP) is signal.SIG_IGN:
        signal.signal(signal.SIGHUP, signal.SIG_DFL)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    if config.getoption("--runslow"):
        return
    skip_slow = pytest.mark.skip(reason="larger suite: run with --runslow")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip_slow)


def spec_expected() -> dict[str, dict]:
    """The optima of the SPEC's worked examples (computed by an independent implementation)."""
    return json.loads((SPEC_EXAMPLES / "expected.json").read_text())


def spec_example_names() -> list[str]:
    return sorted(spec_expected())


# Every solve started by a test has a time limit: a solve that would run for
# ever ends at this backstop (below pytest-timeout's 300 s per test) and the
# test fails on its result instead of hanging. Tests that pass their own
# time limit keep it.
SOLVE_BACKSTOP_S = 240.0


@pytest.fixture(autouse=True)
def _solve_time_limit_backstop(monkeypatch: pytest.MonkeyPatch) -> None:
    import dataclasses

    import mocct_smt.api as api

    real_get_engine = api.get_engine

    def get_engine_with_backstop(name: str):  # type: ignore[no-untyped-def]
        engine = real_get_engine(name)

        def run(inst, opts):  # type: ignore[no-untyped-def]
            if opts.deadline.at is None:
                # a guard against a hang, not a limit a test relies on: as long in real time at any clock speed
                backstop = SOLVE_BACKSTOP_S * CLOCK_SPEED
                opts = dataclasses.replace(opts, deadline=opts.deadline.within(backstop))
            return engine(inst, opts)

        return run

    monkeypatch.setattr(api, "get_engine", get_engine_with_backstop)


@pytest.fixture(autouse=True)
def _clock_speed(monkeypatch: pytest.MonkeyPatch) -> None:
    """The deadlines' clock at ``MOCCT_CLOCK_SPEED`` (:data:`tests.fake_clock.CLOCK_SPEED`), if it is not 1."""
    if CLOCK_SPEED == 1:
        return
    from mocct_smt import deadline as deadline_module

    monkeypatch.setattr(deadline_module, "clock", sped_up(CLOCK_SPEED))


@pytest.fixture
def clock(monkeypatch: pytest.MonkeyPatch) -> JumpClock:
    """The deadlines' clock replaced by a :class:`~tests.fake_clock.JumpClock` (still until the test jumps it)."""
    from mocct_smt import deadline as deadline_module

    fake = JumpClock()
    monkeypatch.setattr(deadline_module, "clock", fake)
    return fake

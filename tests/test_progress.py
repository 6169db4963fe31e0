"""Progress on long solves: --progress (or a terminal on stderr) draws on stderr, stdout stays clean."""

from __future__ import annotations

import io
import json
import sys
from pathlib import Path

import pytest

from mocct_smt import solve
from mocct_smt.cli import main
from mocct_smt.engines.base import ProgressEvent
from mocct_smt.generate import generate_instance
from mocct_smt.model import Instance
from mocct_smt.progress import ProgressDisplay, describe


class FakeTerminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def instance_file(tmp_path: Path, n: int = 4) -> str:
    path = tmp_path / "i.json"
    path.write_text(json.dumps(generate_instance(n, 2, 0)))
    return str(path)


@pytest.mark.parametrize("engine", ["smt", "astar", "auto"])
def test_progress_flag_reports_on_stderr_only(
    engine: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that --progress --json prints one JSON document on stdout and the progress on stderr."""
    assert main(["solve", instance_file(tmp_path), "--engine", engine, "--progress", "--json", "--time-limit", "120"]) == 0
    out, err = capsys.readouterr()
    doc = json.loads(out)
    assert doc["status"] == "optimal"
    assert "lower bound" in err and "incumbent" in err
    assert ("horizon" if engine == "smt" else "f ") in err


def test_terminal_on_stderr_turns_progress_on(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that without --progress a terminal on stderr gets the live display, and a pipe gets nothing."""
    path = instance_file(tmp_path)
    fake = FakeTerminal()
    monkeypatch.setattr(sys, "stderr", fake)
    assert main(["solve", path, "--engine", "smt", "--json"]) == 0
    json.loads(capsys.readouterr().out)
    assert fake.getvalue() != ""
    monkeypatch.setattr(sys, "stderr", io.StringIO())
    assert main(["solve", path, "--engine", "smt", "--json"]) == 0
    json.loads(capsys.readouterr().out)
    assert sys.stderr.getvalue() == ""


def test_events_of_smt_are_monotone() -> None:
    """Tests that smt's events never raise the incumbent nor lower the lower bound, and end at the optimum."""
    inst = Instance.from_dict(generate_instance(4, 2, 2))
    events: list[ProgressEvent] = []
    r = solve(inst, "smt", time_limit=120, progress=events.append)
    assert events and all(e.engine == "smt" and e.bound_kind == "horizon" for e in events)
    incs = [e.incumbent for e in events if e.incumbent is not None]
    lows = [e.lower_bound for e in events if e.lower_bound is not None]
    assert incs == sorted(incs, reverse=True) and lows == sorted(lows)
    assert r.cost is not None and incs[-1] == pytest.approx(r.cost)
    assert lows[-1] <= r.cost


def test_line_mode_text() -> None:
    """Tests the line of one event: the incumbent, the lower bound, the gap and the bound."""
    ev = ProgressEvent("astar", 200.0, 150.0, "f", 150.0, 42)
    assert ev.gap == pytest.approx(0.25)
    assert [p.strip() for p in describe(ev, 1.0).split("  ") if p.strip()][1:] == [
        "astar", "incumbent 200.000", "lower bound 150.000", "gap 25.0%", "f 150.000", "expanded 42"
    ]
    buf = io.StringIO()
    with ProgressDisplay(buf, live=False, min_interval=100) as d:
        d.update(ProgressEvent("smt", None, 10.0, "horizon", 1))
        d.update(ProgressEvent("smt", None, 11.0, "horizon", 2))  # throttled: nothing better
        d.update(ProgressEvent("smt", 50.0, 11.0, "horizon", 2))
    lines = buf.getvalue().splitlines()
    assert len(lines) == 2 and "horizon 1" in lines[0] and "incumbent 50.000" in lines[1]

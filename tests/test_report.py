"""Tests of mocct_smt/report.py: the report and plan file of a solve, which the command line prints as they are."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

import mocct_smt.api as api
from mocct_smt import load_instance
from mocct_smt.cli import main
from mocct_smt.generate import fuzz_data
from mocct_smt.plan import SolveResult, Status, plan_from_json
from mocct_smt.report import (
    flat_stats,
    format_result,
    plan_text,
    unloaded_message,
    unloaded_plan_text,
)
from mocct_smt.stats import AutoStats, Stats


def _fuzz_file(tmp_path: Path, i: int) -> Path:
    path = tmp_path / f"fuzz{i}.json"
    path.write_text(json.dumps(fuzz_data(i)))
    return path


def _spy(monkeypatch: pytest.MonkeyPatch) -> list[SolveResult]:
    """Every result api.solve returns to the command line, kept."""
    seen: list[SolveResult] = []
    real = api.solve

    def spy(inst: Any, engine: str, **kw: Any) -> SolveResult:
        seen.append(real(inst, engine, **kw))
        return seen[-1]

    monkeypatch.setattr(api, "solve", spy)
    return seen


@pytest.mark.parametrize("i", range(6))
@pytest.mark.parametrize(("engine", "flags"), [("astar", []), ("exact", ["-v"]), ("ons", []), ("basic", ["-v"]),
                                               ("astar", ["--horizon", "1"]), ("astar", ["--horizon", "1", "-v"])])
def test_solve_prints_the_librarys_report_of_its_result(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch,
    i: int, engine: str, flags: list[str],
) -> None:
    """Tests on fuzzed instances (a horizon of 1 for results without a plan) that what solve prints is
    format_result of the result the API returned, and its --json document is plan_text of that result."""
    path = _fuzz_file(tmp_path, i)
    seen = _spy(monkeypatch)
    assert main(["solve", str(path), "--engine", engine, *flags]) == seen[-1].status.exit_code
    horizon = int(flags[1]) if flags[:1] == ["--horizon"] else None
    inst = load_instance(path, horizon=horizon)
    assert capsys.readouterr().out == format_result(inst, seen[-1], verbose="-v" in flags) + "\n"
    assert main(["solve", str(path), "--engine", engine, "--json", *flags[:2]]) == seen[-1].status.exit_code
    assert capsys.readouterr().out == plan_text(inst, seen[-1])


def test_the_report_gives_status_prover_cost_bound_steps_and_stats() -> None:
    """Tests the report's lines on a known plan: the prover of auto, a bound below a feasible cost, each step's
    table with dock flags and both lengths of a pair, and the plain statistics on one line (nested ones with -v)."""
    inst = load_instance(Path(__file__).resolve().parents[1] / "domains" / "tiny" / "heavy-pair.yaml")
    optimal = api.solve(inst, "astar")
    assert optimal.steps is not None and optimal.cost is not None
    stats = AutoStats(time_s=0.5, proved_by="astar", engines={"astar": {"status": "optimal", "time_s": 0.25}})
    result = SolveResult(Status.FEASIBLE, optimal.steps, optimal.cost, optimal.cost / 2, "auto", inst.horizon, stats)
    lines = format_result(inst, result).splitlines()
    assert lines[0] == f"{inst.name}: feasible (engine auto, proved by astar)"
    assert lines[1] == f"cost {optimal.cost:.3f} in {len(optimal.steps)} step(s), horizon {inst.horizon}, " \
                       f"lower bound {optimal.cost / 2:.3f}"
    assert sum(line.startswith("step ") for line in lines) == len(optimal.steps)
    assert any(" dock " in line and " / " in line for line in lines)  # the pair docks, each robot's length shown
    assert lines[-1] == "stats: time_s 0.5, proved_by astar"
    verbose = format_result(inst, result, verbose=True).splitlines()
    assert verbose[verbose.index("stats:") + 1 :] == [
        "  time_s 0.5", "  proved_by astar", "  engines.astar.status optimal", "  engines.astar.time_s 0.25"]


def test_an_infeasible_result_says_so_with_its_horizon() -> None:
    """Tests the report of a result without a plan: infeasible names the horizon; unknown with a bound gives it."""
    inst = load_instance(Path(__file__).resolve().parents[1] / "domains" / "tiny" / "one-solo.yaml")
    none = SolveResult(Status.INFEASIBLE, None, None, None, "exact", 1, Stats(proof="search"))
    assert format_result(inst, none).splitlines() == [
        f"{inst.name}: infeasible (engine exact): no plan of at most 1 step(s) reaches the goal", "stats: proof search"]
    unknown = SolveResult(Status.UNKNOWN, None, None, 12.5, "smt", 3, Stats())
    assert format_result(inst, unknown).splitlines() == [f"{inst.name}: unknown (engine smt)", "no plan; lower bound 12.500"]


def test_flat_stats_names_nested_fields_by_their_path() -> None:
    """Tests that nested mappings flatten to dotted names and lists print in brackets, in the mapping's order."""
    stats = {"time_s": 1, "engines": {"astar": {"time_s": 0.5}, "smt": {"status": "unknown"}}, "history": [[0.1, 5]]}
    assert flat_stats(stats) == ["time_s 1", "engines.astar.time_s 0.5", "engines.smt.status unknown",
                                 "history [[0.1, 5]]"]


def test_a_solve_that_did_not_load_has_a_plan_file_without_a_plan(tmp_path: Path) -> None:
    """Tests that the document of an instance that did not load in time is a SPEC Section 5 plan document of status
    unknown without steps (a plan reader refuses it as a plan), named after the file, and its one-line report."""
    doc = json.loads(unloaded_plan_text(tmp_path / "big.yaml", "auto", 2.0000004))
    assert doc == {"instance": "big", "engine": "auto", "status": "unknown", "cost": None, "lower_bound": None,
                   "horizon": None, "steps": None,
                   "stats": {"time_s": 2.0, "stopped": "time limit", "phase": "loading the instance"}}
    with pytest.raises(Exception, match="the plan has no steps"):
        plan_from_json(doc)
    assert unloaded_message("a/big.yaml", "astar", 2.5) == (
        "big: unknown (engine astar): the time limit of 2.5 s ran out while loading a/big.yaml; no plan")

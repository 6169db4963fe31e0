"""Tests of bench/proofs.py (issue 12's benchmark): the cross-check fails loudly, runs resume, the tables say what ran."""

from __future__ import annotations

import csv
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest

from mocct_smt.encode.smtlib import HINTS

from .conftest import load_bench_script


def _proofs_module() -> ModuleType:
    return load_bench_script("proofs")


def _row(engine: str, status: str, cost: float | None, lb: float | None = None) -> dict[str, Any]:
    return {"part": "figure5", "instance": "n4-max-s0", "n": "4", "combine": "max", "seed": "0", "engine": engine,
            "status": status, "cost": cost, "lower_bound": lb, "time_s": 1.0, "proved_by": "", "expanded": ""}


def test_cross_check_catches_every_kind_of_disagreement() -> None:
    """Tests that differing optima, a plan cheaper than an optimum and a lower bound above it are each reported, and agreement is not."""
    proofs = _proofs_module()
    assert proofs.cross_check([_row("astar", "optimal", 100.0), _row("smt", "optimal", 100.00001)]) == []
    assert proofs.cross_check([_row("astar", "optimal", 100.0), _row("smt", "optimal", 101.0)])
    assert proofs.cross_check([_row("astar", "optimal", 100.0), _row("ons", "feasible", 99.0)])
    assert proofs.cross_check([_row("astar", "optimal", 100.0), _row("smt", "feasible", 120.0, 100.5)])
    assert proofs.cross_check([_row("astar", "feasible", 100.0, 90.0), _row("smt", "unknown", None, 95.0)]) == []


def test_a_small_run_writes_its_table_and_resumes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a run of n = 3 (2 seeds, auto, astar, smt, smt-static and smt-z3) proves every instance with agreeing optima, and a rerun adds no row."""
    proofs = _proofs_module()
    tag = str(tmp_path / "p")
    args = ["--parts", "figure5", "--n", "3", "--seeds", "2", "--time-limit", "60", "--tag", tag]
    assert proofs.main(args) == 0
    with open(f"{tag}.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert sorted((r["seed"], r["engine"]) for r in rows) == [
        (s, e) for s in ("0", "1") for e in ("astar", "auto", "smt", "smt-static", "smt-z3")
    ]
    assert all(r["status"] == "optimal" for r in rows)
    # smt-z3's every optimum is z3's unsat; the column of smt says how it proved its own
    assert all(r["proof"] == "search" for r in rows if r["engine"] == "smt-z3")
    assert all(r["proof"] in ("bound", "search") for r in rows if r["engine"] == "smt")
    table = Path(f"{tag}.md").read_text()
    assert "| 3 | " in table and "2/2" in table
    # smt's rows say where its time went; astar's have no phases
    for r in rows:
        has_phases = r["encode_s"] != "" and r["check_s"] != ""
        assert has_phases == r["engine"].startswith("smt"), r
        if has_phases:
            assert float(r["encode_s"]) + float(r["check_s"]) <= float(r["time_s"])
            # z3's proof alone always builds and checks (smt may prove by the bound before either)
            assert r["engine"] == "smt" or (float(r["encode_s"]) > 0 and float(r["check_s"]) > 0)
    split = table.split("Where smt's time goes")[1]
    assert all(f"| {e} encode s | {e} check s |" in split for e in ("smt-z3", "smt-static", "smt"))
    assert proofs.main(args) == 0
    with open(f"{tag}.csv", newline="") as fh:
        assert len(list(csv.DictReader(fh))) == len(rows)


def test_engines_runs_only_the_named_columns(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that --engines keeps the named columns only (smt-static and its goal-assumed twin agree), and refuses an unknown label."""
    proofs = _proofs_module()
    tag = str(tmp_path / "q")
    args = ["--static", "--parts", "figure5", "--n", "3", "--seeds", "1", "--tag", tag,
            "--engines", "astar", "smt-static", "smt-static-assume"]
    assert proofs.main(args) == 0
    with open(f"{tag}.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert sorted(r["engine"] for r in rows) == ["astar", "smt-static", "smt-static-assume"]
    assert all(r["status"] == "optimal" for r in rows)
    for bad, wrong in ((["astar", "smt-statix"], "['smt-statix']"), (["smt-static-assume"], "['smt-static-assume']")):
        with pytest.raises(SystemExit) as exc:
            proofs.main(["--engines", *bad, "--tag", str(tmp_path / "r")])  # without --static
        assert exc.value.code == 2 and not Path(f"{tmp_path / 'r'}.csv").exists()
        assert f"--engines: unknown label(s) {wrong} for this set" in capsys.readouterr().err


def test_a_file_from_before_the_phase_columns_resumes_with_its_own_header(tmp_path: Path) -> None:
    """Tests that rows appended to a results file without the phase columns keep its header, and its table has no split."""
    proofs = _proofs_module()
    tag = str(tmp_path / "old")
    old = [f for f in proofs.FIELDS if f not in ("encode_s", "check_s")]
    with open(f"{tag}.csv", "w", newline="") as fh:
        csv.writer(fh).writerow(old)
    assert proofs.main(["--static", "--parts", "figure5", "--n", "3", "--seeds", "1", "--tag", tag,
                        "--engines", "astar", "smt-static"]) == 0
    with open(f"{tag}.csv", newline="") as fh:
        reader = csv.DictReader(fh)
        rows = list(reader)
        assert reader.fieldnames == old
    assert sorted(r["engine"] for r in rows) == ["astar", "smt-static"]
    assert all(None not in r for r in rows)  # no value beyond the header
    assert "Where smt's time goes" not in Path(f"{tag}.md").read_text()


def test_a_row_takes_the_encode_and_check_phases_by_name() -> None:
    """Tests that _row's encode_s and check_s are the run's encode and check phases, and empty without phases."""
    from mocct_smt.batch import Run, RunResult

    proofs = _proofs_module()
    run = Run("figure5|n3-max-s0|3|max|0|smt-static", "smt", "gen:3:0:max", "", 60.0)
    phases = {"setup": 0.5, "encode": 1.25, "check": 2.5, "decode": 0.125}
    row = proofs._row(run, RunResult("optimal", 1.0, 1.0, time_s=4.5, stats={"phases_s": phases}))
    assert (row["encode_s"], row["check_s"]) == (1.25, 2.5)
    row = proofs._row(run, RunResult("optimal", 1.0, 1.0, time_s=0.5, stats={"expanded": 12}))
    assert (row["encode_s"], row["check_s"]) == ("", "")


def test_an_empty_results_file_gets_a_header(tmp_path: Path) -> None:
    """Tests that a results file that exists but is empty is written afresh, header first, and resumes after."""
    proofs = _proofs_module()
    tag = str(tmp_path / "empty")
    Path(f"{tag}.csv").write_text("")
    args = ["--static", "--parts", "figure5", "--n", "3", "--seeds", "1", "--tag", tag, "--engines", "astar"]
    assert proofs.main(args) == 0
    with open(f"{tag}.csv", newline="") as fh:
        reader = csv.DictReader(fh)
        assert reader.fieldnames == proofs.FIELDS and [r["engine"] for r in reader] == ["astar"]
    assert proofs.main(args) == 0  # the rerun reads it back and adds nothing
    with open(f"{tag}.csv", newline="") as fh:
        assert len(list(csv.DictReader(fh))) == 1


def test_export_decide_answers_with_each_solvers_hints(tmp_path: Path) -> None:
    """Tests that bench/export_decide.py's z3-hints and cvc5-hints answer the .below question unsat, as z3 does."""
    decide = load_bench_script("export_decide")
    assert {h for h in decide.SOLVER_HINTS.values() if h is not None} == set(HINTS)
    tag = str(tmp_path / "d")
    assert decide.main(["--n", "3", "--seeds", "1", "--solvers", "z3", "z3-hints", "cvc5-hints", "--tag", tag]) == 0
    with open(f"{tag}.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert [(r["solver"], r["answer"]) for r in rows] == [("z3", "unsat"), ("z3-hints", "unsat"), ("cvc5-hints", "unsat")]
    assert "| z3-hints | 1/1 |" in Path(f"{tag}.md").read_text()

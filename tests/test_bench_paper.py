"""Tests of the paper-experiment runner (bench/paper.py): resumable runs, CSV and Markdown output."""

from __future__ import annotations

import csv
from pathlib import Path
from types import ModuleType

import pytest

from .conftest import ROOT, load_bench_script


def _paper_module() -> ModuleType:
    return load_bench_script("paper")


def test_runs_are_stored_and_resumed(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that each run is written as it completes, a rerun skips stored runs, and the report lists them."""
    paper = _paper_module()
    args = ["--out", str(tmp_path), "--benches", "fig5", "--sizes", "4", "--seeds", "2",
            "--engines", "ons", "exact", "--time-limit", "20", "--workers", "2"]
    assert paper.main(args) == 0
    runs = sorted(p.name for p in (tmp_path / "runs").glob("*.json"))
    assert runs == sorted(f"fig5-n4-s{s}-{e}.json" for e in ("exact", "ons") for s in (0, 1))
    err = capsys.readouterr().err
    assert "4 to run" in err and "[4/4]" in err
    # a finished run is not run again
    (tmp_path / "runs" / "fig5-n4-s1-ons.json").unlink()
    assert paper.main(args) == 0
    err = capsys.readouterr().err
    assert "3 already stored, 1 to run" in err
    with (tmp_path / "paper_runs.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 4
    by = {(r["engine"], r["seed"]): r for r in rows}
    for seed in ("0", "1"):
        assert by[("exact", seed)]["status"] == "optimal"
        # ons is not guaranteed optimal, but never beats the proven optimum
        assert float(by[("ons", seed)]["cost"]) >= float(by[("exact", seed)]["cost"]) - 1e-6
    md = (tmp_path / "paper.md").read_text()
    assert "## Figure 5" in md and "| 4 | exact | 2/2/2 |" in md
    assert (tmp_path / "fig5.png").read_bytes()[:4] == b"\x89PNG"


def test_unregistered_engine_is_skipped(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that an engine that is not registered is skipped with a message, not an error."""
    paper = _paper_module()
    assert paper.main(["--out", str(tmp_path), "--benches", "fig5", "--sizes", "4", "--seeds", "1",
                       "--engines", "ons", "no-such-engine"]) == 0
    assert "not registered, skipped: no-such-engine" in capsys.readouterr().err


SHIPPED_PLANS = sorted((ROOT / "bench" / "results").glob("sec63_*_plan.json"))


@pytest.mark.parametrize("plan", SHIPPED_PLANS, ids=[p.stem for p in SHIPPED_PLANS])
def test_shipped_scenario_plans_verify_without_a_warning(plan: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that each shipped Section 6.3 plan verifies against its instance, and names it as it names itself."""
    from mocct_smt.cli import main

    name = plan.stem.removeprefix("sec63_").removesuffix("_plan")
    assert main(["verify", str(ROOT / "domains" / "paper" / f"{name}.yaml"), str(plan)]) == 0
    out, err = capsys.readouterr()
    assert err == ""
    assert out.startswith("valid plan: cost ")


def test_scenario_plans_are_written_with_the_instance_name(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that the writer of the shipped plans (scenario_figures) names the instance as its file does."""
    import json

    from mocct_smt.cli import main
    from mocct_smt.loader import load_instance

    paper = _paper_module()
    shipped = json.loads((ROOT / "bench" / "results" / "sec63_fig1_plan.json").read_text())
    run = {"bench": "sec63", "scenario": "fig1", "plan": shipped["steps"], "status": shipped["status"],
           "cost": shipped["cost"], "engine": shipped["engine"], "instance": "domains/paper/fig1.yaml"}
    assert paper.scenario_figures([run], tmp_path) == ["sec63_fig1.png"]
    written = tmp_path / "sec63_fig1_plan.json"
    assert json.loads(written.read_text())["instance"] == load_instance(ROOT / "domains/paper/fig1.yaml").name
    assert main(["verify", str(ROOT / "domains/paper/fig1.yaml"), str(written)]) == 0
    assert capsys.readouterr().err == ""

"""Tests of the cooperative benchmark (bench/cooperative.py): a run beside a baseline commit, resume, the tables."""

from __future__ import annotations

import csv
from pathlib import Path
from types import ModuleType

import pytest

from .conftest import DOMAINS, load_bench_script

pytestmark = pytest.mark.timeout(240)


def _bench() -> ModuleType:
    return load_bench_script("cooperative")


@pytest.fixture(scope="module")
def sweep(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One sweep: a tiny instance, trips and ons at 2 s, beside HEAD's auto as the baseline."""
    out = tmp_path_factory.mktemp("coop")
    args = ["--limits", "2", "--engines", "trips", "ons", "--baseline", "HEAD", "--name", "t", "--out", str(out),
            "--instances", str(DOMAINS / "tiny" / "heavy-pair.yaml")]
    assert _bench().main(args) == 0
    return out


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as fh:
        return list(csv.DictReader(fh))


def test_a_sweep_runs_the_baseline_and_every_engine(sweep: Path) -> None:
    """Tests that a sweep stores one row per engine and the baseline, each validated, with a gap and times."""
    rows = _rows(sweep / "t.csv")
    assert [r["engine"] for r in rows][1:] == ["trips", "ons"] and rows[0]["engine"].startswith("auto@")
    for r in rows:
        assert float(r["cost"]) > 0 and r["status"] in ("optimal", "feasible")
        assert float(r["solve_s"]) <= float(r["process_s"])
        assert r["gap"] == "" if r["lower_bound"] == "" else 0 <= float(r["gap"]) <= 1
    table = (sweep / "t.md").read_text()
    assert "### 2 s" in table and "**median**" in table and "### Time limits" in table


def test_a_rerun_skips_the_runs_it_has(sweep: Path) -> None:
    """Tests that the same sweep again runs nothing (the rows are there, with this code)."""
    before = _rows(sweep / "t.csv")
    args = ["--limits", "2", "--engines", "trips", "ons", "--baseline", "HEAD", "--name", "t", "--out", str(sweep),
            "--instances", str(DOMAINS / "tiny" / "heavy-pair.yaml")]
    assert _bench().main(args) == 0
    assert _rows(sweep / "t.csv") == before


def test_the_report_compares_with_the_baseline_and_takes_medians() -> None:
    """Tests the tables on made-up rows: each engine's cost against the baseline's, and the medians of both."""
    bench = _bench()
    rows = []
    for name, base, mine in (("a", 100.0, 90.0), ("b", 200.0, 150.0), ("c", 50.0, 50.0)):
        for engine, cost in (("auto@x", base), ("auto", mine)):
            rows.append({"instance": name, "engine": engine, "limit_s": "10", "cost": str(cost),
                         "lower_bound": "45", "gap": str((cost - 45) / cost), "solve_s": "10.2",
                         "process_s": "11", "overrun_ratio": "0.2"})
    text = bench.report(rows, "auto@x", ["auto"], [10.0])
    assert "90 (-10.0%)" in text and "150 (-25.0%)" in text
    median = next(line for line in text.splitlines() if line.startswith("| **median**"))
    assert "-10.0%" in median


def test_an_invalid_plan_stops_the_bench(tmp_path: Path) -> None:
    """Tests that a plan the validator rejects ends the bench with an error naming the instance."""
    bench = _bench()
    path = DOMAINS / "tiny" / "one-solo.yaml"
    bad = {"steps": [[[[0], [0], 0, 0]]], "process_s": 1.0}
    with pytest.raises(SystemExit, match="invalid plan on one-solo"):
        bench.row_of(path, "trips", "x", 1.0, bad)

"""Tests of the Figure 5 harness (bench/figure5.py): resume, the proven optimum, and its agreement check."""

from __future__ import annotations

import csv
import shutil
import sys
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from .conftest import load_bench_script

pytestmark = pytest.mark.timeout(120)


def _figure5() -> ModuleType:
    return load_bench_script("figure5")


ARGS = ["--sizes", "3", "--seeds", "1", "--engines", "astar", "ons", "--time-limit", "20", "--name", "tiny"]


@pytest.fixture(scope="module")
def tiny(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One sweep of n = 3, seed 0, astar and ons, through the batch executor."""
    out = tmp_path_factory.mktemp("figure5")
    assert _figure5().main([*ARGS, "--out", str(out)]) == 0
    return out


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as fh:
        return list(csv.DictReader(fh))


def _write(path: Path, rows: list[dict[str, Any]]) -> None:
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def _copy(tiny: Path, tmp_path: Path) -> Path:
    for suffix in (".csv",):
        shutil.copy(tiny / f"tiny{suffix}", tmp_path / f"tiny{suffix}")
    return tmp_path / "tiny.csv"


def test_tiny_sweep_writes_rows_table_and_figure(tiny: Path) -> None:
    """Tests that a tiny sweep gives one row per run, astar's proof, ons against it, the table and the figure."""
    rows = {r["engine"]: r for r in _rows(tiny / "tiny.csv")}
    assert sorted(rows) == ["astar", "ons"]
    assert rows["astar"]["status"] == "optimal" and rows["astar"]["stopped"] == ""
    assert rows["ons"]["status"] == "feasible"
    assert int(rows["astar"]["expanded"]) >= 1
    opt = float(rows["astar"]["cost"])
    assert float(rows["ons"]["cost"]) >= opt * (1 - 1e-9)
    md = (tiny / "tiny.md").read_text()
    assert "Instances with a proven optimum: n = 3: 1/1." in md
    assert "| 3 | astar | 20 | 1/1 | 0/1 |" in md
    ratio = float(rows["ons"]["cost"]) / opt
    assert "| 3 | ons | 20 | - (heuristic) | 0/1 |" in md and f"{ratio:.4f} (1)" in md
    assert (tiny / "tiny.png").read_bytes()[:4] == b"\x89PNG"
    side = float(rows["astar"]["time_s"]) / float(rows["ons"]["time_s"])
    assert "| n | astar / ons time |" in md and f"| 3 | {side:.2f}x (1) |" in md


def test_rerun_skips_finished_rows_and_retries_errors(
    tiny: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that a rerun runs nothing that finished, and runs again a row that ended in error."""
    csv_path = _copy(tiny, tmp_path)
    f5 = _figure5()
    assert f5.main([*ARGS, "--out", str(tmp_path)]) == 0
    assert "0 run(s) to do, 2 already in" in capsys.readouterr().err
    assert _rows(csv_path) == _rows(tiny / "tiny.csv")  # nothing redone: same rows, same 'finished' stamps

    rows = _rows(csv_path)
    for r in rows:
        if r["engine"] == "ons":
            r.update(status="error", cost="", message="the run died with signal SIGKILL")
    _write(csv_path, rows)
    assert f5.main([*ARGS, "--out", str(tmp_path)]) == 0
    err = capsys.readouterr().err
    assert "1 run(s) to do, 1 already in" in err
    again = {r["engine"]: r for r in _rows(csv_path)}
    assert len(_rows(csv_path)) == 2
    assert again["ons"]["status"] == "feasible"
    assert again["astar"]["finished"] == {r["engine"]: r for r in rows}["astar"]["finished"]


def test_a_longer_limit_reruns_the_row(tiny: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a row run under another time limit is not taken as finished."""
    csv_path = _copy(tiny, tmp_path)
    args = [*ARGS, "--out", str(tmp_path), "--engine-limit", "ons", "3", "25"]
    assert _figure5().main(args) == 0
    assert "1 run(s) to do, 1 already in" in capsys.readouterr().err
    assert {r["engine"]: r["time_limit_s"] for r in _rows(csv_path)} == {"astar": "20.0", "ons": "25.0"}


@pytest.mark.parametrize(
    ("engine", "change", "expected"),
    [
        ("exact", {"status": "optimal", "factor": 1 + 1e-3}, "exact proved the optimum"),
        ("exact", {"status": "optimal", "factor": 1 - 1e-3}, "exact proved the optimum"),
        ("ons", {"status": "feasible", "factor": 1 - 1e-3}, "below the proven optimum"),
        ("exact", {"status": "feasible", "lb_factor": 1 + 1e-3}, "is above the proven optimum"),
        ("exact", {"status": "infeasible"}, "proved infeasible, but"),
        ("ons", {"status": "invalid"}, "plan failed validation"),
    ],
)
def test_contradicting_rows_fail_loudly(
    tiny: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], engine: str, change: dict[str, Any], expected: str
) -> None:
    """Tests that two proofs that disagree (or a plan below the optimum, ...) exit 1, name the instance, write nothing."""
    csv_path = _copy(tiny, tmp_path)
    rows: list[dict[str, Any]] = _rows(csv_path)
    astar = next(r for r in rows if r["engine"] == "astar")
    opt = float(astar["cost"])
    base = next(r for r in rows if r["engine"] == engine) if engine == "ons" else dict(astar, engine=engine)
    if engine == "ons":
        rows.remove(base)
    new = dict(base, status=change["status"], message="")
    if "factor" in change:
        new["cost"] = repr(opt * change["factor"])
    if "lb_factor" in change:
        new["lower_bound"] = repr(opt * change["lb_factor"])
    if change["status"] == "infeasible":
        new["cost"] = new["lower_bound"] = ""
    rows.append(new)
    _write(csv_path, rows)
    assert _figure5().main([*ARGS, "--out", str(tmp_path), "--replot"]) == 1
    err = capsys.readouterr().err
    assert "figure5: DISAGREEMENT: n=3 seed=0: " in err and expected in err
    assert not (tmp_path / "tiny.md").exists() and not (tmp_path / "tiny.png").exists()


@pytest.mark.parametrize("rel", [0.0, 1e-9, 9e-7, -9e-7])
def test_proofs_within_the_tolerance_agree(tiny: Path, tmp_path: Path, rel: float) -> None:
    """Tests that two proofs within 1e-6 relative of each other are one optimum, and the table is written."""
    csv_path = _copy(tiny, tmp_path)
    rows: list[dict[str, Any]] = _rows(csv_path)
    astar = next(r for r in rows if r["engine"] == "astar")
    rows.append(dict(astar, engine="smt", cost=repr(float(astar["cost"]) * (1 + rel)), expanded=""))
    _write(csv_path, rows)
    assert _figure5().main([*ARGS, "--out", str(tmp_path), "--replot"]) == 0
    assert "| 3 | smt | 20 | 1/1 | 0/1 | - |" in (tmp_path / "tiny.md").read_text()


def test_results_of_another_layout_are_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a CSV of the old column layout is not resumed into: one line naming the file and --fresh, exit 1."""
    old = tmp_path / "tiny.csv"
    old.write_text("n,seed,engine,status,cost,lower_bound,expanded,generated,time_s,stopped,time_limit_s\n"
                   "3,0,astar,optimal,1.0,1.0,3,10,0.01,,20.0\n")
    assert _figure5().main([*ARGS, "--out", str(tmp_path)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"figure5: {old}: its columns are not this script's (an older figure5.py wrote it); "
                   "use --fresh to start it over, --name for another file, or --replot to redraw it"]


def _row(n: int, seed: int, engine: str, status: str, cost: float | None, lb: float | None = None) -> dict[str, Any]:
    return {"n": n, "seed": seed, "engine": engine, "status": status, "cost": cost, "lower_bound": lb,
            "message": "", "stopped": "", "expanded": None, "time_s": 0.1, "time_limit_s": 1.0}


@given(
    opt=st.floats(min_value=1.0, max_value=1e5),
    wiggles=st.lists(st.floats(min_value=-0.45e-6, max_value=0.45e-6), min_size=1, max_size=4),
    off=st.floats(min_value=2e-6, max_value=0.5) | st.floats(min_value=-0.5, max_value=-2e-6),
    where=st.integers(min_value=0, max_value=4),
)
@settings(max_examples=60, deadline=None)
def test_agreement_property(opt: float, wiggles: list[float], off: float, where: int) -> None:
    """Tests on random optima: proofs within 1e-6 of each other agree; one 2e-6 or more off is named with its instance."""
    f5 = _figure5() if "bench_figure5" not in sys.modules else sys.modules["bench_figure5"]
    engines = ["exact", "astar", "smt", "auto", "lns"]
    rows = [_row(4, 7, engines[i], "optimal", opt * (1 + w)) for i, w in enumerate(wiggles)]
    rows.append(_row(4, 7, "ons", "feasible", opt * (1 + abs(off))))  # a heuristic plan above the optimum
    got = f5.optima(rows)
    assert got.problems == [] and abs(got.value[(4, 7)] - opt) <= 1e-6 * opt
    rows.insert(min(where, len(rows)), _row(4, 7, "other", "optimal", opt * (1 + off)))
    problems = f5.optima(rows).problems
    assert problems and all(p.startswith("n=4 seed=7: ") for p in problems)
    assert any("proved the optimum" in p for p in problems)


def test_dry_run_counts_and_writes_nothing(tiny: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that --dry-run counts the runs left and their limits, and writes no file (even with --fresh)."""
    csv_path = _copy(tiny, tmp_path)
    before = csv_path.read_bytes()
    f5 = _figure5()
    args = ["--sizes", "3", "4", "--seeds", "2", "--engines", "astar", "ons", "--time-limit", "20", "--name", "tiny",
            "--out", str(tmp_path), "--workers", "2", "--dry-run"]
    assert f5.main(args) == 0
    err = capsys.readouterr().err
    # 8 runs planned, astar and ons of n = 3 seed 0 already done: 6 x 20 s on 2 workers = 60 s
    assert "6 run(s) to do, 2 already in" in err and "at most 0.02 h of limits on 2 worker(s)" in err
    assert f5.main([*args, "--fresh"]) == 0
    assert "8 run(s) to do, 0 already in" in capsys.readouterr().err
    assert csv_path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["tiny.csv"]


def test_side_by_side_ratios_are_per_instance_and_marked_when_a_bound() -> None:
    """Tests the per-instance ratio: its median, ≥ when the slower engine stopped, instances without the faster left out."""
    f5 = _figure5() if "bench_figure5" not in sys.modules else sys.modules["bench_figure5"]
    rows = []
    for seed, (slow, fast, stopped) in enumerate([(10.0, 1.0, ""), (30.0, 1.0, "time limit"), (4.0, 2.0, "")]):
        rows.append(dict(_row(5, seed, "exact", "optimal", 1.0), time_s=slow, stopped=stopped))
        rows.append(dict(_row(5, seed, "astar", "optimal", 1.0), time_s=fast))
    rows.append(dict(_row(5, 3, "exact", "optimal", 1.0), time_s=99.0))  # no astar row: left out
    assert f5.per_instance_ratio(rows, 5, "exact", "astar") == (10.0, 3, True)
    assert f5.per_instance_ratio(rows[:2] + rows[4:6], 5, "exact", "astar") == (6.0, 2, False)
    rows[1]["stopped"] = "time limit"  # the faster one stopped on seed 0: that instance says nothing
    assert f5.per_instance_ratio(rows, 5, "exact", "astar") == (16.0, 2, True)

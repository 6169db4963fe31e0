"""Tests of solve's --seed, --initial and --gap (SPEC Section 7)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mocct_smt.cli import main
from mocct_smt.generate import generate_instance

ROUTING = Path(__file__).resolve().parents[1] / "domains" / "routing"
SOLO = Path(__file__).resolve().parents[1] / "domains" / "tiny" / "one-solo.yaml"


def _instance(tmp_path: Path, n: int = 3) -> Path:
    path = tmp_path / "i.json"
    path.write_text(json.dumps(generate_instance(n, 2, 0)))
    return path


def test_initial_plan_is_kept_when_nothing_cheaper_is_found(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that --initial with a plan of ons is never returned worse, and that the result validates."""
    inst = _instance(tmp_path)
    plan = tmp_path / "p.json"
    assert main(["solve", str(inst), "--engine", "ons", "-o", str(plan), "--quiet"]) == 0
    start = json.loads(plan.read_text())["cost"]
    for engine in ("lns", "auto", "ons", "astar"):
        assert main(["solve", str(inst), "--engine", engine, "--initial", str(plan), "--json", "--time-limit", "2"]) == 0
        doc = json.loads(capsys.readouterr().out)
        assert doc["cost"] <= start + 1e-9
        out = tmp_path / f"{engine}.json"
        out.write_text(json.dumps(doc))
        assert main(["verify", str(inst), str(out)]) == 0
        capsys.readouterr()


def test_an_invalid_initial_plan_is_an_input_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that an --initial plan the validator rejects ends with exit 1, one line naming the file, nothing written."""
    inst = _instance(tmp_path)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"steps": [[{"robots": ["r1"], "from": ["o1"], "anchor": "o1", "to": "nowhere"}]]}))
    out = tmp_path / "out.json"
    assert main(["solve", str(inst), "--initial", str(bad), "-o", str(out)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(bad) in err[0] and "--initial" in err[0]
    assert not out.exists()


@pytest.mark.parametrize(("flag", "value"), [("--gap", "-0.1"), ("--gap", "1.5"), ("--seed", "-1"), ("--seed", "x")])
def test_bad_option_values_are_usage_errors(tmp_path: Path, flag: str, value: str, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a gap outside [0, 1] or a seed that is not a whole number >= 0 is a usage error (exit 2)."""
    with pytest.raises(SystemExit) as exc:
        main(["solve", str(_instance(tmp_path)), flag, value])
    assert exc.value.code == 2
    assert flag in capsys.readouterr().err


def test_seed_makes_lns_repeatable(capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that lns with the same seed and the same iterations gives the same cost.

    PyVRP's share of the start is time-bound, so plans may differ in a tie;
    on this 12-customer instance it reaches its routes in a few hundredths of
    its 1.8 s (the issue's measurement: 0.04 s), far from the limit.
    """
    from mocct_smt.api import solve
    from mocct_smt.loader import load_instance

    inst = load_instance(ROUTING / "cvrp" / "E-n13-k4.yaml")
    a = solve(inst, "lns", time_limit=3, seed=3, max_iterations=3)
    b = solve(inst, "lns", time_limit=3, seed=3, max_iterations=3)
    assert a.cost == b.cost


def test_gap_one_stops_at_the_first_plan_with_a_bound(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that --gap 1 ends astar once it has a plan and a bound, as feasible (or optimal) with both numbers."""
    inst = _instance(tmp_path, 6)
    assert main(["solve", str(inst), "--engine", "astar", "--gap", "1", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["status"] in ("feasible", "optimal")
    assert doc["lower_bound"] is not None and doc["lower_bound"] <= doc["cost"]
    if doc["status"] == "feasible":
        assert doc["stats"]["stopped"] == "gap"


def _slow_load(monkeypatch: pytest.MonkeyPatch) -> None:
    """Loading an instance that asks no deadline for longer than any limit below (a 400-site file, 20 MB of spaces)."""
    import mocct_smt.loader as loader

    real = loader.read_instance_text

    def slow(text: str, source: str) -> object:
        n = 0
        while n < 10**10:  # minutes of pure Python: only the time limit ends it
            n += 1
        return real(text, source)

    monkeypatch.setattr(loader, "read_instance_text", slow)


def test_a_load_that_cannot_finish_in_time_ends_honestly(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """Tests that --time-limit includes loading: a load still running at the limit is stopped there, and the solve ends
    with no plan, status unknown, stopped: time limit, exit 4, as --json and -o give it (issue 34, item 3)."""
    _slow_load(monkeypatch)
    out = tmp_path / "plan.json"
    code = main(["solve", str(SOLO), "--time-limit", "0.2", "--json", "-o", str(out)])
    std = capsys.readouterr()
    assert code == 4
    doc = json.loads(std.out)
    assert doc == json.loads(out.read_text())
    assert (doc["instance"], doc["status"], doc["steps"], doc["stats"]["stopped"]) == (
        "one-solo", "unknown", None, "time limit")
    code = main(["solve", str(SOLO), "--time-limit", "0.2"])
    assert code == 4
    assert capsys.readouterr().out == (
        f"one-solo: unknown (engine auto): the time limit of 0.2 s ran out while loading {SOLO}; no plan\n")


def test_the_time_limit_counts_from_the_start_of_the_process(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """Tests that the seconds the process lived before loading count against --time-limit (a fake process age): past
    the limit, the load is stopped at once; within it, the engines get what is left."""
    import mocct_smt.api as api
    import mocct_smt.cli as cli

    monkeypatch.setattr(cli, "_lived", lambda started: 100.0)
    with monkeypatch.context() as m:
        _slow_load(m)
        assert main(["solve", str(SOLO), "--time-limit", "50", "--json"]) == 4
    assert json.loads(capsys.readouterr().out)["stats"]["stopped"] == "time limit"
    given: list[float] = []
    real = api.solve

    def spy(inst: object, engine: str, **kw: object) -> object:
        given.append(float(kw["time_limit"]))  # type: ignore[arg-type]
        return real(inst, engine, **kw)  # type: ignore[arg-type]

    monkeypatch.setattr(api, "solve", spy)
    monkeypatch.setattr(cli, "_lived", lambda started: 7.0)
    assert main(["solve", str(SOLO), "--time-limit", "10", "--quiet"]) == 0
    assert 0 < given[0] <= 3.0

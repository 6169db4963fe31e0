"""Tests of the SMT-LIB 2 export: a second solver (cvc5) confirms the smt engine's optima."""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from mocct_smt import solve
from mocct_smt.cli import main
from mocct_smt.encode.recheck import check_cvc5
from mocct_smt.encode.smtlib import HINTS, export_smtlib, hint_lines, scaled_bound
from mocct_smt.loader import load_instance
from mocct_smt.plan import Status
from tests.conftest import DOMAINS, SPEC_EXAMPLES

CASES = [
    SPEC_EXAMPLES / "ex02-merge-then-tow.yaml",
    SPEC_EXAMPLES / "ex03-dock-cost.yaml",
    SPEC_EXAMPLES / "ex11-split.yaml",
    DOMAINS / "tiny" / "skim-line.yaml",
]


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.stem)
def test_cvc5_confirms_optimum(path: Path) -> None:
    """Tests that cvc5 finds the export sat at the smt optimum and unsat one unit below."""
    inst = load_instance(path)
    # z3's own proof of the scaled optimum K (a plan meeting the bound proves the true one only)
    result = solve(inst, "smt", close_gap=False)
    assert result.status is Status.OPTIMAL and result.stats["proof"] == "search"
    best = result.stats["scaled_cost"]
    assert check_cvc5(export_smtlib(inst, inst.horizon, best)) == "sat"
    assert check_cvc5(export_smtlib(inst, inst.horizon, best - 1)) == "unsat"
    # the bound in distance units admits the optimal plan
    assert result.cost is not None and scaled_bound(result.cost) >= best


def test_cvc5_confirms_infeasible() -> None:
    """Tests that cvc5 finds no plan for the SPEC's infeasible example."""
    inst = load_instance(SPEC_EXAMPLES / "ex07-infeasible.yaml")
    assert solve(inst, "smt").status is Status.INFEASIBLE
    assert check_cvc5(export_smtlib(inst, inst.horizon)) == "unsat"


def test_export_smt_command(tmp_path: Path) -> None:
    """Tests that the export-smt command writes a script cvc5 answers."""
    out = tmp_path / "e.smt2"
    path = SPEC_EXAMPLES / "ex02-merge-then-tow.yaml"
    assert main(["export-smt", str(path), "--horizon", "2", "--bound", "642.655", "-o", str(out)]) == 0
    text = out.read_text()
    assert text.startswith("; mocct-smt encoding of 'ex02-merge-then-tow', horizon 2")
    assert check_cvc5(text) == "sat"
    assert main(["export-smt", str(path), "--horizon", "2", "--bound", "642.65", "-o", str(out)]) == 0
    assert check_cvc5(out.read_text()) == "unsat"


def _z3_answer(path: Path) -> str:
    import z3

    solver = z3.Solver()
    solver.from_file(str(path))
    return str(solver.check())


@pytest.mark.parametrize("seed", [0, 1])
def test_the_recipe_works_after_a_proof_by_the_bound(tmp_path: Path, seed: int) -> None:
    """Tests README's export-smt recipe on an optimum that smt proved by the bound: sat at stats.scaled_cost, unsat at stats.scaled_lower_bound - 1 (z3)."""
    from mocct_smt.generate import generate_instance, instance_to_yaml

    path = tmp_path / "two.yaml"
    path.write_text(instance_to_yaml(generate_instance(2, 2, seed)))
    result = solve(load_instance(path), "smt", time_limit=120)
    assert result.status is Status.OPTIMAL and result.stats["proof"] == "bound"
    k, low = result.stats["scaled_cost"], result.stats["scaled_lower_bound"]
    assert 0 < low <= k
    out = tmp_path / "q.smt2"
    assert main(["export-smt", str(path), "--bound-scaled", str(k), "-o", str(out)]) == 0
    assert _z3_answer(out) == "sat"
    assert main(["export-smt", str(path), "--bound-scaled", str(low - 1), "-o", str(out)]) == 0
    assert _z3_answer(out) == "unsat"


def test_a_search_proof_gives_one_k(tmp_path: Path) -> None:
    """Tests that after z3's own proof the two numbers are one: the scaled optimum K."""
    inst = load_instance(CASES[0])
    result = solve(inst, "smt", close_gap=False)
    assert result.stats["proof"] == "search"
    assert result.stats["scaled_lower_bound"] == result.stats["scaled_cost"]


def _cvc5_on(text: str) -> tuple[str, str]:
    """cvc5's answer to a script and its ``decision`` option once the script has run."""
    import cvc5

    tm = cvc5.TermManager()
    solver = cvc5.Solver(tm)
    symbols = cvc5.SymbolManager(tm)
    parser = cvc5.InputParser(solver, symbols)
    parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, text, "q.smt2")
    answer = ""
    while not (cmd := parser.nextCommand()).isNull():
        out = cmd.invoke(solver, symbols).strip()
        answer = out or answer
    return answer, solver.getOption("decision")


def test_export_smt_hints_flag(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests export-smt --hints: cvc5's or z3's option at the top, none without it, and an unknown solver refused."""
    out = tmp_path / "q.smt2"
    path = SPEC_EXAMPLES / "ex02-merge-then-tow.yaml"
    assert main(["export-smt", str(path), "--bound", "642.65", "-o", str(out), "--hints", "cvc5"]) == 0
    assert "(set-option :decision justification)\n(set-logic QF_LIA)" in out.read_text()
    assert check_cvc5(out.read_text()) == "unsat"
    assert main(["export-smt", str(path), "--bound", "642.65", "-o", str(out)]) == 0
    assert "set-option" not in out.read_text()
    assert main(["export-smt", str(path), "--bound", "642.65", "-o", str(out), "--hints", "z3"]) == 0
    assert "(set-option :sat.smt true)\n(set-logic QF_LIA)" in out.read_text()
    assert check_cvc5(out.read_text()) == "unsat"  # cvc5 answers unsupported to z3's option, and goes on
    out.unlink()
    with pytest.raises(SystemExit) as exc:
        main(["export-smt", str(path), "-o", str(out), "--hints", "yices"])
    assert exc.value.code == 2 and not out.exists()
    # the command line's choices are the API's HINTS
    assert "argument --hints: invalid choice: 'yices' (choose from 'cvc5', 'z3')" in capsys.readouterr().err
    assert set(HINTS) == {"cvc5", "z3"}
    with pytest.raises(ValueError, match="hints must be one of cvc5, z3, got 'yices'"):
        export_smtlib(load_instance(path), 2, hints="yices")


def _z3_command_on(text: str) -> tuple[str, str]:
    """The z3 executable's answer to a script, and which core answered (its statistics' decision counter)."""
    with tempfile.NamedTemporaryFile("w", suffix=".smt2") as tmp:
        tmp.write(text)
        tmp.flush()
        out = subprocess.run([str(Path(sys.executable).parent / "z3"), "-st", tmp.name],
                             capture_output=True, text=True, timeout=120, check=False).stdout
    keys = {line.split()[0].strip("(") for line in out.splitlines()[1:] if line.strip()}
    core = "sat" if ":sat-decisions" in keys else "classic" if ":decisions" in keys else "?"
    return out.splitlines()[0], core


#: per solver of HINTS: how to ask it (its answer, and what it searched with), and that without and with the hint
HINT_READERS = {"cvc5": (_cvc5_on, "internal", "justification"), "z3": (_z3_command_on, "classic", "sat")}


@pytest.mark.parametrize("hints", sorted(HINTS))
@pytest.mark.parametrize("path", CASES[:3], ids=lambda p: p.stem)
def test_hints_change_the_search_not_the_question(path: Path, hints: str) -> None:
    """Tests that each solver's hints add its option lines and a comment only, it takes them, and it answers alike."""
    ask, plain_search, hinted_search = HINT_READERS[hints]
    inst = load_instance(path)
    best = solve(inst, "smt", close_gap=False).stats["scaled_cost"]
    for bound, answer in ((best, "sat"), (best - 1, "unsat")):
        plain = export_smtlib(inst, inst.horizon, bound)
        hinted = export_smtlib(inst, inst.horizon, bound, hints=hints)
        added = [line for line in hinted.splitlines() if line not in plain.splitlines()]
        assert added == [f"; hints: {hints}'s own options (other solvers may answer unsupported, or print an error, "
                         "and go on)", *hint_lines(hints).splitlines()]
        assert [line for line in hinted.splitlines() if line not in added] == plain.splitlines()
        assert ask(plain) == (answer, plain_search)
        assert ask(hinted) == (answer, hinted_search)

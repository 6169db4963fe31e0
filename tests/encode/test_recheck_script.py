"""Tests of encodings/recheck.py: each solver's answers to the corpus against expected.json, with and without hints."""

from __future__ import annotations

import gzip
import importlib.util
import subprocess
import sys
from pathlib import Path
from types import ModuleType

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _recheck(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(ROOT / "encodings" / "recheck.py"), *args],
                          capture_output=True, text=True, timeout=300, check=False)


def test_z3_hints_recheck_the_corpus_files_alike() -> None:
    """Tests that --z3-hints answers the small files as expected.json says, beside the z3 the search finds."""
    proc = _recheck("--z3-hints", "--only", "one-solo", "ex07-infeasible")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    lines = proc.stdout.splitlines()
    plain = [line for line in lines if line.split()[0] == "z3"]
    hinted = [line for line in lines if line.startswith(f"{Path(sys.executable).parent / 'z3'} (hints) ")]
    for mine in (plain, hinted):
        # one-solo's .opt (sat) and .below (unsat), ex07's .none (unsat)
        assert len(mine) == 3 and all(line.rstrip().split()[-2] == "ok" for line in mine), proc.stdout
    assert "MISMATCH" not in proc.stdout


def test_z3_hints_use_the_z3_command_given(tmp_path: Path) -> None:
    """Tests that with --solver, --z3-hints leads the file into that z3 command line, its options kept."""
    # a stand-in z3: unsat only with its -T:60 and a file that starts with the hint line, sat otherwise
    z3 = tmp_path / "z3"
    z3.write_text(f"#!{sys.executable}\nimport sys\ntext = open(sys.argv[-1]).read()\n"
                  "print('unsat' if '-T:60' in sys.argv and text.startswith('(set-option :sat.smt true)') else 'sat')\n")
    z3.chmod(0o755)
    proc = _recheck("--solver", f"{z3} -T:60", "--z3-hints", "--only", "one-solo.below")
    lines = proc.stdout.splitlines()
    assert len(lines) == 2, proc.stdout + proc.stderr
    # the command as given answers the plain file (sat: a mismatch), the hinted row the led file
    assert lines[0].startswith(f"{z3} -T:60 ") and "MISMATCH" in lines[0]
    assert lines[1].startswith(f"{z3} -T:60 (hints) ") and lines[1].rstrip().split()[-2] == "ok"
    assert proc.returncode == 1


def test_z3_hints_without_any_z3_stop_before_checking(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that --z3-hints with no z3 to run says so in one line and exits 1, before any file is checked."""
    script = _script()
    monkeypatch.setattr(script, "_find", lambda name: None)
    monkeypatch.setattr(sys, "argv", ["recheck.py", "--z3-hints", "--only", "one-solo"])
    assert script.main() == 1
    assert capsys.readouterr().out == "recheck.py: --z3-hints: no z3 found; pass --solver 'PATH/z3 ...'\n"


def _script() -> ModuleType:
    """encodings/recheck.py, loaded as a module."""
    spec = importlib.util.spec_from_file_location("recheck_script", ROOT / "encodings" / "recheck.py")
    assert spec is not None and spec.loader is not None
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    return script


def test_the_hint_lines_lead_the_text_a_command_reads(tmp_path: Path) -> None:
    """Tests that _answer gives a command the file led by the hint lines (plain or gzipped), and the file alone without."""
    script = _script()
    # a stand-in solver: sat when its file starts with z3's hint line
    probe = [sys.executable, "-c", "import sys; print('sat' if open(sys.argv[1]).read().startswith("
             "'(set-option :sat.smt true)') else 'unsat')"]
    text = (ROOT / "encodings" / "corpus" / "one-solo.below.smt2").read_text()
    plain, packed = tmp_path / "q.smt2", tmp_path / "q.smt2.gz"
    plain.write_text(text)
    packed.write_bytes(gzip.compress(text.encode()))
    lead = script.hint_lines("z3")
    for path in (plain, packed):
        assert script._answer(probe, path, 60, lead) == "sat"
        assert script._answer(probe, path, 60) == "unsat"

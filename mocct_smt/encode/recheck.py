"""Re-check exported SMT-LIB 2 files with a second solver.

:func:`check_cvc5` runs cvc5 (the PyPI package) in process through its
SMT-LIB parser; :func:`check_command` runs any solver executable that reads
an SMT-LIB file and prints ``sat``/``unsat`` (z3, cvc5, yices-smt2, ...), and
:func:`check_command_text` the same on a script held in memory.
"""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

__all__ = ["check_command", "check_command_text", "check_cvc5"]


def check_cvc5(text: str, time_limit_s: float | None = None) -> str:
    """The answer of cvc5 to an SMT-LIB 2 script: ``sat``, ``unsat`` or ``unknown``."""
    import cvc5

    tm = cvc5.TermManager()
    solver = cvc5.Solver(tm)
    if time_limit_s is not None:
        solver.setOption("tlimit-per", str(int(time_limit_s * 1000)))
    sm = cvc5.SymbolManager(tm)
    parser = cvc5.InputParser(solver, sm)
    parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, text, "export.smt2")
    answer = "unknown"
    while True:
        cmd = parser.nextCommand()
        if cmd.isNull():
            break
        out = cmd.invoke(solver, sm).strip()
        if out in ("sat", "unsat", "unknown"):
            answer = out
    return answer


def check_command(command: list[str], path: str | Path, time_limit_s: float | None = None) -> str:
    """The first ``sat``/``unsat``/``unknown`` line a solver command prints for ``path``; ``unknown`` past the limit."""
    try:
        proc = subprocess.run(
            [*command, str(path)], capture_output=True, text=True, timeout=time_limit_s, check=False
        )
    except subprocess.TimeoutExpired:
        return "unknown"
    for line in proc.stdout.splitlines():
        if line.strip() in ("sat", "unsat", "unknown"):
            return line.strip()
    return "unknown"


def check_command_text(command: list[str], text: str, time_limit_s: float | None = None) -> str:
    """:func:`check_command` on the script ``text``, written to a temporary file for the solver."""
    with tempfile.NamedTemporaryFile("w", suffix=".smt2") as tmp:
        tmp.write(text)
        tmp.flush()
        return check_command(command, tmp.name, time_limit_s)

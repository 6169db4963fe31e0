"""Re-check encodings/corpus with any SMT solver: each file's answer against expected.json.

    .venv/bin/python encodings/recheck.py                 # every solver found: z3, cvc5, yices-smt2, ...
    .venv/bin/python encodings/recheck.py --solver "z3 -T:60"
    .venv/bin/python encodings/recheck.py --cvc5-python   # cvc5 from PyPI, in process
    .venv/bin/python encodings/recheck.py --cvc5-hints    # the same, with export-smt --hints cvc5's options
    .venv/bin/python encodings/recheck.py --z3-hints      # z3, with export-smt --hints z3's options

Exit code 0 when every answer matches, 1 otherwise.
"""

from __future__ import annotations

import argparse
import gzip
import json
import shlex
import shutil
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from mocct_smt.encode.recheck import check_command, check_command_text, check_cvc5  # noqa: E402
from mocct_smt.encode.smtlib import hint_lines  # noqa: E402

KNOWN = ["z3", "cvc5", "yices-smt2", "mathsat", "opensmt"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--solver", action="append", help="a solver command line (repeatable)")
    ap.add_argument("--cvc5-python", action="store_true", help="also check with the cvc5 Python package")
    ap.add_argument("--cvc5-hints", action="store_true",
                    help="also check with the cvc5 Python package, the file led by export-smt --hints cvc5's options")
    ap.add_argument("--z3-hints", action="store_true",
                    help="also check with z3, the file led by export-smt --hints z3's options: the first "
                    "--solver command whose program is z3, else z3 on the PATH or beside this Python")
    ap.add_argument("--time-limit", type=float, default=120.0)
    ap.add_argument("--only", nargs="+", help="check only the files whose names contain one of these")
    args = ap.parse_args()
    expected = json.loads((HERE / "corpus" / "expected.json").read_text())
    # (label, command line, or None for cvc5 in process with the lines that lead its file)
    solvers: list[tuple[str, list[str] | None, str]] = []
    for cmd in args.solver or []:
        solvers.append((cmd, shlex.split(cmd), ""))
    if not args.solver:
        for name in KNOWN:
            if exe := _find(name):
                solvers.append((name, [exe], ""))
    if args.cvc5_python:
        solvers.append(("cvc5 (python)", None, ""))
    if args.cvc5_hints:
        solvers.append(("cvc5 (hints)", None, hint_lines("cvc5")))
    if args.z3_hints:
        z3 = next((cmd for _, cmd, _ in solvers if cmd and Path(cmd[0]).name == "z3"), None)
        if z3 is None:
            found = _find("z3")
            if found is None:
                print("recheck.py: --z3-hints: no z3 found; pass --solver 'PATH/z3 ...'")
                return 1
            z3 = [found]
        solvers.append((f"{shlex.join(z3)} (hints)", z3, hint_lines("z3")))
    if not solvers:
        print("no solver found; pass --solver CMD, --cvc5-python, --cvc5-hints or --z3-hints")
        return 1
    bad = 0
    for label, cmd, lead in solvers:
        for name, exp in sorted(expected.items()):
            if args.only and not any(part in name for part in args.only):
                continue
            path = HERE / "corpus" / name
            t = time.perf_counter()
            got = _answer(cmd, path, args.time_limit, lead)
            ok = got == exp["answer"]
            bad += not ok
            print(f"{label:14s} {name:36s} {got:7s} expected {exp['answer']:5s} "
                  f"{'ok' if ok else 'MISMATCH'}  {time.perf_counter() - t:.2f}s")
    return 1 if bad else 0


def _find(name: str) -> str | None:
    """A solver executable on the PATH, or beside this Python (the virtual environment's z3)."""
    beside = Path(sys.executable).parent / name
    return shutil.which(name) or (str(beside) if beside.exists() else None)


def _answer(cmd: list[str] | None, path: Path, time_limit: float, lead: str = "") -> str:
    """One solver's answer to one corpus file (a ``.gz`` file is unpacked first; ``lead`` leads its text)."""
    as_is = cmd is not None and not lead and path.suffix != ".gz"  # a command reads the file itself
    text = "" if as_is else lead + (gzip.decompress(path.read_bytes()).decode() if path.suffix == ".gz"
                                    else path.read_text())
    if cmd is None:
        return check_cvc5(text, time_limit)
    try:
        return check_command(cmd, path, time_limit) if as_is else check_command_text(cmd, text, time_limit)
    except OSError as exc:  # a command that cannot run ends the check
        raise SystemExit(f"recheck.py: cannot run {cmd[0]!r}: {exc.strerror}") from None


if __name__ == "__main__":
    raise SystemExit(main())

"""Re-check encodings/corpus with any SMT solver: each file's answer against expected.json.

    .venv/bin/python encodings/recheck.py                 # every solver found: z3, cvc5, yices-smt2, ...
    .venv/bin/python encodings/recheck.py --solver "z3 -T:60"
    .venv/bin/python encodings/recheck.py --cvc5-python   # cvc5 from PyPI, in process

Exit code 0 when every answer matches, 1 otherwise.
"""

from __future__ import annotations

import argparse
import json
import shlex
import shutil
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from mocct_smt.encode.recheck import check_command, check_cvc5  # noqa: E402

KNOWN = ["z3", "cvc5", "yices-smt2", "mathsat", "opensmt"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--solver", action="append", help="a solver command line (repeatable)")
    ap.add_argument("--cvc5-python", action="store_true", help="also check with the cvc5 Python package")
    ap.add_argument("--time-limit", type=float, default=120.0)
    args = ap.parse_args()
    expected = json.loads((HERE / "corpus" / "expected.json").read_text())
    solvers: list[tuple[str, list[str] | None]] = []
    for cmd in args.solver or []:
        solvers.append((cmd, shlex.split(cmd)))
    if not args.solver:
        bindir = Path(sys.executable).parent
        for name in KNOWN:
            exe = shutil.which(name) or (str(bindir / name) if (bindir / name).exists() else None)
            if exe:
                solvers.append((name, [exe]))
    if args.cvc5_python:
        solvers.append(("cvc5 (python)", None))
    if not solvers:
        print("no solver found; pass --solver CMD or --cvc5-python")
        return 1
    bad = 0
    for label, cmd in solvers:
        for name, exp in sorted(expected.items()):
            path = HERE / "corpus" / name
            t = time.perf_counter()
            if cmd is None:
                got = check_cvc5(path.read_text(), args.time_limit)
            else:
                got = check_command(cmd, path, args.time_limit)
            ok = got == exp["answer"]
            bad += not ok
            print(f"{label:14s} {name:36s} {got:7s} expected {exp['answer']:5s} "
                  f"{'ok' if ok else 'MISMATCH'}  {time.perf_counter() - t:.2f}s")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())

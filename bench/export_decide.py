"""The exported optimality question decided from the file alone: z3 and cvc5 on Figure 5's ``.below``.

For each seed of the Figure 5 setting (``mocct-smt generate --objects N
--robots 2 --seed S``, ``combine`` as given) the ``smt`` engine proves the
encoding's scaled optimum ``K`` (``close_gap=False``: z3's own proof, so
``K`` is exact), and the SMT-LIB question ``cost <= K - 1`` is exported with
the static bounds (the export's default) or without them. z3 (the command
line, ``-T:LIMIT``) and cvc5 (the PyPI package, ``tlimit-per``) answer it from
the file alone, one after the other, so they are measured side by side;
``cvc5-hints`` is cvc5 on the same question exported with ``hints="cvc5"``
(``export-smt --hints cvc5``: cvc5's justification decisions set in the file), and
``z3-hints`` z3 on it exported with ``hints="z3"`` (z3's SAT-based core). The
answer must be ``unsat`` or ``unknown``: a ``sat`` is a wrong answer, printed,
and the script exits 1.

    .venv/bin/python bench/export_decide.py --n 6 --seeds 10 --time-limit 60
    .venv/bin/python bench/export_decide.py --n 6 --seeds 3 --bounds none --tag export_decide_none
    .venv/bin/python bench/export_decide.py --n 6 --solvers z3 cvc5 cvc5-hints --tag export_decide_hints
    .venv/bin/python bench/export_decide.py --n 6 --solvers z3 z3-hints --tag export_decide_z3hints

Writes ``bench/results/TAG.csv`` (every answer) and ``TAG.md`` (decided
counts and median times per solver; an undecided file counts as the limit).
"""

from __future__ import annotations

import argparse
import csv
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mocct_smt import Instance, solve  # noqa: E402
from mocct_smt.encode.recheck import check_command_text, check_cvc5  # noqa: E402
from mocct_smt.encode.smtlib import export_smtlib  # noqa: E402
from mocct_smt.generate import generate_instance  # noqa: E402
from mocct_smt.plan import Status  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "bench" / "results"
FIELDS = ["n", "combine", "seed", "bounds", "solver", "answer", "time_s", "bound_scaled"]
#: the solvers, each with the hints of the file it answers (export-smt --hints)
SOLVER_HINTS: dict[str, str | None] = {"z3": None, "cvc5": None, "cvc5-hints": "cvc5", "z3-hints": "z3"}


def _decide(solver: str, text: str, limit: float) -> tuple[str, float]:
    """One solver's answer to ``text`` and its wall time."""
    start = time.perf_counter()
    if solver.startswith("cvc5"):
        answer = check_cvc5(text, limit)
    else:
        z3 = Path(sys.executable).parent / "z3"
        answer = check_command_text([str(z3), f"-T:{int(limit)}"], text, limit + 10)
    return answer, min(time.perf_counter() - start, limit)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=6)
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--combine", default="max", choices=["max", "sum"])
    ap.add_argument("--bounds", default="static", choices=["static", "none"])
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--solvers", nargs="+", default=["z3", "cvc5"], choices=list(SOLVER_HINTS))
    ap.add_argument("--tag", default="export_decide")
    args = ap.parse_args(argv)
    rows: list[dict[str, object]] = []
    wrong = 0
    for seed in range(args.seeds):
        inst = Instance.from_dict(generate_instance(args.n, 2, seed, combine=args.combine))
        res = solve(inst, "smt", close_gap=False, time_limit=600)
        if res.status is not Status.OPTIMAL:
            print(f"seed {seed}: smt {res.status.value}, skipped")
            continue
        k = int(res.stats["scaled_cost"])
        texts: dict[str | None, str] = {}
        for solver in args.solvers:
            hints = SOLVER_HINTS[solver]
            if hints not in texts:
                texts[hints] = export_smtlib(inst, inst.horizon, k - 1, bounds=args.bounds, hints=hints)
            answer, took = _decide(solver, texts[hints], args.time_limit)
            wrong += answer == "sat"
            rows.append({"n": args.n, "combine": args.combine, "seed": seed, "bounds": args.bounds,
                         "solver": solver, "answer": answer, "time_s": round(took, 2), "bound_scaled": k - 1})
            print(f"seed {seed} {solver}: {answer} in {took:.2f} s", flush=True)
    _write(args, rows)
    if wrong:
        print(f"{wrong} wrong answers (sat below a proven optimum)")
    return 1 if wrong else 0


def _write(args: argparse.Namespace, rows: list[dict[str, object]]) -> None:
    with (RESULTS / f"{args.tag}.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)
    lines = [f"### Figure 5 n = {args.n}, {args.combine}, `.below` with bounds {args.bounds}, "
             f"limit {args.time_limit:g} s", "",
             "| solver | decided (unsat) | median s | max s |", "|---|---|---|---|"]
    for solver in args.solvers:
        mine = [r for r in rows if r["solver"] == solver]
        if not mine:
            continue
        times = [float(r["time_s"]) if r["answer"] == "unsat" else args.time_limit for r in mine]  # type: ignore[arg-type]
        done = sum(r["answer"] == "unsat" for r in mine)
        lines.append(f"| {solver} | {done}/{len(mine)} | {statistics.median(times):.2f} | {max(times):.2f} |")
    (RESULTS / f"{args.tag}.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    raise SystemExit(main())

"""smt against exact on the paper's Section 6.1 setting (issue 3's benchmark).

Two robots at the centre of a 300 × 300 arena, C1 = 1, C2 = 3, L = 100, goal
F1, ``combine: max``, horizon auto (= n); n objects, seeds 0..S-1. Both
engines run in this one process, one after the other, on the same instance,
each with the same time limit. Prints per n the median time of each (a run
that hits the limit counts as the limit), their ratio, the number proven
optimal, and the states ``exact`` expanded; writes the table as markdown.

    .venv/bin/python bench/smt_vs_exact.py --n 4 5 6 --seeds 10 --time-limit 60
    .venv/bin/python bench/smt_vs_exact.py --n 5 --seeds 5 --variants   # encoding refinements A/B
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mocct_smt import solve  # noqa: E402
from mocct_smt.engines.smt import solve_smt  # noqa: E402
from mocct_smt.generate import generate_instance  # noqa: E402
from mocct_smt.model import Instance  # noqa: E402
from mocct_smt.plan import Status  # noqa: E402

VARIANTS = {
    "plain": {"symmetry": False, "cost_to_go": False},
    "symmetry": {"symmetry": True, "cost_to_go": False},
    "cost-to-go": {"symmetry": False, "cost_to_go": True},
    "both": {"symmetry": True, "cost_to_go": True},
}


def engines_table(ns: list[int], seeds: int, limit: float) -> list[str]:
    rows = [
        "| n | smt median s | exact median s | exact / smt | smt optimal | exact optimal | exact expanded (median) | same cost |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for n in ns:
        ts, te, exp, so, eo, same = [], [], [], 0, 0, 0
        for seed in range(seeds):
            inst = Instance.from_dict(generate_instance(n, 2, seed))
            t = time.perf_counter()
            rs = solve(inst, "smt", time_limit=limit)
            ts.append(min(time.perf_counter() - t, limit))
            t = time.perf_counter()
            re = solve(inst, "exact", time_limit=limit)
            te.append(min(time.perf_counter() - t, limit))
            exp.append(re.stats.get("expanded", 0))
            so += rs.status is Status.OPTIMAL
            eo += re.status is Status.OPTIMAL
            if rs.status is re.status is Status.OPTIMAL and abs(rs.cost - re.cost) <= 1e-6 * re.cost:
                same += 1
            print(f"n={n} seed={seed} smt {rs.status.value} {ts[-1]:.2f}s  exact {re.status.value} {te[-1]:.2f}s", flush=True)
        ms, me = statistics.median(ts), statistics.median(te)
        rows.append(
            f"| {n} | {ms:.2f} | {me:.2f} | {me / ms:.2f} | {so}/{seeds} | {eo}/{seeds} "
            f"| {statistics.median(exp):.0f} | {same} |"
        )
        print(rows[-1], flush=True)
    return rows


def variants_table(ns: list[int], seeds: int, limit: float) -> list[str]:
    rows = ["| n | " + " | ".join(f"{k} median s" for k in VARIANTS) + " |", "|---" * (len(VARIANTS) + 1) + "|"]
    for n in ns:
        times: dict[str, list[float]] = {k: [] for k in VARIANTS}
        for seed in range(seeds):
            inst = Instance.from_dict(generate_instance(n, 2, seed))
            # round-robin so that load from other processes hits every variant alike
            for k, opts in VARIANTS.items():
                t = time.perf_counter()
                solve_smt(inst, limit, **opts)
                times[k].append(min(time.perf_counter() - t, limit))
            print(f"n={n} seed={seed} " + " ".join(f"{k}={v[-1]:.2f}" for k, v in times.items()), flush=True)
        rows.append(f"| {n} | " + " | ".join(f"{statistics.median(v):.2f}" for v in times.values()) + " |")
        print(rows[-1], flush=True)
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, nargs="+", default=[4, 5, 6, 7, 8])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--variants", action="store_true", help="compare the smt encoding refinements instead")
    ap.add_argument("-o", "--output", help="write the markdown table here")
    args = ap.parse_args(argv)
    rows = (variants_table if args.variants else engines_table)(args.n, args.seeds, args.time_limit)
    text = "\n".join(rows) + "\n"
    print(text)
    if args.output:
        Path(args.output).write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

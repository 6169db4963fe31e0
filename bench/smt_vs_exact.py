"""smt against exact on the paper's Section 6.1 setting (the first benchmark of the smt engine).

Two robots at the centre of a 300 × 300 arena, C1 = 1, C2 = 3, L = 100, goal
F1, ``combine: max``, horizon auto (= n); n objects, seeds 0..S-1. Both
engines run one after the other on the same instance, each in its own process
through the executor of ``mocct-smt batch`` (``--workers``, ``--scheduler``),
each with the same time limit. Prints per n the median time of each (a run
that hits the limit counts as the limit), their ratio, the number proven
optimal, and the states ``exact`` expanded; writes the table as markdown.

    .venv/bin/python bench/smt_vs_exact.py --n 4 5 6 --seeds 10 --time-limit 60
    .venv/bin/python bench/smt_vs_exact.py --n 5 --seeds 5 --variants   # encoding refinements A/B
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mocct_smt.batch import Run, RunResult, execute  # noqa: E402
from mocct_smt.generate import generate_instance  # noqa: E402
from mocct_smt.plan import Status  # noqa: E402

VARIANTS = {
    "plain": {"symmetry": False, "cost_to_go": False},
    "symmetry": {"symmetry": True, "cost_to_go": False},
    "cost-to-go": {"symmetry": False, "cost_to_go": True},
    "both": {"symmetry": True, "cost_to_go": True},
}


def _runs(ns: list[int], seeds: int, limit: float, variants: dict[str, dict[str, bool]],
          workers: int, scheduler: str | None) -> dict[tuple[int, int, str], RunResult]:
    """Every (n, seed, variant) run through the shared executor of ``mocct-smt batch``.

    A variant is an engine name and its options; the runs of one instance are
    submitted one after the other (round-robin over the variants, so that load
    from other processes hits every variant alike), one at a time by default.
    """
    runs = []
    for n in ns:
        for seed in range(seeds):
            text = json.dumps(generate_instance(n, 2, seed))
            for name, opts in variants.items():
                engine = "smt" if name not in ("smt", "exact") else name
                runs.append(Run(key=f"{n}:{seed}:{name}", engine=engine, source=f"n{n}-s{seed}", text=text,
                                time_limit=limit, options=opts))
    out: dict[tuple[int, int, str], RunResult] = {}

    def keep(r: Run, res: RunResult) -> None:
        n, seed, name = r.key.split(":")
        out[(int(n), int(seed), name)] = res
        print(f"n={n} seed={seed} {name} {res.status} {min(res.time_s or limit, limit):.2f}s"
              + (f" ({res.message})" if res.message else ""), flush=True)

    execute(runs, keep, workers=workers, scheduler=scheduler, label="smt_vs_exact", progress=False)
    return out


def engines_table(ns: list[int], seeds: int, limit: float, workers: int = 1,
                  scheduler: str | None = None) -> list[str]:
    rows = [
        "| n | smt median s | exact median s | exact / smt | smt optimal | exact optimal | exact expanded (median) | same cost |",
        "|---|---|---|---|---|---|---|---|",
    ]
    got = _runs(ns, seeds, limit, {"smt": {}, "exact": {}}, workers, scheduler)
    for n in ns:
        ts, te, exp, so, eo, same = [], [], [], 0, 0, 0
        for seed in range(seeds):
            rs, re = got[(n, seed, "smt")], got[(n, seed, "exact")]
            # a run that hits the limit counts as the limit
            ts.append(min(rs.time_s if rs.time_s is not None else limit, limit))
            te.append(min(re.time_s if re.time_s is not None else limit, limit))
            exp.append(re.stats.get("expanded", 0))
            so += rs.status == Status.OPTIMAL.value
            eo += re.status == Status.OPTIMAL.value
            if (rs.status == re.status == Status.OPTIMAL.value and rs.cost is not None and re.cost is not None
                    and abs(rs.cost - re.cost) <= 1e-6 * re.cost):
                same += 1
        ms, me = statistics.median(ts), statistics.median(te)
        rows.append(
            f"| {n} | {ms:.2f} | {me:.2f} | {me / ms:.2f} | {so}/{seeds} | {eo}/{seeds} "
            f"| {statistics.median(exp):.0f} | {same} |"
        )
        print(rows[-1], flush=True)
    return rows


def variants_table(ns: list[int], seeds: int, limit: float, workers: int = 1,
                   scheduler: str | None = None) -> list[str]:
    rows = ["| n | " + " | ".join(f"{k} median s" for k in VARIANTS) + " |", "|---" * (len(VARIANTS) + 1) + "|"]
    got = _runs(ns, seeds, limit, VARIANTS, workers, scheduler)
    for n in ns:
        times: dict[str, list[float]] = {k: [] for k in VARIANTS}
        for seed in range(seeds):
            for k in VARIANTS:
                t = got[(n, seed, k)].time_s
                times[k].append(min(t if t is not None else limit, limit))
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
    ap.add_argument("--workers", type=int, default=1, help="runs at a time on a local Dask cluster (default 1)")
    ap.add_argument("--scheduler", metavar="ADDRESS", help="run on this Dask cluster instead (tcp://HOST:PORT)")
    args = ap.parse_args(argv)
    table = variants_table if args.variants else engines_table
    rows = table(args.n, args.seeds, args.time_limit, args.workers, args.scheduler)
    text = "\n".join(rows) + "\n"
    print(text)
    if args.output:
        Path(args.output).write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""pddl:symk-opt against the project's optimal engines (issue 5's benchmark).

The paper's Section 6.1 setting with ``combine: sum``: two robots at the
centre of a 300 × 300 arena, C1 = 1, C2 = 3, L = 100, goal F1, horizon auto;
n objects, seeds 0..S-1 (``mocct-smt generate``). Every engine runs one
after the other on the same instance, each in its own process through the
executor of ``mocct-smt batch`` (``--workers``, default 1, or ``--scheduler``
for a Dask cluster), with the same time limit; a run that hits the limit counts as the limit (so medians of stopped
runs are lower bounds), a solved run counts its real time (UP writes the PDDL
before its timeout starts, so a planner may finish a little past the limit). An engine stopped on ``--give-up`` seeds of one n is
not run on the rest of that n nor on larger n (the machine is shared).
Also records the ground actions of the classical PDDL export.

    .venv/bin/python bench/pddl_vs_optimal.py --n 4 5 6 7 8 --seeds 10 --time-limit 20

Writes ``bench/results/pddl_vs_optimal.csv`` (one row per run) and
``bench/results/pddl_vs_optimal.md`` (the table).
"""

from __future__ import annotations

import argparse
import csv
import json
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mocct_smt.batch import Run, RunResult, dask_client, execute  # noqa: E402
from mocct_smt.engines import ENGINES  # noqa: E402
from mocct_smt.generate import generate_instance  # noqa: E402
from mocct_smt.model import Instance  # noqa: E402
from mocct_smt.pddl import GroundingCapError, build_task  # noqa: E402
from mocct_smt.plan import Status  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results"


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, nargs="+", default=[4, 5, 6, 7, 8])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--time-limit", type=float, default=20.0)
    ap.add_argument("--give-up", type=int, default=3)
    ap.add_argument("--engines", nargs="+", default=["pddl:symk-opt", "exact", "astar", "smt"])
    ap.add_argument("--workers", type=int, default=1, help="runs at a time on a local Dask cluster (default 1)")
    ap.add_argument("--scheduler", metavar="ADDRESS", help="run on this Dask cluster instead (tcp://HOST:PORT)")
    args = ap.parse_args(argv)
    with dask_client(args.scheduler, args.workers) as client:
        return sweep(args, client)


def sweep(args: argparse.Namespace, client: object) -> int:
    """The benchmark, one instance at a time (the engines dropped so far are not run)."""
    engines = [e for e in args.engines if e in ENGINES]
    limit = args.time_limit
    RESULTS.mkdir(parents=True, exist_ok=True)
    rows: list[dict[str, object]] = []
    dropped: set[str] = set()
    table = [
        "| n | ground actions (median) | "
        + " | ".join(f"{e} median s (optimal)" for e in engines)
        + " | " + " | ".join(f"{e} / symk" for e in engines if e != "pddl:symk-opt") + " | same optimum |",
        "|---|---|" + "---|" * (len(engines) + len(engines) - 1) + "---|",
    ]
    for n in args.n:
        times: dict[str, list[float]] = {e: [] for e in engines}
        optimal: dict[str, int] = dict.fromkeys(engines, 0)
        stopped: dict[str, int] = dict.fromkeys(engines, 0)
        actions: list[int] = []
        same = compared = 0
        for seed in range(args.seeds):
            data = generate_instance(n, 2, seed, combine="sum")
            inst = Instance.from_dict(data)
            t = time.perf_counter()
            try:
                actions.append(build_task(inst).n_actions)
            except GroundingCapError as exc:
                actions.append(exc.size)
            t_build = time.perf_counter() - t
            costs: dict[str, float] = {}
            text = json.dumps(data)
            runs = [Run(key=e, engine=e, source=f"n{n}-s{seed}", text=text, time_limit=limit)
                    for e in engines if e not in dropped]
            got: dict[str, RunResult] = {}
            execute(runs, lambda run, res, into=got: into.__setitem__(run.engine, res), client=client,
                    progress=False)
            for run in runs:
                e, r = run.engine, got[run.engine]
                if r.failed or r.reason:  # recorded, not fatal: one failed run must not lose the table
                    print(f"n={n} seed={seed} {e}: error {r.message}", flush=True)
                    stopped[e] += 1
                    continue
                dt = r.time_s if r.time_s is not None else limit
                status = Status(r.status)
                if not status.has_plan or status is Status.FEASIBLE:
                    dt = min(dt, limit)  # stopped: counts as the limit
                times[e].append(dt)
                if status is Status.OPTIMAL and r.cost is not None:
                    optimal[e] += 1
                    costs[e] = r.cost
                elif status is Status.UNKNOWN or status is Status.FEASIBLE:
                    stopped[e] += 1
                rows.append(
                    {"n": n, "seed": seed, "engine": e, "status": status.value, "cost": r.cost,
                     "time_s": round(dt, 3), "ground_actions": actions[-1], "build_s": round(t_build, 3)}
                )
                print(f"n={n} seed={seed} {e}: {status.value} {dt:.2f}s cost {r.cost}", flush=True)
            if len(costs) >= 2:
                compared += 1
                ref = next(iter(costs.values()))
                same += all(abs(c - ref) <= 1e-6 * max(1.0, ref) for c in costs.values())
            for e in engines:
                if stopped[e] >= args.give_up:
                    dropped.add(e)
        cells = []
        for e in engines:
            if times[e]:
                cells.append(f"{statistics.median(times[e]):.2f} ({optimal[e]}/{len(times[e])})")
            else:
                cells.append("not run")
        ratios = []
        for e in engines:
            if e == "pddl:symk-opt":
                continue
            a, b = times[e], times.get("pddl:symk-opt", [])
            k = min(len(a), len(b))
            if k:
                ratios.append(f"{statistics.median(a[:k]) / max(statistics.median(b[:k]), 1e-9):.3f}")
            else:
                ratios.append("-")
        table.append(
            f"| {n} | {statistics.median(actions):.0f} | " + " | ".join(cells) + " | " + " | ".join(ratios)
            + f" | {same}/{compared} |"
        )
        write(rows, table, args, limit)
    print("\n".join(table))
    return 0


def write(rows: list[dict[str, object]], table: list[str], args: argparse.Namespace, limit: float) -> None:
    with open(RESULTS / "pddl_vs_optimal.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    head = (
        f"pddl:symk-opt vs optimal engines, combine: sum, seeds 0..{args.seeds - 1}, time limit {limit:g} s "
        f"(a stopped run counts as the limit; an engine stopped on {args.give_up} seeds is dropped for the rest)\n\n"
    )
    (RESULTS / "pddl_vs_optimal.md").write_text(head + "\n".join(table) + "\n")


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

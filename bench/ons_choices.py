"""The choices inside ``ons`` where the paper is silent: merge destinations and how the heuristic counts.

On the Figure 5 setting (n objects, m = 2, C1 = 1, C2 = 3, L = 100 cm, one
goal, F1; ``mocct-smt generate``), for every ``merge_sites`` (how many of the
nearest non-empty sites a motion may merge onto; ``all`` = every one) and
both heuristic counts (``sites``: each non-empty site once; ``objects``: the
paper's per-object sum), runs ``ons`` on seeds 0..S-1 and reports the mean
cost over ``astar``'s proven optimum of the same instance, and the median
``ons`` time beside the median ``astar`` time, each run in its own process
through the executor of ``mocct-smt batch``, one at a time (``--workers``,
``--scheduler``). A
second table times each variant on the paper's Section 6.3 size (n = 10,
m = 4, no optimum known), where the merge choice costs the most time.

Writes ``bench/results/ons_choices.md``.

Usage::

    .venv/bin/python bench/ons_choices.py [--sizes 4 5 6] [--seeds 10] [--time-limit 30]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mocct_smt import Status  # noqa: E402
from mocct_smt.batch import Run, RunResult, dask_client, execute  # noqa: E402
from mocct_smt.generate import generate_instance  # noqa: E402
from mocct_smt.io import write_atomic  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results"
MERGES: tuple[int | None, ...] = (0, 1, 2, 3, None)
COUNTS = ("sites", "objects")


def label(merge: int | None) -> str:
    return "all" if merge is None else str(merge)


def _solve_all(client: Any, runs: Sequence[Run]) -> list[RunResult]:
    """The runs' results, in the runs' order (each run in its own process)."""
    got: dict[str, RunResult] = {}
    execute(runs, lambda run, res: got.__setitem__(run.key, res), client=client, progress=False)
    return [got[r.key] for r in runs]


def _wall(res: RunResult, limit: float) -> float:
    return res.time_s if res.time_s is not None else limit


def quality_table(client: Any, sizes: list[int], seeds: int, limit: float) -> list[str]:
    rows = [
        "| n | merge_sites | heuristic | mean ons cost / optimum | worst | ons median s | astar median s | instances |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for n in sizes:
        texts = [json.dumps(generate_instance(n, 2, seed)) for seed in range(seeds)]
        opts = _solve_all(client, [Run(f"astar:{seed}", "astar", f"n{n}-s{seed}", text, time_limit=limit)
                                   for seed, text in enumerate(texts)])
        t_astar = [_wall(o, limit) for o in opts]
        solved = [(seed, o.cost) for seed, o in enumerate(opts) if o.status == Status.OPTIMAL.value and o.cost]
        for count in COUNTS:
            for merge in MERGES:
                runs = [Run(f"ons:{seed}", "ons", f"n{n}-s{seed}", texts[seed], time_limit=limit,
                            options={"heuristic": count, "merge_sites": merge}) for seed, _ in solved]
                got = _solve_all(client, runs)
                times = [_wall(g, limit) for g in got]
                ratios = [g.cost / best for g, (_, best) in zip(got, solved, strict=True)
                          if g.cost is not None and best]
                mean = f"{statistics.mean(ratios):.4f}" if ratios else "n/a"
                worst = f"{max(ratios):.3f}" if ratios else "n/a"
                rows.append(
                    f"| {n} | {label(merge)} | {count} | {mean} | {worst} | "
                    f"{statistics.median(times) if times else float('nan'):.3f} | {statistics.median(t_astar):.3f} | "
                    f"{len(ratios)}/{seeds} |"
                )
                print(rows[-1], flush=True)
    return rows


def speed_table(client: Any, seeds: int, limit: float) -> list[str]:
    rows = [
        "| n | m | merge_sites | heuristic | ons median s | ons max s | plans |",
        "|---|---|---|---|---|---|---|",
    ]
    texts = [json.dumps(generate_instance(10, 4, seed)) for seed in range(seeds)]
    for count in COUNTS:
        for merge in MERGES:
            got = _solve_all(client, [Run(f"ons:{seed}", "ons", f"n10-m4-s{seed}", text, time_limit=limit,
                                          options={"heuristic": count, "merge_sites": merge})
                                      for seed, text in enumerate(texts)])
            times = [_wall(g, limit) for g in got]
            plans = sum(g.plan is not None for g in got)
            rows.append(
                f"| 10 | 4 | {label(merge)} | {count} | {statistics.median(times):.3f} | "
                f"{max(times):.3f} | {plans}/{seeds} |"
            )
            print(rows[-1], flush=True)
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[4, 5, 6])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--time-limit", type=float, default=30.0, help="per run (astar and ons)")
    ap.add_argument("--speed-seeds", type=int, default=4, help="instances of n = 10, m = 4")
    ap.add_argument("--speed-limit", type=float, default=10.0, help="per ons run at n = 10, m = 4")
    ap.add_argument("--workers", type=int, default=1, help="runs at a time on a local Dask cluster (default 1)")
    ap.add_argument("--scheduler", metavar="ADDRESS", help="run on this Dask cluster instead (tcp://HOST:PORT)")
    args = ap.parse_args(argv)
    with dask_client(args.scheduler, args.workers) as client:
        quality = quality_table(client, args.sizes, args.seeds, args.time_limit)
        speed = speed_table(client, args.speed_seeds, args.speed_limit)
    lines = [
        "# ons: merge destinations and heuristic count",
        "",
        f"Figure 5 setting, seeds 0..{args.seeds - 1}; cost over astar's proven optimum "
        f"(instances astar proved within {args.time_limit:g} s). Default ons: merge_sites = 2, heuristic = sites.",
        "",
        *quality,
        "",
        f"Section 6.3 size (n = 10, m = 4, seeds 0..{args.speed_seeds - 1}), ons time limit {args.speed_limit:g} s:",
        "",
        *speed,
        "",
    ]
    RESULTS.mkdir(exist_ok=True)
    write_atomic(RESULTS / "ons_choices.md", "\n".join(lines))
    print(f"wrote {RESULTS / 'ons_choices.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

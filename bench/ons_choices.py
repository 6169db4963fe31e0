"""The choices inside ``ons`` where the paper is silent: merge destinations and how the heuristic counts.

On the Figure 5 setting (n objects, m = 2, C1 = 1, C2 = 3, L = 100 cm, one
goal, F1; ``mocct-smt generate``), for every ``merge_sites`` (how many of the
nearest non-empty sites a motion may merge onto; ``all`` = every one) and
both heuristic counts (``sites``: each non-empty site once; ``objects``: the
paper's per-object sum), runs ``ons`` on seeds 0..S-1 and reports the mean
cost over ``astar``'s proven optimum of the same instance, and the median
``ons`` time beside the median ``astar`` time, all in this one process. A
second table times each variant on the paper's Section 6.3 size (n = 10,
m = 4, no optimum known), where the merge choice costs the most time.

Writes ``bench/results/ons_choices.md``.

Usage::

    .venv/bin/python bench/ons_choices.py [--sizes 4 5 6] [--seeds 10] [--time-limit 30]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mocct_smt import Instance, Status, solve  # noqa: E402
from mocct_smt.generate import generate_instance  # noqa: E402
from mocct_smt.io import write_atomic  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results"
MERGES: tuple[int | None, ...] = (0, 1, 2, 3, None)
COUNTS = ("sites", "objects")


def label(merge: int | None) -> str:
    return "all" if merge is None else str(merge)


def quality_table(sizes: list[int], seeds: int, limit: float) -> list[str]:
    rows = [
        "| n | merge_sites | heuristic | mean ons cost / optimum | worst | ons median s | astar median s | instances |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for n in sizes:
        insts, optima, t_astar = [], [], []
        for seed in range(seeds):
            inst = Instance.from_dict(generate_instance(n, 2, seed), source=f"n{n}-s{seed}")
            t = time.perf_counter()
            opt = solve(inst, "astar", time_limit=limit)
            t_astar.append(time.perf_counter() - t)
            if opt.status is Status.OPTIMAL and opt.cost:
                insts.append(inst)
                optima.append(opt.cost)
        for count in COUNTS:
            for merge in MERGES:
                ratios, times = [], []
                for inst, best in zip(insts, optima, strict=True):
                    t = time.perf_counter()
                    got = solve(inst, "ons", time_limit=limit, heuristic=count, merge_sites=merge)
                    times.append(time.perf_counter() - t)
                    if got.cost is not None:
                        ratios.append(got.cost / best)
                mean = f"{statistics.mean(ratios):.4f}" if ratios else "n/a"
                worst = f"{max(ratios):.3f}" if ratios else "n/a"
                rows.append(
                    f"| {n} | {label(merge)} | {count} | {mean} | {worst} | "
                    f"{statistics.median(times):.3f} | {statistics.median(t_astar):.3f} | "
                    f"{len(ratios)}/{seeds} |"
                )
                print(rows[-1], flush=True)
    return rows


def speed_table(seeds: int, limit: float) -> list[str]:
    rows = [
        "| n | m | merge_sites | heuristic | ons median s | ons max s | plans |",
        "|---|---|---|---|---|---|---|",
    ]
    insts = [Instance.from_dict(generate_instance(10, 4, seed)) for seed in range(seeds)]
    for count in COUNTS:
        for merge in MERGES:
            times, plans = [], 0
            for inst in insts:
                t = time.perf_counter()
                got = solve(inst, "ons", time_limit=limit, heuristic=count, merge_sites=merge)
                times.append(time.perf_counter() - t)
                plans += got.steps is not None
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
    args = ap.parse_args(argv)
    lines = [
        "# ons: merge destinations and heuristic count",
        "",
        f"Figure 5 setting, seeds 0..{args.seeds - 1}; cost over astar's proven optimum "
        f"(instances astar proved within {args.time_limit:g} s). Default ons: merge_sites = 2, heuristic = sites.",
        "",
        *quality_table(args.sizes, args.seeds, args.time_limit),
        "",
        f"Section 6.3 size (n = 10, m = 4, seeds 0..{args.speed_seeds - 1}), ons time limit {args.speed_limit:g} s:",
        "",
        *speed_table(args.speed_seeds, args.speed_limit),
        "",
    ]
    RESULTS.mkdir(exist_ok=True)
    write_atomic(RESULTS / "ons_choices.md", "\n".join(lines))
    print(f"wrote {RESULTS / 'ons_choices.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

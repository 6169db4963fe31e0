"""Operator decomposition against the joint-product expansion, side by side.

For each instance, ``astar`` runs twice in this one process, one right after
the other: with operator decomposition (the default, steps built robot by
robot) and with ``decompose=False`` (every joint step of a state enumerated at
once). On instances both finish, the table reports the optima (they must be
equal: a disagreement stops the run), the nodes generated (for decomposition:
intermediate nodes and full successors) and the times, with per-instance
ratios joint / decomposition and their medians per robot count.

Instances: ``mocct-smt generate --objects N --robots M --seed S`` (the Section
6.1 setting otherwise: C1 = 1, C2 = 3, L = 100 cm, goal F1), m = 2, 3, 4.

Writes ``bench/results/decomposition.csv`` (one row per instance) and
``bench/results/decomposition.md`` (the table).

Usage::

    .venv/bin/python bench/decomposition.py [--robots 2 3 4] [--objects 4 5] [--seeds 5] [--time-limit 60]

:func:`compare` is the per-instance measurement (imported by bench/many_robots.py).
"""

from __future__ import annotations

import argparse
import csv
import math
import statistics
import time
from pathlib import Path
from typing import Any

from mocct_smt import Instance, Status, solve
from mocct_smt.generate import generate_instance

RESULTS = Path(__file__).resolve().parent / "results"
FINISHED = (Status.OPTIMAL, Status.INFEASIBLE)


def compare(inst: Instance, time_limit: float) -> dict[str, Any]:
    """Solve ``inst`` with decomposed and joint-product ``astar``, one after the other.

    Parameters
    ----------
    inst
        The instance.
    time_limit
        Seconds per run.

    Returns
    -------
    dict
        ``od_*`` and ``joint_*`` entries (status, cost, generated, expanded,
        time_s), ``both_finished``, and where both finished the ratios
        ``generated_ratio`` and ``time_ratio`` (joint / decomposition).

    Raises
    ------
    AssertionError
        Both runs finished with different optima.
    """
    row: dict[str, Any] = {"instance": inst.name, "robots": inst.n_robots, "objects": inst.n_objects}
    results = {}
    for tag, decompose in (("od", True), ("joint", False)):
        t0 = time.perf_counter()
        res = solve(inst, "astar", time_limit=time_limit, decompose=decompose)
        results[tag] = res
        row[f"{tag}_status"] = res.status.value
        row[f"{tag}_cost"] = res.cost
        row[f"{tag}_generated"] = int(res.stats.get("generated", 0))
        row[f"{tag}_expanded"] = int(res.stats.get("expanded", 0))
        row[f"{tag}_time_s"] = round(time.perf_counter() - t0, 4)
    od, joint = results["od"], results["joint"]
    both = od.status in FINISHED and joint.status in FINISHED
    row["both_finished"] = both
    if both:
        assert od.status is joint.status, (inst.name, od.status, joint.status)
        if od.cost is not None:
            assert joint.cost is not None and math.isclose(od.cost, joint.cost, rel_tol=1e-6), (
                inst.name, od.cost, joint.cost)
        row["generated_ratio"] = row["joint_generated"] / max(1, row["od_generated"])
        row["time_ratio"] = row["joint_time_s"] / max(1e-9, row["od_time_s"])
    return row


def run(robots: list[int], objects: list[int], seeds: int, time_limit: float) -> list[dict[str, Any]]:
    """Every (m, n, seed) instance, compared."""
    rows = []
    for m in robots:
        for n in objects:
            for seed in range(seeds):
                inst = Instance.from_dict(generate_instance(n, m, seed), source=f"m{m}-n{n}-s{seed}")
                row = compare(inst, time_limit)
                row["seed"] = seed
                rows.append(row)
                print(
                    f"m={m} n={n} seed={seed}: od {row['od_status']} {row['od_time_s']:.2f}s "
                    f"gen {row['od_generated']}; joint {row['joint_status']} {row['joint_time_s']:.2f}s "
                    f"gen {row['joint_generated']}",
                    flush=True,
                )
    return rows


def table(rows: list[dict[str, Any]], time_limit: float, command: str) -> str:
    """The markdown table: medians per (m, n) over instances both finished."""
    lines = [
        "# Operator decomposition vs joint-product expansion (astar)",
        "",
        f"Command: `{command}` (per-run limit {time_limit:g} s; both runs of an instance in one process, "
        "one after the other). Ratios are joint / decomposition, per instance, medians over the "
        "instances both finished; optima were equal on every one of them.",
        "",
        "| m | n | both finished | median od time (s) | median joint time (s) | median time ratio | "
        "median od generated | median joint generated | median generated ratio | od only |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    keys = sorted({(r["robots"], r["objects"]) for r in rows})
    for m, n in keys:
        group = [r for r in rows if (r["robots"], r["objects"]) == (m, n)]
        done = [r for r in group if r["both_finished"]]
        od_only = sum(1 for r in group if r["od_status"] in ("optimal", "infeasible") and not r["both_finished"])

        def med(k: str, rs: list[dict[str, Any]] = done) -> str:
            return f"{statistics.median(r[k] for r in rs):.3g}" if rs else "-"

        lines.append(
            f"| {m} | {n} | {len(done)}/{len(group)} | {med('od_time_s')} | {med('joint_time_s')} | "
            f"{med('time_ratio')} | {med('od_generated')} | {med('joint_generated')} | "
            f"{med('generated_ratio')} | {od_only} |"
        )
    lines.append("")
    lines.append("'od only': instances decomposition proved and the joint product did not within the limit.")
    return "\n".join(lines) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", type=int, nargs="+", default=[2, 3, 4])
    ap.add_argument("--objects", type=int, nargs="+", default=[4, 5])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--time-limit", type=float, default=60.0)
    args = ap.parse_args()
    rows = run(args.robots, args.objects, args.seeds, args.time_limit)
    RESULTS.mkdir(exist_ok=True)
    fields = sorted({k for r in rows for k in r})
    with open(RESULTS / "decomposition.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    command = (
        "bench/decomposition.py --robots " + " ".join(map(str, args.robots)) + " --objects "
        + " ".join(map(str, args.objects)) + f" --seeds {args.seeds} --time-limit {args.time_limit:g}"
    )
    (RESULTS / "decomposition.md").write_text(table(rows, args.time_limit, command))
    print(table(rows, args.time_limit, command))


if __name__ == "__main__":
    main()

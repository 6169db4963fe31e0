"""Figure 5 of the paper on its Section 6.1 setting: exact, basic, ons and astar.

n = 4..8 objects, m = 2 robots, C1 = 1, C2 = 3, L = 100 cm, a 3 m x 3 m arena,
one goal at the centre, goal F1, 10 seeds per n (``mocct-smt generate``).
Every engine runs on every instance, each run in its own process through the
executor of ``mocct-smt batch``, one after the other by default
(``--workers``, or ``--scheduler ADDRESS`` for a Dask cluster), with a
per-run time limit (``--time-limit``, overridden per engine and n by
``--engine-limit ENGINE N SECONDS``); a run stopped by the limit is counted
with the states it expanded so far (a lower bound on what it needs) and
flagged.

Writes ``bench/results/figure5.csv`` (one row per run),
``bench/results/figure5.md`` (the table) and ``bench/results/figure5.png``
(three panels like Figure 5: states expanded, time, cost relative to the
optimum).

Usage::

    .venv/bin/python bench/figure5.py [--sizes 4 5 6 7 8] [--seeds 10] [--time-limit 4]
        [--engine-limit exact 6 30 --engine-limit astar 6 30 ...]
"""

from __future__ import annotations

import argparse
import csv
import json
import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from mocct_smt import Status
from mocct_smt.batch import Run, RunResult, execute
from mocct_smt.generate import generate_instance

ENGINES = ("exact", "basic", "ons", "astar")
RESULTS = Path(__file__).resolve().parent / "results"


Limits = dict[tuple[str, int], float]


def limit_of(limits: Limits, default: float, engine: str, n: int) -> float:
    """The per-run time limit of ``engine`` at ``n`` objects."""
    return limits.get((engine, n), default)


def run(
    sizes: list[int],
    seeds: int,
    time_limit: float,
    limits: Limits | None = None,
    *,
    workers: int = 1,
    scheduler: str | None = None,
    engines: Sequence[str] = ENGINES,
) -> list[dict[str, Any]]:
    """Solve every instance with every engine; one row per run.

    The runs go through the shared executor of ``mocct-smt batch``
    (:func:`mocct_smt.batch.execute`), each in its own process: one at a time
    by default (``workers=1``, so that the engines' times are measured alike),
    or on the Dask cluster of ``scheduler``. The rows come back in the order
    n, seed, engine whatever order the runs finish in.
    """
    limits = limits or {}
    runs = []
    for n in sizes:
        for seed in range(seeds):
            text = json.dumps(generate_instance(n, 2, seed))
            for engine in engines:
                runs.append(Run(key=f"{n}:{seed}:{engine}", engine=engine, source=f"n{n}-s{seed}", text=text,
                                time_limit=limit_of(limits, time_limit, engine, n)))
    got: dict[str, dict[str, Any]] = {}

    def keep(r: Run, res: RunResult) -> None:
        n, seed, engine = r.key.split(":")
        row = {
            "n": int(n),
            "seed": int(seed),
            "engine": engine,
            "status": res.status,
            "cost": "" if res.cost is None else round(res.cost, 6),
            "lower_bound": "" if res.lower_bound is None else round(res.lower_bound, 6),
            "expanded": res.stats.get("expanded", 0),
            "generated": res.stats.get("generated", 0),
            "time_s": res.time_s if res.time_s is not None else 0.0,
            "stopped": res.stats.get("stopped", ""),
            "time_limit_s": r.time_limit,
        }
        got[r.key] = row
        note = f" ({res.message})" if res.message else ""
        print(
            f"n={n} seed={seed} {engine:6s} {res.status:9s} "
            f"cost={row['cost']} expanded={row['expanded']} t={row['time_s']:.3f}s{note}",
            flush=True,
        )

    execute(runs, keep, workers=workers, scheduler=scheduler, label="figure5", progress=False)
    return [got[r.key] for r in runs]


def optimum(rows: list[dict[str, Any]], n: int, seed: int) -> float | None:
    """The proven optimum of one instance (exact or astar), if any engine proved it."""
    for r in rows:
        if r["n"] == n and r["seed"] == seed and r["status"] == Status.OPTIMAL.value:
            return float(r["cost"])
    return None


def summarise(
    rows: list[dict[str, Any]], sizes: list[int], seeds: int, engines: Sequence[str] = ENGINES
) -> list[dict[str, Any]]:
    """Per (n, engine): median expanded and time, mean cost / optimum, runs stopped."""
    out = []
    for n in sizes:
        for engine in engines:
            rs = [r for r in rows if r["n"] == n and r["engine"] == engine]
            ratios = []
            for r in rs:
                opt = optimum(rows, n, r["seed"])
                if opt is not None and r["cost"] != "" and opt > 0:
                    ratios.append(float(r["cost"]) / opt)
            out.append(
                {
                    "n": n,
                    "engine": engine,
                    "median_expanded": statistics.median(r["expanded"] for r in rs),
                    "median_time_s": statistics.median(r["time_s"] for r in rs),
                    "mean_cost_ratio": statistics.mean(ratios) if ratios else None,
                    "ratio_over": len(ratios),
                    "stopped": sum(1 for r in rs if r["stopped"]),
                    "runs": len(rs),
                    "time_limit_s": max(float(r["time_limit_s"]) for r in rs),
                }
            )
    return out


def table(summary: list[dict[str, Any]], time_limit: float) -> str:
    lines = [
        f"Per-run time limit {time_limit:g} s unless the 'limit' column says otherwise; 'stopped' runs count "
        "the states expanded up to the limit (a lower bound). Cost / optimum is averaged over the instances "
        "whose optimum was proven (count in brackets).",
        "",
        "| n | engine | limit (s) | median states expanded | median time (s) | mean cost / optimum | stopped at limit |",
        "|---|---|---|---|---|---|---|",
    ]
    for s in summary:
        ratio = "n/a" if s["mean_cost_ratio"] is None else f"{s['mean_cost_ratio']:.4f} ({s['ratio_over']})"
        lines.append(
            f"| {s['n']} | {s['engine']} | {s['time_limit_s']:g} | {s['median_expanded']:g} | {s['median_time_s']:.4f} | {ratio} | "
            f"{s['stopped']}/{s['runs']} |"
        )
    return "\n".join(lines) + "\n"


def expansion_ratios(rows: list[dict[str, Any]], n: int) -> tuple[list[float], int]:
    """Per-instance exact / astar states expanded at ``n``, over instances astar solved.

    Returns the ratios and how many of them are lower bounds (exact stopped).
    """
    out, bounds = [], 0
    for r in rows:
        if r["n"] != n or r["engine"] != "astar" or r["status"] != Status.OPTIMAL.value:
            continue
        ex = next((x for x in rows if x["n"] == n and x["seed"] == r["seed"] and x["engine"] == "exact"), None)
        if ex is None:  # exact not among --engines
            continue
        out.append(ex["expanded"] / max(r["expanded"], 1))
        bounds += bool(ex["stopped"])
    return out, bounds


def targets(summary: list[dict[str, Any]], rows: list[dict[str, Any]]) -> str:
    """The issue's targets, checked against the medians."""

    def get(n: int, engine: str) -> dict[str, Any] | None:
        return next((s for s in summary if s["n"] == n and s["engine"] == engine), None)

    lines = ["", "Targets:", ""]
    for n in sorted({s["n"] for s in summary}):
        ratios, bounds = expansion_ratios(rows, n)
        runs = sum(1 for r in rows if r["n"] == n and r["engine"] == "astar")
        if n > 6 or not runs or not any(r["engine"] == "exact" for r in rows):
            continue
        if not ratios:
            lines.append(f"- n = {n}: astar proved no optimum within its limit (exact / astar not measurable)")
            continue
        med = statistics.median(ratios)
        note = f"; {bounds} of them lower bounds (exact stopped at its limit)" if bounds else ""
        verdict = f" (target at n = 6 >= 10x: {'met' if med >= 10 else 'MISSED'})" if n == 6 else ""
        lines.append(
            f"- n = {n}: exact / astar states expanded, median per instance = {med:.1f}x "
            f"(min {min(ratios):.1f}x) over the {len(ratios)}/{runs} instances astar solved{note}{verdict}"
        )
    ons = [s for s in summary if s["engine"] == "ons" and s["mean_cost_ratio"] is not None]
    if ons:
        worst = max(s["mean_cost_ratio"] for s in ons)
        lines.append(
            f"- ons mean cost / optimum, worst over n: {worst:.4f} (target <= 1.05: "
            f"{'met' if worst <= 1.05 else 'MISSED'})"
        )
    o8, a8 = get(8, "ons"), get(8, "astar")
    if o8 and a8:
        ratio = a8["median_time_s"] / max(o8["median_time_s"], 1e-9)
        bound = " (a lower bound: astar was stopped)" if a8["stopped"] else ""
        lines.append(
            f"- n = 8: astar / ons median time = {ratio:.1f}x{bound} (target >= 10x: "
            f"{'met' if ratio >= 10 else 'MISSED'})"
        )
    return "\n".join(lines) + "\n"


def plot(summary: list[dict[str, Any]], sizes: list[int], path: Path) -> None:
    """Three panels like Figure 5; a point where most runs were stopped is hollow (a lower bound)."""
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    engines = list(dict.fromkeys(s["engine"] for s in summary))
    for engine, marker in zip(engines, "osd^vPX*", strict=False):
        ss = [s for s in summary if s["engine"] == engine]
        for ax, field in ((axes[0], "median_expanded"), (axes[1], "median_time_s"), (axes[2], "mean_cost_ratio")):
            pts = [(s["n"], s[field], 2 * s["stopped"] >= s["runs"]) for s in ss if s[field] is not None]
            if field == "median_expanded":
                pts = [(n, max(v, 1), st) for n, v, st in pts]
            (line,) = ax.plot([n for n, _, _ in pts], [v for _, v, _ in pts], linestyle=":", alpha=0.5)
            color = line.get_color()
            # solid where the median is a measurement, hollow where it is a lower bound
            done = [(n, v) for n, v, st in pts if not st]
            stop = [(n, v) for n, v, st in pts if st]
            ax.plot([n for n, _ in done], [v for _, v in done], marker=marker, linestyle="", color=color,
                    label=engine)
            ax.plot([n for n, _ in stop], [v for _, v in stop], marker=marker, linestyle="", color=color,
                    markerfacecolor="white")
    axes[0].set(yscale="log", xlabel="objects n", ylabel="median states expanded", title="(a) search effort")
    axes[1].set(yscale="log", xlabel="objects n", ylabel="median time (s)", title="(b) running time")
    axes[2].set(xlabel="objects n", ylabel="mean cost / proven optimum", title="(c) solution cost")
    for ax in axes:
        ax.set_xticks(sizes)
        ax.grid(alpha=0.3)
    axes[0].legend()
    fig.suptitle(
        "Figure 5 setting: m = 2, C1 = 1, C2 = 3, L = 100 cm, 3 m x 3 m, F1 "
        "(hollow: most runs stopped at their time limit, so a lower bound or the best plan so far)"
    )
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def read_rows(path: Path) -> list[dict[str, Any]]:
    """The runs of a previous ``figure5.csv``, typed as :func:`run` makes them."""
    with path.open(newline="") as fh:
        rows: list[dict[str, Any]] = list(csv.DictReader(fh))
    for r in rows:
        r["n"], r["seed"] = int(r["n"]), int(r["seed"])
        r["expanded"], r["generated"] = int(r["expanded"]), int(r["generated"])
        r["time_s"] = float(r["time_s"])
    return rows


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark; ``argv`` as on the command line."""
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", type=int, nargs="+", default=[4, 5, 6, 7, 8])
    p.add_argument("--seeds", type=int, default=10)
    p.add_argument("--time-limit", type=float, default=4.0)
    p.add_argument(
        "--engine-limit",
        nargs=3,
        action="append",
        default=[],
        metavar=("ENGINE", "N", "SECONDS"),
        help="per-run time limit of ENGINE at N objects (repeatable)",
    )
    p.add_argument("--engines", nargs="+", default=list(ENGINES), help="default: " + " ".join(ENGINES))
    p.add_argument("--name", default="figure5", help="output files bench/results/NAME.{csv,md,png}")
    p.add_argument("--workers", type=int, default=1, help="runs at a time on a local Dask cluster (default 1)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run on this Dask cluster instead (tcp://HOST:PORT)")
    p.add_argument(
        "--replot", action="store_true", help="redraw the table and figure from bench/results/figure5.csv, run nothing"
    )
    args = p.parse_args(argv)
    if args.replot:
        rows = read_rows(RESULTS / f"{args.name}.csv")
        sizes = sorted({r["n"] for r in rows})
        seeds = len({r["seed"] for r in rows})
        summary = summarise(rows, sizes, seeds, list(dict.fromkeys(r["engine"] for r in rows)))
        # the default limit of those runs: the most common one in the CSV
        used = statistics.mode(float(r["time_limit_s"]) for r in rows)
        (RESULTS / f"{args.name}.md").write_text(table(summary, used) + targets(summary, rows))
        plot(summary, sizes, RESULTS / f"{args.name}.png")
        return 0
    limits: Limits = {}
    for engine, n, sec in args.engine_limit:
        if engine not in args.engines:
            p.error(f"--engine-limit: unknown engine {engine!r} (one of {', '.join(args.engines)})")
        limits[(engine, int(n))] = float(sec)
    RESULTS.mkdir(parents=True, exist_ok=True)
    rows = run(args.sizes, args.seeds, args.time_limit, limits, workers=args.workers, scheduler=args.scheduler,
               engines=args.engines)
    with (RESULTS / f"{args.name}.csv").open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    summary = summarise(rows, args.sizes, args.seeds, args.engines)
    text = table(summary, args.time_limit) + targets(summary, rows)
    (RESULTS / f"{args.name}.md").write_text(text)
    plot(summary, args.sizes, RESULTS / f"{args.name}.png")
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Routing benchmark: CVRPLIB/TSPLIB instances through the paper's reduction, mocct-smt's engines beside PyVRP and OR-Tools.

Usage::

    .venv/bin/python bench/routing.py [--limits 10] [--engines auto,lns,ons,astar,smt] [FILES...]

FILES default to ``domains/routing/**/*.yaml`` (written by ``mocct-smt
import``; each carries its published optimum in a ``# published optimum: N``
comment). Every run is one process at a time: the engines through the
command line (``python -m mocct_smt solve --json``, under ``/usr/bin/time``
for the peak memory), PyVRP and OR-Tools (the ``bench`` extra) on the same
closed distance matrix, with unlimited trips (one vehicle per customer).
The reference of each instance is PyVRP's cost at the same limit, measured
in the same session; the published optimum is printed beside it (the closure
of a matrix that is not metric can be below it).

Output: ``bench/results/routing.csv`` (one row per run), ``routing.md`` (the
table: cost / PyVRP per engine, time to the result, proven, peak MB, and the
medians of the routing targets) and ``routing.png``.
"""

from __future__ import annotations

import argparse
import csv
import glob
import json
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from mocct_smt import Instance, load_instance  # noqa: E402
from mocct_smt.deadline import Deadline  # noqa: E402
from mocct_smt.routing import routing_view  # noqa: E402
from mocct_smt.routing.solver import pyvrp_trips  # noqa: E402
from mocct_smt.routing_io import published_optimum  # noqa: E402

RESULTS = ROOT / "bench" / "results"
FIELDS = ["instance", "customers", "robots", "published", "solver", "limit", "status", "cost", "lower_bound", "time_s", "peak_mb"]


def run_engine(path: Path, engine: str, limit: float) -> dict[str, Any]:
    """One solve through the command line, with its wall time and peak memory."""
    cmd = ["/usr/bin/time", "-f", "PEAK %M", sys.executable, "-m", "mocct_smt", "solve", str(path),
           "--engine", engine, "--time-limit", str(limit), "--json"]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=limit * 4 + 60, cwd=ROOT)
    wall = time.perf_counter() - t0
    peak = re.search(r"PEAK (\d+)", proc.stderr)
    row: dict[str, Any] = {"time_s": round(wall, 3), "peak_mb": round(int(peak.group(1)) / 1024, 1) if peak else None}
    try:
        doc = json.loads(proc.stdout)
    except json.JSONDecodeError:
        return {**row, "status": f"error {proc.returncode}", "cost": None, "lower_bound": None}
    return {**row, "status": doc["status"], "cost": doc.get("cost"), "lower_bound": doc.get("lower_bound")}


def route_cost(inst: Instance, depot: int, trips: list[list[int]]) -> float:
    d = inst.dist
    return sum(d[a][b] for t in trips for a, b in zip([depot, *t], [*t, depot], strict=True))


def run_pyvrp(inst: Instance, limit: float) -> dict[str, Any]:
    view = routing_view(inst)
    assert view is not None and view.pure, "the routing benchmark takes pure routing instances"
    t0 = time.perf_counter()
    per_robot = pyvrp_trips(inst, view, Deadline.after(limit))
    wall = time.perf_counter() - t0
    if per_robot is None:
        return {"status": "unknown", "cost": None, "lower_bound": None, "time_s": round(wall, 3), "peak_mb": None}
    cost = route_cost(inst, view.depot, [t for trips in per_robot for t in trips])
    return {"status": "feasible", "cost": cost, "lower_bound": None, "time_s": round(wall, 3), "peak_mb": None}


def run_ortools(inst: Instance, limit: float) -> dict[str, Any]:
    """OR-Tools' routing solver (guided local search) on the same CVRP, one vehicle per customer."""
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    view = routing_view(inst)
    assert view is not None
    nodes = [view.depot, *view.customers]
    cap = max(view.capacity)
    manager = pywrapcp.RoutingIndexManager(len(nodes), view.n, 0)
    routing = pywrapcp.RoutingModel(manager)
    d = inst.dist

    def dist_cb(i: int, j: int) -> int:
        return int(round(d[nodes[manager.IndexToNode(i)]][nodes[manager.IndexToNode(j)]]))

    transit = routing.RegisterTransitCallback(dist_cb)
    routing.SetArcCostEvaluatorOfAllVehicles(transit)
    demand = [0, *view.demand]
    dem_cb = routing.RegisterUnaryTransitCallback(lambda i: demand[manager.IndexToNode(i)])
    routing.AddDimensionWithVehicleCapacity(dem_cb, 0, [cap] * view.n, True, "load")
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.PATH_CHEAPEST_ARC
    params.local_search_metaheuristic = routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    params.time_limit.FromMilliseconds(int(limit * 1000))
    t0 = time.perf_counter()
    sol = routing.SolveWithParameters(params)
    wall = time.perf_counter() - t0
    cost = float(sol.ObjectiveValue()) if sol else None
    return {"status": "feasible" if sol else "unknown", "cost": cost, "lower_bound": None, "time_s": round(wall, 3), "peak_mb": None}


def ratio(cost: Any, ref: Any) -> float | None:
    if cost in (None, "") or ref in (None, "") or float(ref) <= 0:
        return None
    return float(cost) / float(ref)


def table(rows: list[dict[str, Any]], engines: list[str], limits: list[float]) -> str:
    out = ["# Routing benchmark (bench/routing.py)", ""]
    for limit in limits:
        here = [r for r in rows if float(r["limit"]) == limit]
        names = sorted({r["instance"] for r in here}, key=lambda n: (int(next(r["customers"] for r in here if r["instance"] == n)), n))
        out += [f"## {limit:g} s", "", "cost / PyVRP's cost at the same limit (PyVRP's cost and the published optimum beside it); "
                "`*` proven optimal; `-` no plan", ""]
        solvers = ["ortools", *engines]
        out.append("| instance | n | k | published | PyVRP | " + " | ".join(solvers) + " |")
        out.append("|---" * (5 + len(solvers)) + "|")
        per: dict[str, list[float]] = {s: [] for s in solvers}
        for name in names:
            by = {r["solver"]: r for r in here if r["instance"] == name}
            ref = by.get("pyvrp", {}).get("cost")
            first = next(iter(by.values()))
            cells = []
            for s in solvers:
                r = by.get(s)
                q = ratio(r["cost"], ref) if r else None
                if q is not None:
                    per[s].append(q)
                mark = "*" if r and r["status"] == "optimal" else ""
                if q is not None:
                    cells.append(f"{q:.3f}{mark} ({r['time_s']} s)")
                elif r and r["cost"] not in (None, ""):  # no PyVRP row (--no-peers): the cost itself
                    cells.append(f"{float(r['cost']):g}{mark} ({r['time_s']} s)")
                else:
                    cells.append("-")
            out.append(f"| {name} | {first['customers']} | {first['robots']} | {first['published']} | {ref} | " + " | ".join(cells) + " |")
        out += ["", "| solver | median cost / PyVRP | worst | proven | runs with a plan |", "|---|---|---|---|---|"]
        for s in solvers:
            qs = per[s]
            proven = sum(1 for r in here if r["solver"] == s and r["status"] == "optimal")
            if qs:
                out.append(f"| {s} | {statistics.median(qs):.4f} | {max(qs):.4f} | {proven} | {len(qs)}/{len(names)} |")
            else:
                out.append(f"| {s} | - | - | {proven} | 0/{len(names)} |")
        out.append("")
    return "\n".join(out)


def plot(rows: list[dict[str, Any]], engines: list[str], limits: list[float], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(limits), figsize=(6 * len(limits), 4), squeeze=False)
    for ax, limit in zip(axes[0], limits, strict=True):
        here = [r for r in rows if float(r["limit"]) == limit]
        refs = {r["instance"]: r["cost"] for r in here if r["solver"] == "pyvrp"}
        for s in ["ortools", *engines]:
            pts = [(int(r["customers"]), ratio(r["cost"], refs.get(r["instance"]))) for r in here if r["solver"] == s]
            pts = [(n, q) for n, q in pts if q is not None]
            if pts:
                ax.scatter([p[0] for p in pts], [p[1] for p in pts], label=s, s=18)
        ax.axhline(1.0, color="grey", lw=0.8)
        ax.set_xlabel("customers")
        ax.set_ylabel("cost / PyVRP")
        ax.set_title(f"{limit:g} s limit")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("files", nargs="*")
    ap.add_argument("--limits", default="10", help="comma-separated seconds (default 10)")
    ap.add_argument("--engines", default="auto,lns,ons,astar,smt")
    ap.add_argument("--out", default="routing")
    ap.add_argument("--replot", action="store_true", help="redraw the table and figure from the CSV")
    ap.add_argument("--no-peers", action="store_true", help="only the engines (PyVRP and OR-Tools not run: a proof table)")
    args = ap.parse_args(argv)
    limits = [float(x) for x in args.limits.split(",")]
    engines = [e for e in args.engines.split(",") if e]
    csv_path = RESULTS / f"{args.out}.csv"
    if args.replot:
        rows = list(csv.DictReader(csv_path.open()))
    else:
        files = [Path(f) for f in args.files] or [Path(f) for f in sorted(glob.glob(str(ROOT / "domains/routing/**/*.yaml"), recursive=True))]
        rows = []
        RESULTS.mkdir(parents=True, exist_ok=True)
        with csv_path.open("w", newline="") as fh:
            writer = csv.DictWriter(fh, FIELDS)
            writer.writeheader()
            for f in files:
                inst = load_instance(f)
                base = {"instance": inst.name, "customers": inst.n_objects, "robots": inst.n_robots, "published": published_optimum(f)}
                for limit in limits:
                    for solver in ([] if args.no_peers else ["pyvrp", "ortools"]) + engines:
                        if solver == "pyvrp":
                            got = run_pyvrp(inst, limit)
                        elif solver == "ortools":
                            got = run_ortools(inst, limit)
                        else:
                            got = run_engine(f, solver, limit)
                        row = {**base, "solver": solver, "limit": limit, **got}
                        print(json.dumps(row), flush=True)
                        writer.writerow(row)
                        fh.flush()
                        rows.append(row)
    (RESULTS / f"{args.out}.md").write_text(table(rows, engines, limits))
    plot(rows, engines, limits, RESULTS / f"{args.out}.png")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

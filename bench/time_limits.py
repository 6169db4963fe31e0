"""Does ``--time-limit T`` end the run within max(1 s, 5 % of T) of T? Every engine, every size.

For each engine and instance (``mocct-smt generate --objects N --robots M
--seed 0``, and routing-shaped instances: one depot, customers of mass 1,
robots at the depot, single-only, sum, an integer distance matrix), a child
process of its own, one at a time, loads the instance and calls
:func:`mocct_smt.api.solve` with ``time_limit=T`` (what the command line's
``solve --time-limit T`` calls). Two times are taken: ``solve_s``, the call
itself (from the engine's start to the validated result: what the engines
control), and ``process_s``, the whole child from its start to its exit
(interpreter, imports of z3 and scipy, loading: what a user of the command
line waits for). The overrun ratio is ``(solve_s − T) / max(1, 0.05 T)``
(at most 1: within the SPEC's allowance); ``process_ratio`` the same for the
whole process. Also: the engine's own ``stats.time_s``, the status, and the
limit it stopped at.

Writes ``bench/results/time_limits.csv`` and ``bench/results/time_limits.md``.

Usage::

    .venv/bin/python bench/time_limits.py [--limits 1 5] [--engines exact astar ...] [--sizes 10x1 30x3 r20x1]

A size ``NxM`` is ``generate --objects N --robots M``; ``rNxM`` is a routing
instance with ``N`` customers and ``M`` robots.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "bench" / "results"
ENGINES = ("exact", "astar", "smt", "basic", "ons", "lns", "auto")
SIZES = ("10x1", "30x3", "100x6", "100x10", "400x6", "400x10", "r20x1", "r20x2")


def routing(customers: int, robots: int, seed: int = 0) -> dict[str, Any]:
    """A routing-shaped instance (the paper's reduction of routing) as a mapping."""
    rng = random.Random(seed)
    pts = [(50.0, 50.0)] + [(rng.uniform(0, 100), rng.uniform(0, 100)) for _ in range(customers)]
    names = ["D"] + [f"o{i}" for i in range(1, customers + 1)]
    return {
        "name": f"routing-{customers}-{robots}",
        "mode": "single-only",
        "combine": "sum",
        "capacity": {"solo": customers, "pair": customers},
        "distances": {"sites": names, "matrix": [[round(math.dist(a, b)) for b in pts] for a in pts]},
        "goals": [{"id": "D"}],
        "objects": [{"id": f"o{i}", "mass": 1} for i in range(1, customers + 1)],
        "robots": [{"id": f"r{j}", "at": "D"} for j in range(1, robots + 1)],
        "goal": "forall o. at(o, D)",
    }


def instance_file(size: str, folder: Path) -> Path:
    """The instance of ``size`` written to ``folder``."""
    from mocct_smt.generate import generate_instance

    path = folder / f"{size}.yaml"
    if size.startswith("r"):
        n, m = (int(v) for v in size[1:].split("x"))
        data = routing(n, m)
    else:
        n, m = (int(v) for v in size.split("x"))
        data = generate_instance(n, m, 0)
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


CHILD = """
import json, sys, time
from mocct_smt import load_instance
from mocct_smt.api import solve
import mocct_smt.engines.{module}  # the engine's imports are the process's, not the solve's
inst = load_instance(sys.argv[1])
t = time.perf_counter()
res = solve(inst, sys.argv[2], time_limit=float(sys.argv[3]))
wall = time.perf_counter() - t
print(json.dumps({{"solve_s": wall, "status": res.status.value, "stats": {{
    "time_s": res.stats.get("time_s"), "stopped": res.stats.get("stopped", "")}}}}))
"""


def run_one(path: Path, engine: str, limit: float) -> dict[str, Any]:
    """One solve in a child process: the solve call and the whole process timed."""
    module = {"basic": "paper", "ons": "paper"}.get(engine, engine)
    cmd = [sys.executable, "-c", CHILD.format(module=module), str(path), engine, str(limit)]
    t = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, timeout=limit * 20 + 120)
    process = time.perf_counter() - t
    try:
        out = json.loads(proc.stdout.strip().splitlines()[-1])
    except (json.JSONDecodeError, IndexError):
        out = {"solve_s": math.nan, "status": f"exit {proc.returncode}", "stats": {}}
    allowance = max(1.0, 0.05 * limit)
    solve_s = out["solve_s"]
    return {
        "instance": path.stem, "engine": engine, "limit_s": limit, "solve_s": round(solve_s, 2),
        "overrun_s": round(solve_s - limit, 2), "overrun_ratio": round((solve_s - limit) / allowance, 2),
        "process_s": round(process, 2), "process_ratio": round((process - limit) / allowance, 2),
        "engine_time_s": out["stats"].get("time_s"), "status": out["status"],
        "stopped": out["stats"].get("stopped", ""),
    }


def table(rows: list[dict[str, Any]]) -> str:
    """The rows as a Markdown table, with a summary line."""
    keys = list(rows[0])
    lines = ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    lines += ["| " + " | ".join(str(r[k]) for k in keys) + " |" for r in rows]
    within = sum(1 for r in rows if r["overrun_ratio"] <= 1.0)
    worst = max(rows, key=lambda r: r["overrun_ratio"])
    whole = sum(1 for r in rows if r["process_ratio"] <= 1.0)
    lines += ["", f"{within} of {len(rows)} solves ended within max(1 s, 5 %) of their limit; worst: "
              f"{worst['engine']} on {worst['instance']} at {worst['limit_s']} s, "
              f"{worst['solve_s']} s (ratio {worst['overrun_ratio']}). "
              f"Whole processes (start-up and imports included): {whole} of {len(rows)}."]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--limits", type=float, nargs="+", default=[5.0])
    ap.add_argument("--engines", nargs="+", default=list(ENGINES))
    ap.add_argument("--sizes", nargs="+", default=list(SIZES))
    ap.add_argument("--out", default=str(RESULTS / "time_limits"))
    args = ap.parse_args(argv)
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory() as tmp:
        for size in args.sizes:
            path = instance_file(size, Path(tmp))
            for limit in args.limits:
                for engine in args.engines:
                    row = run_one(path, engine, limit)
                    print(json.dumps(row), flush=True)
                    rows.append(row)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with out.with_suffix(".csv").open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    out.with_suffix(".md").write_text(table(rows))
    print(table(rows).splitlines()[-1])


if __name__ == "__main__":
    main()

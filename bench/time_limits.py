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
    .venv/bin/python bench/time_limits.py --files P-n76-k5 X-n200-k36 coop-n25-m3-max tsp1000 \
        --cli --baseline main [--repeat 3] --limits 10 --out bench/results/time_limits_scale

A size ``NxM`` is ``generate --objects N --robots M``; ``rNxM`` is a routing
instance with ``N`` customers and ``M`` robots.

Files (``--files``, instead of sizes): a CVRPLIB name of
``bench/instances/cvrp/`` (75–200 customers), a stem of
``domains/cooperative/``, ``tspN`` (a random TSPLIB file of ``N`` cities,
seed 0, ``EUC_2D`` on a 10 000 square), or a path (``.yaml``, or ``.vrp`` /
``.tsp``, which ``mocct-smt import`` turns into an instance first).

``--cli`` times what a user waits for (SPEC Section 7): the whole process
``python -m mocct_smt solve FILE --engine E --time-limit T --json -q``, from
its start to its exit, loading included (``process_s``; ``engine_time_s`` is
the engine's own clock from its JSON). ``--baseline REF`` runs every
measurement twice, once with the ``mocct_smt`` of commit ``REF`` (``git
archive`` into a temporary folder, first on the child's ``PYTHONPATH``), one
right after the other, so both see the same load. ``--repeat K`` runs each
``K`` times; the Markdown table gives the medians per code, the CSV every run.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "bench" / "results"
CVRP = ROOT / "bench" / "instances" / "cvrp"
COOPERATIVE = ROOT / "domains" / "cooperative"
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


def random_tsp(n: int, seed: int = 0) -> str:
    """A TSPLIB file (``EUC_2D``) of ``n`` random cities on a 10 000 square."""
    rng = random.Random(seed)
    head = [f"NAME : tsp{n}", f"COMMENT : {n} random cities, seed {seed}", "TYPE : TSP", f"DIMENSION : {n}",
            "EDGE_WEIGHT_TYPE : EUC_2D", "NODE_COORD_SECTION"]
    rows = [f"{i} {rng.randint(0, 10_000)} {rng.randint(0, 10_000)}" for i in range(1, n + 1)]
    return "\n".join([*head, *rows, "EOF"]) + "\n"


def named_file(name: str, folder: Path) -> Path:
    """The instance file of ``--files`` entry ``name`` (module docstring), imported into ``folder`` if need be."""
    if name.startswith("tsp") and name[3:].isdigit():
        source = folder / f"{name}.tsp"
        source.write_text(random_tsp(int(name[3:])))
    elif (CVRP / f"{name}.vrp").exists():
        source = CVRP / f"{name}.vrp"
    elif (COOPERATIVE / f"{name}.yaml").exists():
        return COOPERATIVE / f"{name}.yaml"
    else:
        source = Path(name)
    if source.suffix in (".yaml", ".yml", ".json"):
        return source
    target = folder / f"{source.stem}.yaml"
    subprocess.run([sys.executable, "-m", "mocct_smt", "import", str(source), "-o", str(target)], cwd=ROOT,
                   check=True, capture_output=True, env={**os.environ, "PYTHONPATH": str(ROOT)})
    return target


def export_tree(ref: str, folder: Path) -> str:
    """``mocct_smt`` of commit ``ref`` into ``folder``; its commit (short)."""
    import tarfile
    from io import BytesIO

    data = subprocess.run(["git", "-C", str(ROOT), "archive", ref, "mocct_smt"], capture_output=True,
                          check=True).stdout
    with tarfile.open(fileobj=BytesIO(data)) as tar:
        tar.extractall(folder, filter="data")
    return subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", ref], capture_output=True, text=True,
                          check=True).stdout.strip()


def run_cli(path: Path, engine: str, limit: float, tree: Path) -> dict[str, Any]:
    """One ``mocct-smt solve`` as a user runs it, with the ``mocct_smt`` of ``tree``: the whole process timed."""
    cmd = [sys.executable, "-m", "mocct_smt", "solve", str(path), "--engine", engine, "--time-limit", f"{limit:g}",
           "--json", "-q"]
    env = {**os.environ, "PYTHONPATH": str(tree)}
    t = time.perf_counter()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tree, env=env, timeout=limit * 20 + 120)
        process = time.perf_counter() - t
        doc = json.loads(proc.stdout) if proc.stdout.strip() else {}
    except subprocess.TimeoutExpired:
        process, doc, proc = time.perf_counter() - t, {}, None
    stats = doc.get("stats") or {}
    status = doc.get("status") or ("killed" if proc is None else f"exit {proc.returncode}")
    allowance = max(1.0, 0.05 * limit)
    return {
        "instance": path.stem, "engine": engine, "limit_s": limit, "process_s": round(process, 2),
        "process_ratio": round((process - limit) / allowance, 2), "engine_time_s": stats.get("time_s"),
        "status": status, "stopped": stats.get("stopped", ""), "phase": stats.get("phase", ""),
    }


def medians(rows: list[dict[str, Any]], codes: list[str], cli: bool) -> str:
    """Per instance, engine and limit: each code's median time (the whole process with ``cli``, else the solve
    call) and overrun ratio, as Markdown."""
    keys = list(dict.fromkeys((r["instance"], r["engine"], r["limit_s"]) for r in rows))
    took, ratio_of = ("process_s", "process_ratio") if cli else ("solve_s", "overrun_ratio")
    head = ["instance", "engine", "limit_s"]
    for c in codes:
        head += [f"{c} {took}", f"{c} ratio", f"{c} status"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    within = {c: 0 for c in codes}
    for key in keys:
        cells = [str(key[0]), str(key[1]), f"{key[2]:g}"]
        for c in codes:
            mine = [r for r in rows if (r["instance"], r["engine"], r["limit_s"]) == key and r["code"] == c]
            med = statistics.median(r[took] for r in mine)
            ratio = statistics.median(r[ratio_of] for r in mine)
            within[c] += ratio <= 1.0
            cells += [f"{med:.2f}", f"{ratio:.2f}", "/".join(sorted({str(r["status"]) for r in mine}))]
        lines.append("| " + " | ".join(cells) + " |")
    runs = max(sum(1 for r in rows if r["code"] == codes[0] and (r["instance"], r["engine"], r["limit_s"]) == k)
               for k in keys)
    what = ("Whole processes (`mocct-smt solve`, start-up and loading included)" if cli
            else "Solve calls (`mocct_smt.api.solve`, the instance loaded before the clock starts)")
    lines += ["", f"{what}, median of {runs} run(s): "
              + "; ".join(f"{c}: {within[c]} of {len(keys)} within max(1 s, 5 %)" for c in codes)
              + f". Ratio: ({took} − limit) / max(1 s, 5 % of the limit); at most 1 is within."]
    return "\n".join(lines) + "\n"


def main_files(args: argparse.Namespace) -> None:
    """``--files``: whole processes (``--cli``) of this checkout and, with ``--baseline``, of another commit."""
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        trees = [("this", ROOT)]
        if args.baseline:
            base = folder / "baseline"
            base.mkdir()
            trees.insert(0, (export_tree(args.baseline, base), base))
        paths = [named_file(name, folder) for name in args.files]
        for path in paths:
            for limit in args.limits:
                for engine in args.engines:
                    for run in range(args.repeat):
                        for code, tree in trees:
                            got = run_cli(path, engine, limit, tree) if args.cli else run_one(path, engine, limit, tree)
                            row = {**got, "code": code, "run": run}
                            print(json.dumps(row), flush=True)
                            rows.append(row)
    write_results(Path(args.out), rows, medians(rows, [c for c, _ in trees], args.cli))


def write_results(out: Path, rows: list[dict[str, Any]], text: str) -> None:
    """Every run as ``out.csv``, the table ``text`` as ``out.md``; the table's last line (its summary) printed."""
    out.parent.mkdir(parents=True, exist_ok=True)
    with out.with_suffix(".csv").open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    out.with_suffix(".md").write_text(text)
    print(text.splitlines()[-1])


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


def run_one(path: Path, engine: str, limit: float, tree: Path = ROOT) -> dict[str, Any]:
    """One solve in a child process (the ``mocct_smt`` of ``tree``): the solve call and the whole process timed."""
    module = {"basic": "paper", "ons": "paper"}.get(engine, engine)
    cmd = [sys.executable, "-c", CHILD.format(module=module), str(path), engine, str(limit)]
    env = {**os.environ, "PYTHONPATH": str(tree)}
    t = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tree, env=env, timeout=limit * 20 + 120)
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
    ap.add_argument("--files", nargs="+", help="instance files instead of sizes (module docstring)")
    ap.add_argument("--cli", action="store_true", help="time whole `mocct-smt solve` processes (with --files)")
    ap.add_argument("--baseline", help="also run the mocct_smt of this commit, side by side (with --files)")
    ap.add_argument("--repeat", type=int, default=1, help="runs of each measurement (with --files)")
    args = ap.parse_args(argv)
    if args.files:
        main_files(args)
        return
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory() as tmp:
        for size in args.sizes:
            path = instance_file(size, Path(tmp))
            for limit in args.limits:
                for engine in args.engines:
                    row = run_one(path, engine, limit)
                    print(json.dumps(row), flush=True)
                    rows.append(row)
    write_results(Path(args.out), rows, table(rows))


if __name__ == "__main__":
    main()

"""Loading large instance files: every form a distance table takes, this checkout beside a baseline commit.

The forms (SPEC Section 1: a ``distances`` matrix, or coordinates and
Euclidean distance), each at every size of ``--sizes``:

* ``int``: a random TSPLIB EUC_2D tour through ``mocct-smt import`` (integer
  matrix rows, one a line, as ``import`` writes them);
* ``dec``: the same cities' Euclidean distances with three decimals;
* ``dec-sparse``: three decimals, each site's road to its 8 nearest only,
  the rest ``null`` (a road map: paths of many roads);
* ``flow``: the ``dec`` matrix as one flow sequence on one line, as the
  SPEC's example writes it (``matrix: [[0, 12], [12, 0]]``);
* ``coords``: the cities' coordinates alone (three decimals), Euclidean distance;
* ``json-int``, ``json-dec``: the ``int`` and ``dec`` instances written as JSON.

Each load is a child process of its own (``mocct_smt`` of this checkout or
of the baseline, ``--baseline REF``, taken out of git into a temporary
folder), timing :func:`mocct_smt.loader.load_instance` alone, in CPU seconds
of the child (the other sessions on the machine count less than in wall
time, which is given too); the two codes alternate run by run, so both see
the same load. ``--cli`` times the whole ``mocct-smt solve FILE --engine ons
--time-limit T --json`` process as well (``--cli-limit T``, 30 s; the limit
counts the loading, SPEC Section 7), wall time, and that time less the
solve's own ``stats.time_s``: start-up, loading and the report. ``--profile FORM`` runs one load of this checkout under cProfile
and prints where its time goes. A run past ``--timeout`` seconds (wall) is
stopped and counted as that.

Writes ``bench/results/NAME.{csv,md}``.

Usage::

    .venv/bin/python bench/load.py [--sizes 1000 4000] [--forms int dec ...] [--repeat 3]
        [--baseline main] [--cli] [--cli-limit 30] [--timeout 900] [--profile dec] [--name load]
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
import tarfile
import tempfile
import time
from io import BytesIO
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
RESULTS = Path(__file__).resolve().parent / "results"
FORMS = ("int", "dec", "dec-sparse", "flow", "coords", "json-int", "json-dec")
COLUMNS = ("form", "sites", "bytes", "code", "repeat", "cpu_s", "wall_s", "cli_wall_s", "cli_unsolved_s", "status")
#: The child: load one file, print the CPU and wall seconds of the load alone.
CHILD = """
import json, sys, time
from mocct_smt.loader import load_instance
cpu, wall = time.process_time(), time.perf_counter()
inst = load_instance(sys.argv[1])
cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
print(json.dumps({"cpu_s": cpu, "wall_s": wall, "sites": inst.n_sites}))
"""


# ---------------------------------------------------------------------- the files


def _cities(n: int, seed: int = 0) -> list[tuple[float, float]]:
    rng = random.Random(seed)
    return [(rng.randint(0, 10_000_000) / 1000, rng.randint(0, 10_000_000) / 1000) for _ in range(n)]


def _tsplib(n: int, folder: Path) -> Path:
    """A random EUC_2D TSPLIB file of ``n`` cities, imported (``mocct-smt import``): integer rows."""
    from mocct_smt.routing_io import import_routing

    tsp = folder / f"int-{n}.tsp"
    cities = [(round(x), round(y)) for x, y in _cities(n)]
    lines = [f"NAME: r{n}", "TYPE: TSP", f"DIMENSION: {n}", "EDGE_WEIGHT_TYPE: EUC_2D", "NODE_COORD_SECTION"]
    lines += [f"{i + 1} {x} {y}" for i, (x, y) in enumerate(cities)]
    tsp.write_text("\n".join([*lines, "EOF", ""]))
    out = folder / f"int-{n}.yaml"
    out.write_text(import_routing(tsp))
    return out


def _decimal_rows(n: int, sparse: bool) -> list[list[str]]:
    """Three-decimal Euclidean road lengths as text; ``sparse``: each site's 8 nearest roads, both ways."""
    cities = _cities(n)
    rows = [[f"{math.dist(p, q):.3f}" if p is not q else "0" for q in cities] for p in cities]
    if sparse:
        keep = [[False] * n for _ in range(n)]
        for i, p in enumerate(cities):
            near = sorted(range(n), key=lambda j: math.dist(p, cities[j]))[1:9]
            for j in near:
                keep[i][j] = keep[j][i] = True
        rows = [[v if keep[i][j] or i == j else "null" for j, v in enumerate(row)] for i, row in enumerate(rows)]
    return rows


def _instance(n: int, rows: list[list[str]] | None, coords: bool) -> dict[str, Any]:
    ids = [f"c{i}" for i in range(1, n)] + ["depot"]
    cities = _cities(n)
    at = (lambda i: {"at": [f"{cities[i][0]:.3f}", f"{cities[i][1]:.3f}"]}) if coords else (lambda i: {})
    data: dict[str, Any] = {
        "name": f"load-{n}", "mode": "single-only", "combine": "sum",
        "goals": [{"id": "depot", **at(n - 1)}],
        "robots": [{"id": "r1", "at": "depot"}],
        "objects": [{"id": ids[i], **at(i)} for i in range(n - 1)],
        "goal": "forall o. at(o, depot)",
    }
    if rows is not None:
        data["distances"] = {"sites": ids, "matrix": rows}
    return data


def _yaml(data: dict[str, Any], flow: bool = False) -> str:
    """``data`` (numbers as text) as YAML: one object a line, one matrix row a line (``flow``: the matrix on one line)."""

    def flow(item: dict[str, Any]) -> str:
        return "{" + ", ".join(f"{k}: [{', '.join(v)}]" if isinstance(v, list) else f"{k}: {v}"
                               for k, v in item.items()) + "}"

    lines = [f"name: {data['name']}", f"mode: {data['mode']}", f"combine: {data['combine']}"]
    for key in ("goals", "robots", "objects"):
        lines += [f"{key}:", *(f"  - {flow(item)}" for item in data[key])]
    if "distances" in data:
        lines += ["distances:", f"  sites: [{', '.join(data['distances']['sites'])}]"]
        rows = ["[" + ", ".join(row) + "]" for row in data["distances"]["matrix"]]
        lines += [f"  matrix: [{', '.join(rows)}]"] if flow else ["  matrix:", *(f"    - {row}" for row in rows)]
    lines.append(f'goal: "{data["goal"]}"')
    return "\n".join(lines) + "\n"


def _json(data: dict[str, Any]) -> str:
    """``data`` as JSON, its numbers unquoted: one matrix row a line."""
    text = json.dumps({k: v for k, v in data.items() if k != "distances"})
    if "distances" in data:
        rows = ",\n".join("[" + ", ".join(row) + "]" for row in data["distances"]["matrix"])
        sites = json.dumps(data["distances"]["sites"])
        text = text[:-1] + f', "distances": {{"sites": {sites}, "matrix": [\n{rows}]}}}}'
    for value in {v for item in data["objects"] + data["goals"] for v in item.get("at", [])}:
        text = text.replace(f'"{value}"', value)
    return text + "\n"


def write_file(form: str, n: int, folder: Path) -> Path:
    """The file of ``form`` at ``n`` sites in ``folder`` (written once)."""
    suffix = ".json" if form.startswith("json") else ".yaml"
    path = folder / f"{form}-{n}{suffix}"
    if path.exists():
        return path
    if form == "int":
        return _tsplib(n, folder)
    if form == "json-int":
        text = _tsplib(n, folder).read_text()
        rows = [line.strip()[3:-1].split(", ") for line in text.splitlines() if line.startswith("    - [")]
        order = [*range(1, n), 0]  # the import lists the depot first
        rows = [[rows[i][j] for j in order] for i in order]
        path.write_text(_json(_instance(n, rows, coords=False)))
        return path
    rows = None if form == "coords" else _decimal_rows(n, sparse=form == "dec-sparse")  # flow: dec's matrix
    data = _instance(n, rows, coords=form == "coords")
    path.write_text(_json(data) if suffix == ".json" else _yaml(data, flow=form == "flow"))
    return path


# ---------------------------------------------------------------------- the runs


def export_tree(ref: str, folder: Path) -> Path:
    """``mocct_smt`` of commit ``ref`` into ``folder`` (``git archive``)."""
    data = subprocess.run(["git", "-C", str(ROOT), "archive", ref, "mocct_smt"], capture_output=True,
                          check=True).stdout
    with tarfile.open(fileobj=BytesIO(data)) as tar:
        tar.extractall(folder, filter="data")
    return folder


def run_load(path: Path, tree: Path, timeout: float) -> dict[str, Any]:
    """One load of ``path`` in a child process with ``tree``'s ``mocct_smt`` first on its path."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    try:
        proc = subprocess.run([sys.executable, "-c", CHILD, str(path)], capture_output=True, text=True,
                              cwd=tree, env=env, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"cpu_s": math.nan, "wall_s": timeout, "status": f"> {timeout:.0f} s"}
    if proc.returncode:
        return {"cpu_s": math.nan, "wall_s": math.nan, "status": f"exit {proc.returncode}: {proc.stderr[-200:]}"}
    return {**json.loads(proc.stdout.splitlines()[-1]), "status": "ok"}


def run_cli(path: Path, tree: Path, timeout: float, limit: float) -> tuple[float, float]:
    """Wall seconds of the whole ``mocct-smt solve FILE --engine ons --time-limit LIMIT --json`` process, and of it
    without the solve (``stats.time_s``: start-up, loading, the report). The limit counts the loading too (SPEC
    Section 7): a load it stops gives no plan and NaN."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    cmd = [sys.executable, "-m", "mocct_smt", "solve", str(path), "--engine", "ons", "--time-limit", str(limit),
           "--json"]
    start = time.perf_counter()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tree, env=env, timeout=timeout, check=False)
    except subprocess.TimeoutExpired:
        return timeout, math.nan
    wall = time.perf_counter() - start
    try:
        solve_s = float(json.loads(proc.stdout)["stats"]["time_s"])
    except (ValueError, KeyError, TypeError):
        return wall, math.nan
    return wall, wall - solve_s


def profile(path: Path, top: int = 12) -> None:
    """One load of ``path`` by this checkout under cProfile: the functions that take the most time."""
    import cProfile
    import pstats

    sys.path.insert(0, str(ROOT))
    from mocct_smt.loader import load_instance

    prof = cProfile.Profile()
    prof.runcall(load_instance, path)
    stats = pstats.Stats(prof)
    print(f"cProfile of one load of {path.name} (this checkout; tottime: time in the function itself)")
    stats.sort_stats("tottime").print_stats(top)


# ---------------------------------------------------------------------- the table


def _median(rows: list[dict[str, Any]], key: str) -> float:
    values = [float(r[key]) for r in rows if r[key] != "" and not math.isnan(float(r[key]))]
    return statistics.median(values) if values else math.nan


def table(rows: list[dict[str, Any]], codes: list[str]) -> str:
    """The medians per form, size and code, and this checkout's time over the baseline's."""
    head = ["form", "sites", "MB"] + [f"{c}: CPU s (wall s)" for c in codes]
    if len(codes) == 2:
        head.append(f"{codes[1]} / {codes[0]} (CPU)")
    if any(r["cli_wall_s"] != "" for r in rows):
        head += [f"{c}: whole solve process (without the solve), wall s" for c in codes]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    keys = list(dict.fromkeys((r["form"], int(r["sites"])) for r in rows))
    for form, n in keys:
        mine = [r for r in rows if r["form"] == form and int(r["sites"]) == n]
        cells = [form, str(n), f"{int(mine[0]['bytes']) / 2**20:.1f}"]
        cpu = {c: _median([r for r in mine if r["code"] == c], "cpu_s") for c in codes}
        for c in codes:
            wall = _median([r for r in mine if r["code"] == c], "wall_s")
            stopped = [r["status"] for r in mine if r["code"] == c and r["status"] != "ok"]
            cells.append(stopped[0] if stopped and math.isnan(cpu[c]) else f"{cpu[c]:.2f} ({wall:.1f})")
        if len(codes) == 2:
            cells.append(f"{cpu[codes[1]] / cpu[codes[0]]:.3f}" if cpu[codes[0]] > 0 else "–")
        if len(head) > len(cells):
            cells += [f"{_median([r for r in mine if r['code'] == c], 'cli_wall_s'):.1f} "
                      f"({_median([r for r in mine if r['code'] == c], 'cli_unsolved_s'):.1f})" for c in codes]
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out) + "\n"


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark; write the CSV and the table."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 4000])
    ap.add_argument("--forms", nargs="+", choices=FORMS, default=list(FORMS))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--baseline", default="main", help="a commit, or 'none'")
    ap.add_argument("--cli", action="store_true", help="also time the whole solve process")
    ap.add_argument("--cli-limit", type=float, default=30.0, help="its --time-limit (which counts the loading)")
    ap.add_argument("--timeout", type=float, default=900.0)
    ap.add_argument("--profile", choices=FORMS, help="cProfile one load of this form at the first size")
    ap.add_argument("--files", type=Path, help="where the files are kept (default: a temporary folder)")
    ap.add_argument("--name", default="load")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        folder = args.files or Path(tmp) / "files"
        folder.mkdir(parents=True, exist_ok=True)
        if args.profile:
            profile(write_file(args.profile, args.sizes[0], folder))
            return 0
        trees = {"new": ROOT}
        if args.baseline != "none":
            trees = {"base": export_tree(args.baseline, Path(tmp) / "base"), **trees}
        rows: list[dict[str, Any]] = []
        for n in args.sizes:
            for form in args.forms:
                path = write_file(form, n, folder)
                for k in range(args.repeat):
                    for code, tree in trees.items():
                        got = run_load(path, tree, args.timeout)
                        cli = run_cli(path, tree, args.timeout, args.cli_limit) if args.cli else ("", "")
                        rows.append({"form": form, "sites": n, "bytes": path.stat().st_size, "code": code,
                                     "repeat": k, "cpu_s": got["cpu_s"], "wall_s": got["wall_s"],
                                     "cli_wall_s": cli[0], "cli_unsolved_s": cli[1], "status": got["status"]})
                        print(json.dumps(rows[-1]), flush=True)
    RESULTS.mkdir(exist_ok=True)
    with open(RESULTS / f"{args.name}.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    load = os.getloadavg()
    md = (f"# Loading large files (`bench/load.py`)\n\nMedians of {args.repeat} loads each, CPU seconds of the "
          f"child (wall in parentheses); baseline `{args.baseline}`; load average at the end "
          f"{load[0]:.1f}, {load[1]:.1f}, {load[2]:.1f} on {os.cpu_count()} cores.\n\n" + table(rows, list(trees)))
    (RESULTS / f"{args.name}.md").write_text(md)
    print(md)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Cooperation at lab scale: cost, lower bound, certified gap and wall time per engine and time limit, beside a baseline.

The instances are ``domains/cooperative/`` (``make.py`` writes them; its
``BENCH`` names the benchmark's: the lab family of issue 32 and the paper's
Figure 5 setting at 15–30 objects, issue 34 item 9). Every engine runs on
every instance at every time limit (default 10 s and 60 s), one run at a
time, each in a child process of its own that loads the instance and calls
:func:`mocct_smt.api.solve` (what ``mocct-smt solve`` calls). The
**baseline** is the default engine (``auto``) of another commit (``--baseline
REF``, default ``main``): its ``mocct_smt`` is taken out of git
(``git archive``) into a temporary folder and put first on the child's
``PYTHONPATH``, so both run in the same bench, on the same machine, with the
same load. (Not through ``mocct-smt batch``'s executor, which runs this
checkout's code only.)

Per run: the status, the cost and lower bound of the result, the certified
gap ``(cost − lower bound) / cost``, ``solve_s`` (the solve call, from the
engine's start to the validated result: what the time limit governs) and
``process_s`` (the whole child: interpreter, imports, loading), with the
overrun ratio ``(solve_s − T) / max(1, 0.05 T)`` (at most 1: within the
SPEC's allowance). Every plan, the baseline's too, is replayed by this
checkout's validator in the parent; a plan it rejects is a bug and stops the
bench (exit 1).

Resumable: each finished run is appended to ``bench/results/NAME.csv`` at
once; a rerun skips every (instance, engine, limit) whose row has the same
code (the commit, and a hash of the working tree's ``mocct_smt`` when it has
changes) and the same instance text. ``--fresh`` starts over.

Writes ``bench/results/NAME.csv`` and ``NAME.md``: per limit, a table of
every instance (the baseline's cost, each engine's cost against it, lower
bound, gap, solve time), and the medians.

Usage::

    .venv/bin/python bench/cooperative.py [--limits 10 60] [--engines auto trips lns ons]
        [--baseline main] [--instances coop-n15-m2-max ...] [--name cooperative] [--out bench/results]
        [--fresh] [--report]
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import json
import math
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from collections.abc import Iterable, Sequence
from io import BytesIO
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
DOMAIN = ROOT / "domains" / "cooperative"
RESULTS = ROOT / "bench" / "results"
ENGINES = ("auto", "trips", "lns", "ons")
LIMITS = (10.0, 60.0)
FIELDS = (
    "instance", "engine", "code", "limit_s", "status", "cost", "lower_bound", "gap", "solve_s", "process_s",
    "overrun_ratio", "stopped", "detail", "instance_sha",
)

CHILD = """
import json, sys, time
from mocct_smt import load_instance
from mocct_smt.api import solve
from mocct_smt.engines import get_engine
get_engine(sys.argv[2])  # the engine's imports are the process's, not the solve's
inst = load_instance(sys.argv[1])
t = time.perf_counter()
res = solve(inst, sys.argv[2], time_limit=float(sys.argv[3]))
solve_s = time.perf_counter() - t
steps = None if res.steps is None else [[[list(op.robots), list(op.sources), op.anchor, op.dest] for op in st]
                                        for st in res.steps]
import mocct_smt
print(json.dumps({"where": mocct_smt.__file__, "solve_s": solve_s, "status": res.status.value, "cost": res.cost, "lower_bound": res.lower_bound,
                  "steps": steps, "stats": {k: res.stats.get(k) for k in ("stopped", "engines", "start_kind")}},
                 default=str))
"""


def instances(names: Sequence[str] | None) -> list[Path]:
    """The benchmark's instance files (``make.py``'s ``BENCH``), or those named (stems under the domain, or paths)."""
    if not names:
        sys.path.insert(0, str(DOMAIN))
        from make import BENCH  # type: ignore[import-not-found]

        names = list(BENCH)
    return [Path(n) if n.endswith((".yaml", ".json")) else DOMAIN / f"{n}.yaml" for n in names]


def code_id(ref: str | None = None) -> str:
    """The commit of ``ref`` (or of HEAD, with a hash of the working tree's ``mocct_smt`` if it has changes)."""
    git = ["git", "-C", str(ROOT)]
    commit = subprocess.run([*git, "rev-parse", "--short", ref or "HEAD"], capture_output=True, text=True,
                            check=True).stdout.strip()
    if ref is not None:
        return commit
    dirty = subprocess.run([*git, "status", "--porcelain", "mocct_smt"], capture_output=True, text=True).stdout
    if not dirty.strip():
        return commit
    digest = hashlib.sha256()
    for path in sorted((ROOT / "mocct_smt").rglob("*.py")):
        digest.update(path.read_bytes())
    return f"{commit}+{digest.hexdigest()[:8]}"


def export_tree(ref: str, folder: Path) -> None:
    """``mocct_smt`` of commit ``ref`` into ``folder`` (``git archive``)."""
    data = subprocess.run(["git", "-C", str(ROOT), "archive", ref, "mocct_smt"], capture_output=True,
                          check=True).stdout
    with tarfile.open(fileobj=BytesIO(data)) as tar:
        tar.extractall(folder, filter="data")


def run_one(path: Path, engine: str, limit: float, pythonpath: str | None) -> dict[str, Any]:
    """One solve in a child process; its result (the plan as index lists) and times."""
    env = dict(os.environ)
    if pythonpath is not None:
        env["PYTHONPATH"] = pythonpath + os.pathsep + env.get("PYTHONPATH", "")
    cmd = [sys.executable, "-c", CHILD, str(path), engine, repr(limit)]
    # ``python -c`` puts its working directory first on the path: the baseline's folder, or this checkout
    cwd = pythonpath or ROOT
    t = time.perf_counter()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd, env=env, timeout=3 * limit + 120)
        lines = proc.stdout.strip().splitlines()
        out = json.loads(lines[-1]) if lines else {"status": f"exit {proc.returncode}: {proc.stderr[-300:]}"}
    except subprocess.TimeoutExpired:
        out = {"status": "killed"}
    out["process_s"] = time.perf_counter() - t
    out["where"] = out.get("where")
    return out


def validated(path: Path, out: dict[str, Any]) -> float | None:
    """The plan's cost by this checkout's validator (``None`` without a plan); exits 1 on an invalid plan."""
    from mocct_smt import load_instance
    from mocct_smt.errors import PlanError
    from mocct_smt.steps import Operation
    from mocct_smt.validate import validate_steps

    if not out.get("steps"):
        return None
    steps = [tuple(Operation(tuple(r), tuple(s), a, d) for r, s, a, d in st) for st in out["steps"]]
    try:
        return validate_steps(load_instance(path), steps).cost
    except PlanError as exc:
        sys.exit(f"invalid plan on {path.stem}: {exc}")


def row_of(path: Path, engine: str, code: str, limit: float, out: dict[str, Any]) -> dict[str, Any]:
    """The CSV row of one run."""
    cost = validated(path, out)
    lower = out.get("lower_bound")
    gap = None if cost is None or lower is None or cost <= 0 else (cost - lower) / cost
    solve_s = out.get("solve_s")
    stats = out.get("stats") or {}
    detail = stats.get("start_kind") or ""
    if stats.get("engines"):
        detail = ";".join(f"{k}={v.get('status')}" for k, v in stats["engines"].items() if isinstance(v, dict))
    return {
        "instance": path.stem, "engine": engine, "code": code, "limit_s": limit, "status": out.get("status"),
        "cost": None if cost is None else round(cost, 3), "lower_bound": None if lower is None else round(lower, 3),
        "gap": None if gap is None else round(gap, 4), "solve_s": None if solve_s is None else round(solve_s, 2),
        "process_s": round(out["process_s"], 2),
        "overrun_ratio": None if solve_s is None else round((solve_s - limit) / max(1.0, 0.05 * limit), 2),
        "stopped": stats.get("stopped") or "", "detail": detail,
        "instance_sha": hashlib.sha256(path.read_bytes()).hexdigest()[:12],
    }


def read_rows(csv_path: Path) -> list[dict[str, Any]]:
    """The rows stored so far."""
    if not csv_path.exists():
        return []
    with csv_path.open(newline="") as fh:
        return list(csv.DictReader(fh))


def append_row(csv_path: Path, row: dict[str, Any]) -> None:
    """Append one whole row (the header first in a new file), flushed to disk."""
    new = not csv_path.exists()
    with csv_path.open("a", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=FIELDS)
        if new:
            w.writeheader()
        w.writerow(row)
        fh.flush()
        os.fsync(fh.fileno())


def _num(value: Any) -> float | None:
    try:
        x = float(value)
    except (TypeError, ValueError):
        return None
    return None if math.isnan(x) else x


def _median(values: Iterable[float | None]) -> float | None:
    got = [v for v in values if v is not None]
    return statistics.median(got) if got else None


def _fmt(x: float | None, spec: str = ",.0f") -> str:
    return "–" if x is None else format(x, spec)


def report(rows: list[dict[str, Any]], baseline: str, engines: Sequence[str], limits: Sequence[float]) -> str:
    """The Markdown tables of the latest rows: per limit, every instance, then the medians."""
    latest: dict[tuple[str, str, float], dict[str, Any]] = {}
    for r in rows:
        latest[(r["instance"], r["engine"], float(r["limit_s"]))] = r
    names = sorted({r["instance"] for r in rows}, key=lambda s: (s.startswith("fig5"), s))
    cols = [baseline, *engines]
    out: list[str] = []
    for limit in limits:
        out += [f"### {limit:g} s", "", "| instance | " + " | ".join(
            f"{e} cost (vs base) | lb | gap | solve s" if e != baseline else f"{e} cost | gap | solve s" for e in cols
        ) + " |", "|---" * (1 + 4 * len(cols) - 1) + "|"]
        ratios: dict[str, list[float | None]] = {e: [] for e in cols}
        gaps: dict[str, list[float | None]] = {e: [] for e in cols}
        for name in names:
            base = latest.get((name, baseline, limit))
            base_cost = _num(base["cost"]) if base else None
            cells = [name]
            for e in cols:
                r = latest.get((name, e, limit))
                cost, lb, gap = (_num(r[k]) for k in ("cost", "lower_bound", "gap")) if r else (None, None, None)
                solve = _num(r["solve_s"]) if r else None
                ratio = cost / base_cost if cost is not None and base_cost else None
                ratios[e].append(ratio)
                gaps[e].append(gap)
                if e == baseline:
                    cells += [_fmt(cost), _fmt(gap, ".0%"), _fmt(solve, ".1f")]
                else:
                    cells += [f"{_fmt(cost)} ({_fmt(None if ratio is None else ratio - 1, '+.1%')})", _fmt(lb),
                              _fmt(gap, ".0%"), _fmt(solve, ".1f")]
            out.append("| " + " | ".join(cells) + " |")
        med = ["**median**"]
        for e in cols:
            r_med, g_med = _median(ratios[e]), _median(gaps[e])
            if e == baseline:
                med += ["", _fmt(g_med, ".0%"), ""]
            else:
                med += [_fmt(None if r_med is None else r_med - 1, "+.1%"), "", _fmt(g_med, ".0%"), ""]
        out += ["| " + " | ".join(med) + " |", ""]
    out += limits_summary(list(latest.values()))
    return "\n".join(out) + "\n"


def limits_summary(rows: list[dict[str, Any]]) -> list[str]:
    """How many runs ended within max(1 s, 5 %) of their limit, and the worst, per engine."""
    lines = ["### Time limits", "", "| engine | runs | within max(1 s, 5 %) | worst solve_s − limit | worst process_s − limit |",
             "|---|---|---|---|---|"]
    for e in sorted({r["engine"] for r in rows}):
        mine = [r for r in rows if r["engine"] == e and _num(r["solve_s"]) is not None]
        if not mine:
            continue
        over = [_num(r["solve_s"]) - float(r["limit_s"]) for r in mine]  # type: ignore[operator]
        whole = [_num(r["process_s"]) - float(r["limit_s"]) for r in mine]  # type: ignore[operator]
        within = sum(1 for r in mine if (_num(r["overrun_ratio"]) or 0.0) <= 1.0)
        lines.append(f"| {e} | {len(mine)} | {within} | {max(over):+.2f} s | {max(whole):+.2f} s |")
    return [*lines, ""]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--limits", type=float, nargs="+", default=list(LIMITS))
    ap.add_argument("--engines", nargs="+", default=list(ENGINES))
    ap.add_argument("--baseline", default="main", help="the commit whose auto is the baseline ('' for none)")
    ap.add_argument("--instances", nargs="+", help="stems under domains/cooperative/ (default: make.py's BENCH)")
    ap.add_argument("--name", default="cooperative")
    ap.add_argument("--out", default=str(RESULTS), help="the folder of NAME.csv and NAME.md")
    ap.add_argument("--fresh", action="store_true")
    ap.add_argument("--report", action="store_true", help="only rewrite the tables from the CSV")
    args = ap.parse_args(argv)
    csv_path, md_path = Path(args.out) / f"{args.name}.csv", Path(args.out) / f"{args.name}.md"
    if args.fresh and csv_path.exists():
        csv_path.unlink()
    mine = code_id()
    base_code = code_id(args.baseline) if args.baseline else None
    base_label = f"auto@{base_code}" if base_code else "auto@none"
    if not args.report:
        run_all(args, csv_path, mine, base_code, base_label)
    rows = read_rows(csv_path)
    md_path.write_text(f"Code: {mine}; baseline: {base_label}\n\n" + report(rows, base_label, args.engines, args.limits))
    print(md_path.read_text())
    return 0


def run_all(args: argparse.Namespace, csv_path: Path, mine: str, base_code: str | None, base_label: str) -> None:
    """Every (instance, limit, engine) run not yet stored with this code, the baseline's first."""
    done = {(r["instance"], r["engine"], float(r["limit_s"]), r["code"], r["instance_sha"]) for r in read_rows(csv_path)}
    csv_path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        if base_code is not None:
            export_tree(base_code, Path(tmp))
        jobs: list[tuple[str, str, str | None]] = [(e, mine, None) for e in args.engines]
        if base_code is not None:
            jobs.insert(0, (base_label, base_code, tmp))
        for path in instances(args.instances):
            sha = hashlib.sha256(path.read_bytes()).hexdigest()[:12]
            for limit in args.limits:
                for label, code, pythonpath in jobs:
                    if (path.stem, label, limit, code, sha) in done:
                        continue
                    engine = "auto" if pythonpath is not None else label
                    row = row_of(path, label, code, limit, run_one(path, engine, limit, pythonpath))
                    append_row(csv_path, row)
                    print(json.dumps(row), flush=True)


if __name__ == "__main__":
    sys.exit(main())

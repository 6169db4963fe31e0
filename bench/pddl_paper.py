"""The external planners on the paper scenarios: SymK through files and UP's reader, ENHSP on the numeric export.

What the slow suite once asserted on ``domains/paper/*.yaml`` and could not
finish on its own 2-core machine: the round trip of the ground
export through files, unified-planning's ``PDDLReader`` and SymK (a plan
the validator accepts, ``SOLVED_OPTIMALLY``), and ``pddl:enhsp`` on the
numeric export (a valid ``SOLVED_SATISFICING`` plan). The suite keeps both
properties on the scenarios cut to a few objects (``tests/pddl/test_roundtrip.py``,
``tests/engines/test_pddl.py``); this script reports the full scenarios.

For each scenario, one after the other in this one process, with the same
time limit for each planner:

* the round trip: the ground export's size, the time UP's reader needs to
  read it back (in a child process, ended at ``--read-limit``), SymK on the read-back problem (its UP status and time), the
  plan mapped back to steps and validated (its cost under the scenario's
  combine);
* ``pddl:enhsp``: its planner status, time and validated cost;
* ``astar`` with the same limit: the step-model optimum for comparison.

    .venv/bin/python bench/pddl_paper.py [--time-limit 60] [--read-limit 300] [--only fig1,s2] [--out pddl_paper]

Writes ``bench/results/NAME.csv`` (one row per scenario; the rows of scenarios a run with ``--only``
does not redo are kept) and ``NAME.md``.
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import sys
import tempfile
import time
import warnings
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mocct_smt import load_instance, solve, validate_steps  # noqa: E402
from mocct_smt.model import Instance  # noqa: E402
from mocct_smt.pddl import (  # noqa: E402
    GroundingCapError,
    build_task,
    export_pddl,
    group_steps,
    sequential_to_ops,
)

RESULTS = Path(__file__).resolve().parent / "results"
PAPER = Path(__file__).resolve().parents[1] / "domains" / "paper"


def _read_and_solve(directory: str, limit: float, out: Any) -> None:
    """In a child: UP's reader on DIRECTORY's files, then SymK; each stage's time and result on ``out``."""
    from unified_planning.environment import get_environment
    from unified_planning.io import PDDLReader

    d = Path(directory)
    env = get_environment()
    env.credits_stream = None
    t = time.perf_counter()
    problem = PDDLReader().parse_problem(str(d / "domain.pddl"), str(d / "problem.pddl"))
    out.put({"read_s": round(time.perf_counter() - t, 2)})
    t = time.perf_counter()
    with env.factory.OneshotPlanner(name="symk-opt") as planner, contextlib.chdir(d):
        res = planner.solve(problem, timeout=limit)
    names = None if res.plan is None else [a.action.name for a in res.plan.actions]
    out.put({"symk_s": round(time.perf_counter() - t, 2), "rt_status": res.status.name, "actions": names})


def round_trip(inst: Instance, limit: float, read_limit: float) -> dict[str, Any]:
    """The ground export through files, UP's reader and SymK (in a child, which the limits end); what each
    part took and what came back."""
    import multiprocessing as mp
    import queue

    row: dict[str, Any] = {}
    with tempfile.TemporaryDirectory(prefix="pddl-paper-") as work:
        d = Path(work)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)
                export_pddl(inst, d, ground=True)
        except GroundingCapError as exc:  # f3's counting goal: past the classical export's cap
            row["rt_status"] = f"export refused ({' '.join(str(exc).split())[:120]})"
            return row
        row["ground_bytes"] = sum(p.stat().st_size for p in d.glob("*.pddl"))
        out: Any = mp.get_context("spawn").Queue()
        child = mp.get_context("spawn").Process(target=_read_and_solve, args=(work, limit, out), daemon=True)
        child.start()
        # the reader has no limit of its own: the child is ended at read_limit, SymK gets its own limit after
        for stage, wait in (("reading back", read_limit), ("SymK", limit + 30.0)):
            try:
                row |= out.get(timeout=wait)
            except queue.Empty:
                row["rt_status"] = f"stopped while {stage} (> {wait:g} s)"
                break
        child.terminate()
        child.join()
    names = row.pop("actions", None)
    if names is not None:
        task = build_task(inst)
        steps = group_steps(inst, sequential_to_ops(inst, [task.actions[n] for n in names]))
        row["rt_cost"] = round(validate_steps(inst, steps).cost, 3)
    return row


def enhsp(inst: Instance, limit: float) -> dict[str, Any]:
    """``pddl:enhsp`` on the numeric export: its planner status, time and validated cost."""
    got = solve(inst, "pddl:enhsp", time_limit=limit)
    row: dict[str, Any] = {
        "enhsp_status": got.stats.get("planner_status"),
        "enhsp_s": got.stats.get("time_s"),
    }
    if got.steps is not None:
        row["enhsp_cost"] = round(validate_steps(inst, got.steps).cost, 3)
    return row


def astar(inst: Instance, limit: float) -> dict[str, Any]:
    got = solve(inst, "astar", time_limit=limit)
    return {"astar_status": got.status.value, "astar_cost": None if got.cost is None else round(got.cost, 3),
            "astar_s": round(float(got.stats.get("time_s", 0.0)), 2)}


FIELDS = ["scenario", "objects", "robots", "combine", "ground_bytes", "read_s", "rt_status", "symk_s", "rt_cost",
          "enhsp_status", "enhsp_s", "enhsp_cost", "astar_status", "astar_cost", "astar_s"]


def table(rows: list[dict[str, Any]], limit: float) -> str:
    head = [
        f"The external planners on the paper scenarios, {limit:g} s for each planner (`bench/pddl_paper.py`).",
        "Round trip: the ground export read back by UP's PDDLReader, solved by SymK, mapped back and validated;",
        "ENHSP: `pddl:enhsp` on the numeric export. Costs are step-model costs under the scenario's combine",
        "(SymK optimises the sum of the sequential plan, so under max its plan need not be the optimum).",
        "",
        "| " + " | ".join(FIELDS) + " |",
        "|" + "---|" * len(FIELDS),
    ]
    body = ["| " + " | ".join("" if r.get(f) is None else str(r[f]) for f in FIELDS) + " |" for r in rows]
    return "\n".join(head + body) + "\n"


def _earlier_rows(path: Path, names: list[str]) -> list[dict[str, Any]]:
    """The rows of NAME.csv for scenarios this run does not redo (a run with --only adds to the table)."""
    if not path.exists():
        return []
    with open(path, newline="") as fh:
        return [{k: v or None for k, v in r.items()} for r in csv.DictReader(fh) if r["scenario"] not in names]


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--time-limit", type=float, default=60.0, help="seconds for each planner (and astar)")
    ap.add_argument("--read-limit", type=float, default=300.0, help="seconds for UP's reader on the ground export")
    ap.add_argument("--only", default="", help="comma-separated scenario names (default: all of domains/paper)")
    ap.add_argument("--out", default="pddl_paper", help="results/NAME.csv and NAME.md")
    args = ap.parse_args(argv)
    names = [n for n in args.only.split(",") if n] or sorted(p.stem for p in PAPER.glob("*.yaml"))
    RESULTS.mkdir(parents=True, exist_ok=True)
    rows = _earlier_rows(RESULTS / f"{args.out}.csv", names)
    for name in names:
        inst = load_instance(PAPER / f"{name}.yaml")
        row: dict[str, Any] = {"scenario": name, "objects": inst.n_objects, "robots": inst.n_robots,
                               "combine": inst.combine.value}
        row |= round_trip(inst, args.time_limit, args.read_limit)
        row |= enhsp(inst, args.time_limit)
        row |= astar(inst, args.time_limit)
        rows.append(row)
        rows.sort(key=lambda r: r["scenario"])
        print(row, flush=True)
        with open(RESULTS / f"{args.out}.csv", "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=FIELDS)
            w.writeheader()
            w.writerows(rows)
        (RESULTS / f"{args.out}.md").write_text(table(rows, args.time_limit))
    print(table(rows, args.time_limit))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

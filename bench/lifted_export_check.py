"""The lifted PDDL export of two checkouts, side by side: the same SAS+ task for the planners, and SymK's time on each.

Usage::

    .venv/bin/python bench/lifted_export_check.py --before /path/to/other/checkout [--seeds 10] [--objects 4]

For each seed of the Figure 5 setting (``generate --objects N --robots 2
--combine sum``), both checkouts export the lifted classical PDDL; SymK's
translator (the Fast Downward translator that ``up-symk`` ships) grounds
each, and the two SAS+ tasks are compared: the variables (each as its set of
atoms), the mutex groups, and every ground operator with its cost. Then
SymK's default search (``sym_bd(bound=infinity)``, as the integration runs
it) solves both exports, one after the other, the order alternating by seed
so that neither export always runs first on a loaded machine. Writes
``bench/results/lifted_export_check.csv`` and prints the medians.

The other checkout runs with this one's ``.venv`` and its own source tree
first on ``PYTHONPATH``.
"""

from __future__ import annotations

import argparse
import csv
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "bench" / "results"
sys.path.insert(0, str(ROOT))

from mocct_smt.pddl.planners import driver_path  # noqa: E402


def _mocct(tree: Path, *args: str) -> None:
    env = {**os.environ, "PYTHONPATH": str(tree)}
    subprocess.run([sys.executable, "-m", "mocct_smt", *args], check=True, env=env, cwd=tree, capture_output=True)


def sas_task(path: Path) -> tuple[Counter[frozenset[str]], list[int], Counter[tuple[str, str]]]:
    """A translator output's variables (atom sets), mutex group sizes and (operator, cost) pairs, names lower-cased."""
    lines = path.read_text().splitlines()
    variables: Counter[frozenset[str]] = Counter()
    mutexes: list[int] = []
    operators: Counter[tuple[str, str]] = Counter()
    i = 0
    while i < len(lines):
        if lines[i] == "begin_variable":
            size = int(lines[i + 3])
            variables[frozenset(re.sub(r"\s+", " ", v.lower()) for v in lines[i + 4 : i + 4 + size])] += 1
            i += 4 + size
        elif lines[i] == "begin_mutex_group":
            mutexes.append(int(lines[i + 1]))
            i += 2 + mutexes[-1]
        elif lines[i] == "begin_operator":
            end = lines.index("end_operator", i)
            operators[(lines[i + 1].lower(), lines[end - 1])] += 1
            i = end + 1
        else:
            i += 1
    return variables, sorted(mutexes), operators


def _translate(folder: Path) -> Path:
    driver = driver_path("symk-opt")
    subprocess.run([sys.executable, str(driver), "--translate", "domain.pddl", "problem.pddl"], cwd=folder,
                   check=True, capture_output=True)
    return folder / "output.sas"


def _symk(folder: Path, limit: float) -> tuple[float, str]:
    """SymK's wall seconds on the folder's export and its plan cost ('' if none within the limit)."""
    driver = driver_path("symk-opt")
    t0 = time.perf_counter()
    try:
        proc = subprocess.run([sys.executable, str(driver), "--plan-file", "plan", "domain.pddl", "problem.pddl",
                               "--search-options", "--search", "sym_bd(bound=infinity)"], cwd=folder,
                              capture_output=True, text=True, timeout=limit)
    except subprocess.TimeoutExpired:
        return round(time.perf_counter() - t0, 3), ""
    found = re.search(r"Plan cost: (\d+)", proc.stdout)
    return round(time.perf_counter() - t0, 3), found.group(1) if found else ""


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--before", type=Path, required=True, help="the other checkout")
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--objects", type=int, default=4)
    parser.add_argument("--time-limit", type=float, default=120.0)
    args = parser.parse_args(argv)
    trees = {"before": args.before.resolve(), "after": ROOT}
    rows = []
    with tempfile.TemporaryDirectory(prefix="lifted-check-") as tmp:
        work = Path(tmp)
        for seed in range(args.seeds):
            inst = work / f"n{args.objects}-s{seed}.yaml"
            _mocct(ROOT, "generate", "--objects", str(args.objects), "--robots", "2", "--seed", str(seed),
                   "--combine", "sum", "-o", str(inst))
            tasks = {}
            for name, tree in trees.items():
                (work / name / str(seed)).mkdir(parents=True)
                _mocct(tree, "export-pddl", str(inst), "-o", str(work / name / str(seed)))
                tasks[name] = sas_task(_translate(work / name / str(seed)))
            same = tasks["before"] == tasks["after"]
            order = ["before", "after"] if seed % 2 == 0 else ["after", "before"]
            for name in order:
                wall, cost = _symk(work / name / str(seed), args.time_limit)
                rows.append({"seed": seed, "export": name, "variables": sum(tasks[name][0].values()),
                             "operators": sum(tasks[name][2].values()), "same_task": same, "symk_s": wall,
                             "cost": cost})
                print(rows[-1], flush=True)
    RESULTS.mkdir(exist_ok=True)
    with (RESULTS / "lifted_export_check.csv").open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    for name in trees:
        times = [r["symk_s"] for r in rows if r["export"] == name]
        solved = sum(1 for r in rows if r["export"] == name and r["cost"])
        print(f"{name}: median SymK {statistics.median(times):.2f} s, {solved}/{len(times)} solved")
    same_costs = all(a["cost"] == b["cost"] for a, b in zip(rows[::2], rows[1::2], strict=True))
    print(f"same SAS+ task on every seed: {all(r['same_task'] for r in rows)}; same plan costs: {same_costs}")
    return 0 if all(r["same_task"] for r in rows) and same_costs else 1


if __name__ == "__main__":
    raise SystemExit(main())

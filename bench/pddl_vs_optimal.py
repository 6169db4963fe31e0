"""The lifted PDDL export against the ground one, and SymK against astar.

Part 1, sizes: the exports of the paper scenarios (fig1, physical-both, ...),
lifted and ground, in bytes, and the time unified-planning's PDDLReader needs
to read each lifted export back.

Part 2, the Figure 5 setting with ``combine: sum`` (two robots at the centre
of a 300 × 300 arena, C1 = 1, C2 = 3, L = 100, goal F1, horizon auto; n
objects, seeds 0..S-1, ``mocct-smt generate``): for each instance, side by
side in this one process, one after the other, with the same time limit:

* the translator (Fast Downward's grounding, ``--translate`` only) on the
  lifted and on the ground export: grounding time;
* SymK (``sym_bd``) on the lifted and on the ground export: planner time
  (translation, preprocessing and search; a stopped run counts as the limit);
* ``astar``: the reference optimum (every SymK optimum is compared with it).

    .venv/bin/python bench/pddl_vs_optimal.py --n 4 --seeds 10 --time-limit 30

Writes ``bench/results/pddl_vs_optimal.csv`` (one row per run) and
``bench/results/pddl_vs_optimal.md`` (the tables).
"""

from __future__ import annotations

import argparse
import csv
import statistics
import sys
import tempfile
import time
import warnings
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mocct_smt import load_instance, solve  # noqa: E402
from mocct_smt.engines.pddl import run_planner_on_texts  # noqa: E402
from mocct_smt.generate import generate_instance  # noqa: E402
from mocct_smt.model import Instance  # noqa: E402
from mocct_smt.pddl import build_lifted, build_task, pddl_texts  # noqa: E402
from mocct_smt.pddl.lifted import LiftedTask  # noqa: E402
from mocct_smt.pddl.planners import driver_path, run_planner  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results"
PAPER = Path(__file__).resolve().parents[1] / "domains" / "paper"


def ground_texts(inst: Instance) -> tuple[str, str]:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return pddl_texts(build_task(inst))


def translate_time(domain: str, problem: str, limit: float) -> float:
    """Seconds Fast Downward's translator (its grounding) needs for the texts."""
    fd = driver_path("symk-opt")
    with tempfile.TemporaryDirectory() as work:
        (Path(work) / "d.pddl").write_text(domain)
        (Path(work) / "p.pddl").write_text(problem)
        t = time.perf_counter()
        code, _, _ = run_planner(
            [sys.executable, str(fd), "--translate", "d.pddl", "p.pddl"], work, time.perf_counter() + limit
        )
        return limit if code is None else time.perf_counter() - t


def read_back_time(task: LiftedTask) -> float:
    from unified_planning.environment import get_environment
    from unified_planning.io import PDDLReader

    env = get_environment()
    env.credits_stream = None
    t = time.perf_counter()
    PDDLReader(env).parse_problem_string(task.domain, task.problem)
    return time.perf_counter() - t


def sizes(lines: list[str]) -> None:
    lines += [
        "| scenario | lifted domain + problem (bytes) | ground (bytes) | ground / lifted | UP reads the lifted export (s) |",
        "|---|---|---|---|---|",
    ]
    read_back_time(build_lifted(load_instance(PAPER / "fig1.yaml")))  # UP's first import, not counted
    for path in sorted(PAPER.glob("*.yaml")):
        inst = load_instance(path)
        try:
            lifted = build_lifted(inst)
        except Exception as exc:  # f3's counting goal: past the classical cap (use --numeric)
            lines.append(f"| {path.stem} | {exc} | | | |")
            continue
        lsize = len(lifted.domain.encode()) + len(lifted.problem.encode())
        try:
            d, p = ground_texts(inst)
            gsize: int | None = len(d.encode()) + len(p.encode())
        except Exception:  # past a cap of the ground export (f3's goal)
            gsize = None
        rb = read_back_time(lifted)
        ratio = f"{gsize / lsize:.1f}" if gsize else "-"
        lines.append(f"| {path.stem} | {lsize} | {gsize if gsize else 'over the ground cap'} | {ratio} | {rb:.2f} |")
        print(lines[-1], flush=True)


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, nargs="+", default=[4])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--time-limit", type=float, default=30.0)
    ap.add_argument("--no-sizes", action="store_true")
    ap.add_argument("--tag", default="", help="suffix of the result files (pddl_vs_optimal<TAG>.csv/.md)")
    args = ap.parse_args(argv)
    limit = args.time_limit
    RESULTS.mkdir(parents=True, exist_ok=True)
    lines: list[str] = []
    if not args.no_sizes:
        sizes(lines)
        lines.append("")
    rows: list[dict[str, object]] = []
    lines += [
        "| n | lifted solved (≤ limit) | ground solved | same optimum as astar (lifted, ground) | "
        "median lifted / ground grounding time | median lifted / ground planner time | "
        "median SymK lifted s | median SymK ground s | median astar s |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for n in args.n:
        tr_ratio, pl_ratio, tl, tg, ta = [], [], [], [], []
        solved_l = solved_g = same_l = same_g = 0
        for seed in range(args.seeds):
            inst = Instance.from_dict(generate_instance(n, 2, seed, combine="sum"))
            ref = solve(inst, "astar", time_limit=limit * 4)
            lifted = build_lifted(inst)
            gd, gp = ground_texts(inst)
            tr_l = translate_time(lifted.domain, lifted.problem, limit)
            tr_g = translate_time(gd, gp, limit)
            got = solve(inst, "pddl:symk-opt", time_limit=limit)
            t_l = float(got.stats.get("planner_s", limit))  # the planner's run only, as for the ground export
            status_g, plan_g, t_g = run_planner_on_texts("symk-opt", gd, gp, time_limit=limit)
            cost_g = None
            if plan_g.strip():
                from mocct_smt.pddl import read_pddl_plan
                from mocct_smt.plan import plan_cost

                cost_g = plan_cost(inst, read_pddl_plan(build_task(inst), plan_g))
            ok_l = got.status.value == "optimal"
            ok_g = status_g == "SOLVED_OPTIMALLY"
            solved_l += ok_l
            solved_g += ok_g
            if ok_l and ref.cost is not None and got.cost is not None:
                same_l += abs(got.cost - ref.cost) <= 1e-6 * max(1.0, ref.cost)
            if ok_g and ref.cost is not None and cost_g is not None:
                same_g += abs(cost_g - ref.cost) <= 1e-6 * max(1.0, ref.cost)
            t_l = t_l if ok_l else limit
            t_g = t_g if ok_g else limit
            tr_ratio.append(tr_l / tr_g)
            pl_ratio.append(t_l / t_g)
            tl.append(t_l)
            tg.append(t_g)
            ta.append(float(ref.stats.get("time_s", 0.0)))
            rows.append({
                "n": n, "seed": seed, "astar_cost": ref.cost, "lifted_status": got.status.value,
                "lifted_cost": got.cost, "lifted_s": round(t_l, 3), "ground_status": status_g,
                "ground_cost": cost_g, "ground_s": round(t_g, 3), "translate_lifted_s": round(tr_l, 3),
                "translate_ground_s": round(tr_g, 3), "lifted_bytes": len(lifted.problem) + len(lifted.domain),
                "ground_bytes": len(gd) + len(gp),
            })
            print(rows[-1], flush=True)
        lines.append(
            f"| {n} | {solved_l}/{args.seeds} | {solved_g}/{args.seeds} | {same_l}, {same_g} | "
            f"{statistics.median(tr_ratio):.2f} | {statistics.median(pl_ratio):.2f} | "
            f"{statistics.median(tl):.1f} | {statistics.median(tg):.1f} | {statistics.median(ta):.3f} |"
        )
        with open(RESULTS / f"pddl_vs_optimal{args.tag}.csv", "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        head = (
            f"Lifted vs ground PDDL export; SymK (sym_bd) vs astar, Figure 5 setting, combine: sum, "
            f"seeds 0..{args.seeds - 1}, time limit {limit:g} s (a stopped run counts as the limit)\n\n"
        )
        (RESULTS / f"pddl_vs_optimal{args.tag}.md").write_text(head + "\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

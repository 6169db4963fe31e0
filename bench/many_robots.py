"""Many robots: ons, basic, lns and astar over m = 2..10 robots and n = 10..50 objects .

For every instance ``mocct-smt generate --objects N --robots M --seed S``
(Section 6.1 setting otherwise: C1 = 1, C2 = 3, L = 100 cm, one goal at the
centre, F1), each engine runs in a child process of its own (one after the
other, so that runs of one instance compare), with ``--time-limit``. The
child reports the solve's wall time, its cost and lower bound, and the
process's peak resident memory (``resource.getrusage`` maxrss, which
includes the interpreter and imports, about 100 MB).

Per (m, n) the table gives the median time and peak memory of each engine,
how many runs returned a plan, the median cost over ons's (per instance),
and the median gap of each engine's cost to the best lower bound known for
the instance (the largest of astar's and lns's bounds: astar's smallest open
f at its limit, or its optimum; lns's root heuristic): ``cost / bound - 1``.

astar is not run with m <= 3 and n > 12: its heuristic then adds a walk
bound (Held-Karp over the objects) whose root value alone does not return
within minutes at n = 20 (a child stopped at 75 s for a 5 s limit).

Operator decomposition: on instances with m <= 4 and n = 10 it also runs
``bench/decomposition.py``'s :func:`compare` (decomposed astar against the
joint-product ``decompose=False``, in one process, one after the other) and
reports the ratios of states generated and time where both finish.

Writes ``bench/results/many_robots.csv`` (one row per run),
``bench/results/many_robots.md`` (the table) and
``bench/results/many_robots.png``.

Usage::

    .venv/bin/python bench/many_robots.py [--robots 2 3 4 6 8 10] [--objects 10 20 50]
        [--seeds 10] [--time-limit 10] [--engines ons basic lns astar] [--no-decomposition]
    .venv/bin/python bench/many_robots.py --targets [--seeds 10] [--lns-limit 60]

``--targets`` measures only the many-robot targets (ons and basic on 50 objects
and 10 robots within 10 s, on 20 and 6 within 2 s, time and peak memory; lns
within ``--lns-limit`` against ons's first plan) and writes
``bench/results/many_robots_targets.md``.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import statistics
import subprocess
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
RESULTS = ROOT / "bench" / "results"
ENGINES = ("ons", "basic", "lns", "astar")

CHILD = r"""
import json, resource, sys, time
from mocct_smt import Instance, solve
from mocct_smt.engines import get_engine
from mocct_smt.generate import generate_instance
n, m, seed, engine, limit = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], float(sys.argv[5])
get_engine(engine)  # the engine's imports (scipy, z3) before the clock starts
inst = Instance.from_dict(generate_instance(n, m, seed))
t0 = time.perf_counter()
res = solve(inst, engine, time_limit=limit)
t = time.perf_counter() - t0
print(json.dumps({"status": res.status.value, "cost": res.cost, "lower_bound": res.lower_bound, "time_s": t,
                  "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
                  "start_cost": res.stats.get("start_cost"), "expanded": res.stats.get("expanded")}))
"""


def run_child(n: int, m: int, seed: int, engine: str, limit: float) -> dict[str, Any]:
    """One solve in a fresh interpreter: its result, time and peak memory."""
    try:
        proc = subprocess.run(
            [sys.executable, "-c", CHILD, str(n), str(m), str(seed), engine, str(limit)],
            capture_output=True,
            text=True,
            cwd=ROOT,
            timeout=limit * 3 + 60,
        )
    except subprocess.TimeoutExpired:
        return {"status": "error", "error": f"no answer within {limit * 3 + 60:g} s"}
    if proc.returncode != 0:
        return {"status": "error", "error": proc.stderr.strip().splitlines()[-1:]}
    out: dict[str, Any] = json.loads(proc.stdout.strip().splitlines()[-1])
    return out


def median(xs: list[Any]) -> float | None:
    vals = [float(x) for x in xs if x is not None and math.isfinite(x)]
    return statistics.median(vals) if vals else None


def fmt(x: float | None, spec: str = ".2f") -> str:
    return "–" if x is None else format(x, spec)


def summarise(rows: list[dict[str, Any]], engines: list[str]) -> list[dict[str, Any]]:
    """Per (m, n, engine): medians of time, memory, cost / ons, gap to the best bound."""
    by_inst: dict[tuple[int, int, int], dict[str, dict[str, Any]]] = {}
    for r in rows:
        by_inst.setdefault((r["robots"], r["objects"], r["seed"]), {})[r["engine"]] = r
    out = []
    for m, n in sorted({(k[0], k[1]) for k in by_inst}):
        insts = [v for k, v in by_inst.items() if k[:2] == (m, n)]
        for e in engines:
            runs = [v[e] for v in insts if e in v and v[e].get("status") != "not run"]
            ratios, gaps = [], []
            for v in insts:
                if e not in v or v[e].get("cost") is None:
                    continue
                ons = v.get("ons", {}).get("cost")
                if ons:
                    ratios.append(v[e]["cost"] / ons)
                bounds = [float(x["lower_bound"]) for x in v.values() if x.get("lower_bound") is not None]
                if bounds and max(bounds) > 0:
                    gaps.append(v[e]["cost"] / max(bounds) - 1)
            out.append(
                {
                    "robots": m,
                    "objects": n,
                    "engine": e,
                    "runs": len(runs),
                    "plans": sum(1 for r in runs if r.get("cost") is not None),
                    "optimal": sum(1 for r in runs if r.get("status") == "optimal"),
                    "time_s": median([r.get("time_s") for r in runs]),
                    "peak_mb": median([r.get("peak_mb") for r in runs]),
                    "max_peak_mb": max((r.get("peak_mb") or 0 for r in runs), default=None),
                    "cost_over_ons": median(ratios),
                    "gap": median(gaps),
                }
            )
    return out


def table(summary: list[dict[str, Any]], limit: float, command: str) -> str:
    lines = [
        "# Many robots",
        "",
        f"Command: `{command}`",
        "",
        f"Per-run time limit {limit:g} s; each run in its own process (one at a time). "
        "time and peak memory are medians over the seeds (peak: the process's maxrss, "
        "interpreter and imports included); cost / ons is the per-instance median; gap = "
        "cost / best lower bound - 1 (best of astar's and lns's bounds), median.",
        "",
        "| m | n | engine | plans/runs | optimal | time s | peak MB (max) | cost / ons | gap |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for s in summary:
        lines.append(
            f"| {s['robots']} | {s['objects']} | {s['engine']} | {s['plans']}/{s['runs']} | {s['optimal']} | "
            f"{fmt(s['time_s'])} | {fmt(s['peak_mb'], '.0f')} ({fmt(s['max_peak_mb'], '.0f')}) | "
            f"{fmt(s['cost_over_ons'], '.3f')} | {fmt(s['gap'], '.2f')} |"
        )
    return "\n".join(lines) + "\n"


def decomposition_table(rows: list[dict[str, Any]]) -> str:
    if not rows:
        return ""
    lines = [
        "",
        "## Operator decomposition against the joint-product expansion (astar, one process)",
        "",
        "| m | n | seed | decomposed | joint | generated joint/od | time joint/od |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['robots']} | {r['objects']} | {r['seed']} | {r['od_status']} {r['od_time_s']:.2f} s | "
            f"{r['joint_status']} {r['joint_time_s']:.2f} s | {fmt(r.get('generated_ratio'), '.1f')} | "
            f"{fmt(r.get('time_ratio'), '.1f')} |"
        )
    both = [r for r in rows if r.get("both_finished")]
    if both:
        lines.append("")
        lines.append(
            f"Both finished on {len(both)} of {len(rows)}: median generated ratio "
            f"{statistics.median(r['generated_ratio'] for r in both):.1f}x, median time ratio "
            f"{statistics.median(r['time_ratio'] for r in both):.1f}x."
        )
    else:
        lines.append("")
        lines.append(f"Both finished on none of {len(rows)} instances within the limit.")
    return "\n".join(lines) + "\n"


def plot(summary: list[dict[str, Any]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ns = sorted({s["objects"] for s in summary})
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    for e, marker in zip(ENGINES, "osd^", strict=True):
        for n, ls in zip(ns, ("-", "--", ":"), strict=False):
            pts = [s for s in summary if s["engine"] == e and s["objects"] == n]
            if not pts:
                continue
            ms = [s["robots"] for s in pts]
            axes[0].plot(ms, [s["time_s"] or math.nan for s in pts], marker=marker, ls=ls, label=f"{e} n={n}")
            axes[1].plot(ms, [s["peak_mb"] or math.nan for s in pts], marker=marker, ls=ls)
            axes[2].plot(ms, [s["cost_over_ons"] or math.nan for s in pts], marker=marker, ls=ls)
    axes[0].set_ylabel("median time (s)")
    axes[0].set_yscale("log")
    axes[1].set_ylabel("median peak memory (MB)")
    axes[2].set_ylabel("median cost / ons")
    for ax in axes:
        ax.set_xlabel("robots m")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def targets(seeds: int, lns_limit: float | None) -> str:
    """The many-robot targets: ons/basic on 50x10 (10 s) and 20x6 (2 s); lns on 50x10 against ons's first plan."""
    lines = ["# Many robots: the targets", ""]
    for n, m, limit in ((50, 10, 10.0), (20, 6, 2.0)):
        lines += [
            f"## {n} objects, {m} robots, --time-limit {limit:g} (seeds 0-{seeds - 1})",
            "",
            "| engine | valid plans | median time s | max time s | median peak MB | max peak MB |",
            "|---|---|---|---|---|---|",
        ]
        for e in ("ons", "basic"):
            rs = [run_child(n, m, seed, e, limit) for seed in range(seeds)]
            ok = [r for r in rs if r.get("cost") is not None]
            times = [r["time_s"] for r in rs if "time_s" in r]
            peaks = [r["peak_mb"] for r in rs if "peak_mb" in r]
            lines.append(
                f"| {e} | {len(ok)}/{len(rs)} | {fmt(median(times))} | {fmt(max(times, default=None))} | "
                f"{fmt(median(peaks), '.0f')} | {fmt(max(peaks, default=None), '.0f')} |"
            )
            print(lines[-1], flush=True)
        lines.append("")
    if lns_limit is not None:
        lines += [
            f"## lns, 50 objects, 10 robots, --time-limit {lns_limit:g}",
            "",
            "| seed | ons's first plan | lns | improvement | lower bound | peak MB |",
            "|---|---|---|---|---|---|",
        ]
        gains = []
        for seed in range(seeds):
            r = run_child(50, 10, seed, "lns", lns_limit)
            if r.get("cost") is None or not r.get("start_cost"):
                lines.append(f"| {seed} | – | {r.get('status')} | – | – | – |")
                continue
            gain = 1 - r["cost"] / r["start_cost"]
            gains.append(gain)
            lines.append(
                f"| {seed} | {r['start_cost']:.1f} | {r['cost']:.1f} | {100 * gain:.1f}% | "
                f"{fmt(r.get('lower_bound'), '.1f')} | {r['peak_mb']:.0f} |"
            )
            print(lines[-1], flush=True)
        if gains:
            lines += ["", f"Median improvement over ons's first plan: {100 * statistics.median(gains):.1f}%."]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", type=int, nargs="+", default=[2, 3, 4, 6, 8, 10])
    ap.add_argument("--objects", type=int, nargs="+", default=[10, 20, 50])
    ap.add_argument("--seeds", type=int, default=10, help="seeds 0..S-1")
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--engines", nargs="+", default=list(ENGINES), choices=ENGINES)
    ap.add_argument("--no-decomposition", action="store_true")
    ap.add_argument(
        "--targets", action="store_true", help="only the many-robot targets (writes many_robots_targets.md)"
    )
    ap.add_argument("--lns-limit", type=float, default=60.0, help="lns's limit in --targets (0: skip lns)")
    args = ap.parse_args(argv)
    if args.targets:
        RESULTS.mkdir(exist_ok=True)
        text = targets(args.seeds, args.lns_limit or None)
        (RESULTS / "many_robots_targets.md").write_text(text)
        print(text)
        return 0
    command = "python bench/many_robots.py " + " ".join(sys.argv[1:] if argv is None else argv)
    rows: list[dict[str, Any]] = []
    for m in args.robots:
        for n in args.objects:
            for seed in range(args.seeds):
                for e in args.engines:
                    if e == "astar" and m <= 3 and n > 12:
                        # astar's walk bound (m <= 3) is a Held-Karp walk over the
                        # objects: its root value alone does not return at n = 20
                        rows.append({"robots": m, "objects": n, "seed": seed, "engine": e, "status": "not run"})
                        continue
                    r = run_child(n, m, seed, e, args.time_limit)
                    r.update(robots=m, objects=n, seed=seed, engine=e)
                    rows.append(r)
                    print(
                        f"m={m} n={n} s={seed} {e}: {r.get('status')} cost {fmt(r.get('cost'), '.1f')} "
                        f"{fmt(r.get('time_s'))} s {fmt(r.get('peak_mb'), '.0f')} MB",
                        flush=True,
                    )
    RESULTS.mkdir(exist_ok=True)
    keys = ["robots", "objects", "seed", "engine", "status", "cost", "lower_bound", "time_s", "peak_mb", "start_cost", "expanded"]
    with (RESULTS / "many_robots.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    summary = summarise(rows, args.engines)
    text = table(summary, args.time_limit, command)
    if not args.no_decomposition:
        from bench.decomposition import compare
        from mocct_smt import Instance
        from mocct_smt.generate import generate_instance

        drows = []
        for m in [x for x in args.robots if x <= 4]:
            for seed in range(args.seeds):
                inst = Instance.from_dict(generate_instance(10, m, seed))
                row = compare(inst, args.time_limit)
                row["seed"] = seed
                drows.append(row)
                print(f"decomposition m={m} s={seed}: od {row['od_status']} joint {row['joint_status']}", flush=True)
        text += decomposition_table(drows)
    (RESULTS / "many_robots.md").write_text(text)
    plot(summary, RESULTS / "many_robots.png")
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Reproduce the experiments of the paper's Section 6: Figure 5, Figure 11 and Section 6.3.

Every independent run (one engine on one instance) is a *job*. Jobs run in
parallel on the shared executor of ``mocct-smt batch`` (mocct_smt.batch: a
local Dask cluster of ``--workers`` processes, or ``--scheduler ADDRESS``),
each in its own child process; each finished job is written at once, atomically,
to ``bench/results/runs/<job>.json``, and a job whose file exists is not run
again, so an interrupted bench resumes where it stopped. When the runs are
done, the raw results go to ``bench/results/paper_runs.csv``, the tables to
``bench/results/paper.md`` and the figures to ``bench/results/*.png``.

Usage (see bench/README.md)::

    .venv/bin/python bench/paper.py                 # resume, default sizes
    .venv/bin/python bench/paper.py --fresh         # forget earlier runs
    .venv/bin/python bench/paper.py --workers 2 --time-limit 60 --seeds 3 --sizes 4 5 6 7
    .venv/bin/python bench/paper.py --report-only   # tables and figures from stored runs
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import platform
import shutil
import statistics
import sys
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from mocct_smt.batch import Run, RunResult, execute  # noqa: E402
from mocct_smt.engines import engine_names  # noqa: E402
from mocct_smt.io import write_atomic  # noqa: E402

RESULTS = ROOT / "bench" / "results"
PAPER_DIR = ROOT / "domains" / "paper"

#: What the paper reports (ONS in Matlab, Sections 6.2.4 and 6.3).
PAPER_FIG11 = {
    "single-only": {"steps": 4, "time_s": 349.0, "states": 4404, "execution_s": 285},
    "pair-only": {"steps": 3, "time_s": 123.0, "states": 1684, "execution_s": 225},
    "both": {"steps": 2, "time_s": 24.0, "states": 691, "execution_s": 223},
}
PAPER_SEC63 = {
    "fig1": {
        "label": "S1 (Fig. 12a)",
        "steps": 2,
        "time_s": 26.4,
        "states": 517,
        "plan": "r1: o1→G1, r2: o4→G1 | r1+r2: {o2,o3}→G1",
    },
    "s2": {
        "label": "S2 (Fig. 12b)",
        "steps": 2,
        "time_s": 12.5,
        "states": 223,
        "plan": "r1+r2: {o1,o5}→G1 | r1+r2: {o2,o3}→G1",
    },
    "f3": {
        "label": "F3 (Fig. 13)",
        "steps": 2,
        "time_s": 1353.0,
        "states": 4469,
        "plan": "solo: o2→G1, solo: o5→G1, pair: {o3,o9}→G3 | pair: o6→G2, pair: o7→G3",
    },
}
FIG11_MODES = ("single-only", "pair-only", "both")
SEC63 = ("fig1", "s2", "f3")
ENGINE_ORDER = ("exact", "astar", "smt", "basic", "ons")


@dataclass(frozen=True)
class Job:
    """One run: an engine on one instance, with a time limit."""

    id: str
    bench: str
    engine: str
    instance: str  # a file path, or "gen:n:seed" for a Section 6.1 instance
    time_limit: float
    params: dict[str, Any]


# ---------------------------------------------------------------------- running one job


def _instance_text(spec: str) -> tuple[str, str]:
    """The instance's text and its name for messages."""
    from mocct_smt.generate import generate_instance

    if spec.startswith("gen:"):
        _, n, seed = spec.split(":")
        # Section 6.1: 2 robots at the goal, C1 = 1, C2 = 3, L = 100, 3 m x 3 m, goal F1
        return json.dumps(generate_instance(int(n), 2, int(seed))), spec
    return (ROOT / spec).read_text(encoding="utf-8"), spec


def job_run(job: Job) -> Run:
    """The job as a run of the shared executor (mocct_smt.batch).

    A safety net for an engine that overruns its own time limit: the run is
    killed 25% (at least 15 s) after its limit and recorded as a timeout,
    instead of stalling the whole bench. Longest first, so that the cluster
    is not left waiting on one long run at the end.
    """
    text, source = _instance_text(job.instance)
    return Run(key=job.id, engine=job.engine, source=source, text=text, time_limit=job.time_limit,
               kill_after=job.time_limit + max(15.0, 0.25 * job.time_limit), priority=int(job.time_limit))


def job_record(job: Job, res: RunResult) -> dict[str, Any]:
    """The stored record of a finished job."""
    rec: dict[str, Any] = {
        "id": job.id,
        "bench": job.bench,
        "engine": job.engine,
        "instance": job.instance,
        "time_limit": job.time_limit,
        **job.params,
    }
    if res.n_objects is not None:
        rec.update(n_objects=res.n_objects, n_robots=res.n_robots, horizon=res.horizon)
    if res.reason == "unavailable":
        rec.update(status="unavailable", error=res.message, time_s=res.time_s or 0.0)
    elif res.reason == "killed-time":
        rec.update(status="timeout", error="overran its time limit by 25% (at least 15 s) and was stopped",
                   time_s=res.time_s)
    elif res.status in ("error", "invalid") or res.reason:
        # a crashing engine (or an invalid plan) is a result too; the bench goes on
        rec.update(status="error", error=res.message, time_s=res.time_s)
    else:
        stats = res.stats
        steps = res.plan["steps"] if res.plan is not None else None
        rec.update(
            status=res.status,
            cost=res.cost,
            lower_bound=res.lower_bound,
            steps=len(steps) if steps is not None else None,
            time_s=res.time_s,
            expanded=stats.get("expanded"),
            stored=stats.get("stored", stats.get("generated")),
            plan=steps,
        )
    return rec


# ---------------------------------------------------------------------- the job list


def make_jobs(args: argparse.Namespace) -> list[Job]:
    """Every run of the three benchmarks, for the engines that are registered."""
    registered = engine_names()
    wanted = args.engines or registered
    engines = [e for e in registered if e in wanted]
    skipped = [e for e in wanted if e not in registered]
    if skipped:
        print(f"paper.py: not registered, skipped: {', '.join(skipped)}", file=sys.stderr)
    # The PDDL planners (pddl:*) optimise the sequential, sum-combine model and
    # need long groundings; by default they run only on the Section 6.3
    # scenarios (--pddl-benches), to keep the whole bench within minutes.
    def for_bench(bench: str) -> list[str]:
        return [e for e in engines if ":" not in e or bench in args.pddl_benches]

    fig5_engines = for_bench("fig5")
    jobs: list[Job] = []
    if "fig5" in args.benches:
        for n in args.sizes:
            for seed in range(args.seeds):
                for e in fig5_engines:
                    jobs.append(Job(f"fig5-n{n}-s{seed}-{e.replace(':', '_')}", "fig5", e, f"gen:{n}:{seed}",
                                    args.time_limit, {"n": n, "seed": seed}))
    if "fig11" in args.benches:
        for mode in FIG11_MODES:
            path = PAPER_DIR / f"physical-{mode}.yaml"
            if not path.exists():
                print(f"paper.py: {path.relative_to(ROOT)} missing, Figure 11 {mode} skipped", file=sys.stderr)
                continue
            for e in for_bench("fig11"):
                jobs.append(Job(f"fig11-{mode}-{e.replace(':', '_')}", "fig11", e, str(path.relative_to(ROOT)),
                                args.fig11_time_limit, {"mode": mode}))
    if "sec63" in args.benches:
        for name in SEC63:
            path = PAPER_DIR / f"{name}.yaml"
            if not path.exists():
                continue
            for e in for_bench("sec63"):
                limit = args.f3_time_limit if name == "f3" and e in args.f3_long_engines else args.time_limit
                jobs.append(Job(f"sec63-{name}-{e.replace(':', '_')}", "sec63", e, str(path.relative_to(ROOT)),
                                limit, {"scenario": name}))
    return jobs


def run_jobs(jobs: Sequence[Job], runs_dir: Path, workers: int, scheduler: str | None = None) -> None:
    """Run the jobs without a stored result on the shared executor, writing each as it completes.

    ``workers`` processes of a local Dask cluster, or the cluster of ``scheduler``.
    """
    todo = [j for j in jobs if not (runs_dir / f"{j.id}.json").exists()]
    done0 = len(jobs) - len(todo)
    where = scheduler or f"{workers} worker(s)"
    print(f"paper.py: {len(jobs)} runs, {done0} already stored, {len(todo)} to run on {where}",
          file=sys.stderr)
    if not todo:
        return
    t0 = time.perf_counter()
    finished = 0
    by_id = {j.id: j for j in todo}

    def store(run: Run, res: RunResult) -> None:
        nonlocal finished
        job = by_id[run.key]
        rec = job_record(job, res)
        write_atomic(runs_dir / f"{job.id}.json", json.dumps(rec, indent=1) + "\n")
        finished += 1
        cost = rec.get("cost")
        cost_s = f" cost {cost:.1f}" if isinstance(cost, int | float) else ""
        el = time.perf_counter() - t0
        print(f"[{done0 + finished}/{len(jobs)}] {job.id}: {rec.get('status')}{cost_s} "
              f"in {rec.get('time_s') or 0:.1f}s (elapsed {el:.0f}s)", file=sys.stderr, flush=True)

    try:
        execute([job_run(j) for j in todo], store, scheduler=scheduler, workers=workers, label="paper.py",
                progress=False)
    except KeyboardInterrupt:
        print(f"\npaper.py: interrupted; {done0 + finished} finished runs are kept in {runs_dir}; "
              "run again to resume", file=sys.stderr)
        raise SystemExit(130) from None


# ---------------------------------------------------------------------- reporting


def load_runs(jobs: Iterable[Job], runs_dir: Path) -> list[dict[str, Any]]:
    out = []
    for j in jobs:
        p = runs_dir / f"{j.id}.json"
        if p.exists():
            out.append(json.loads(p.read_text()))
    return out


CSV_FIELDS = ("id", "bench", "engine", "instance", "n", "seed", "mode", "scenario", "n_objects", "n_robots",
              "horizon", "time_limit", "status", "cost", "lower_bound", "steps", "time_s", "expanded", "stored",
              "error")


def write_csv(runs: Sequence[dict[str, Any]], path: Path) -> None:
    tmp = path.with_suffix(".csv.tmp")
    with tmp.open("w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=CSV_FIELDS, extrasaction="ignore")
        w.writeheader()
        for r in sorted(runs, key=lambda r: r["id"]):
            w.writerow({k: r.get(k) for k in CSV_FIELDS})
    os.replace(tmp, path)


def _ordered(engines: Iterable[str]) -> list[str]:
    es = set(engines)
    return [e for e in ENGINE_ORDER if e in es] + sorted(es - set(ENGINE_ORDER))


def _best_optimal(runs: Sequence[dict[str, Any]]) -> dict[str, float]:
    """The proven optimum of every instance that some engine solved to optimality."""
    best: dict[str, float] = {}
    for r in runs:
        if r.get("status") == "optimal" and r.get("cost") is not None:
            best[r["instance"]] = min(best.get(r["instance"], math.inf), r["cost"])
    return best


def _fmt(x: Any, nd: int = 1) -> str:
    if x is None:
        return "–"
    if isinstance(x, float):
        return f"{x:.{nd}f}"
    return str(x)


def _plan_text(plan: Any) -> str:
    if not plan:
        return "–"
    steps = []
    for step in plan:
        units = []
        for op in step:
            src = op["from"][0] if len(op["from"]) == 1 else "{" + ",".join(op["from"]) + "}"
            units.append(f"{'+'.join(op['robots'])}: {src}→{op['to']}")
        steps.append(", ".join(units))
    return " \\| ".join(steps)


def machine() -> dict[str, Any]:
    cpu = platform.processor() or "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(),
            "system": f"{platform.system()} {platform.release()}", "date": time.strftime("%Y-%m-%d %H:%M UTC",
                                                                                          time.gmtime())}


def fig5_figure(runs: Sequence[dict[str, Any]], path: Path) -> None:
    rows = [r for r in runs if r["bench"] == "fig5" and r.get("status") not in ("unavailable",)]
    if not rows:
        return
    engines = _ordered(r["engine"] for r in rows)
    sizes = sorted({r["n"] for r in rows})
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6), dpi=100)
    panels = (
        ("expanded", "states expanded (log)", True),
        ("time_s", "wall time, s (log)", True),
        ("gap", "cost over the best plan found, %", False),
    )
    # the best plan any engine found on each instance: costs of different
    # random instances differ more than engines do, so panel (c) compares to it
    best_found: dict[str, float] = {}
    for r in rows:
        if isinstance(r.get("cost"), int | float):
            best_found[r["instance"]] = min(best_found.get(r["instance"], math.inf), r["cost"])

    def value(r: dict[str, Any], key: str) -> float | None:
        if key == "gap":
            c, b = r.get("cost"), best_found.get(r["instance"])
            return None if not isinstance(c, int | float) or not b else 100.0 * (c - b) / b
        v = r.get(key)
        return float(v) if isinstance(v, int | float) else None

    markers = "osD^vP*X"
    colours = {e: plt.get_cmap("tab10")(i % 10) for i, e in enumerate(engines)}
    for k, (key, label, log) in enumerate(panels):
        ax = axes[k]
        for i, e in enumerate(engines):
            xs, med, lo, hi = [], [], [], []
            for n in sizes:
                vals = [v for r in rows if r["engine"] == e and r["n"] == n
                        and (v := value(r, key)) is not None]
                if not vals:
                    continue
                xs.append(n + (i - (len(engines) - 1) / 2) * 0.06)
                med.append(statistics.median(vals))
                lo.append(min(vals))
                hi.append(max(vals))
            if xs:
                ax.errorbar(xs, med, yerr=[[m - a for m, a in zip(med, lo, strict=True)],
                                           [b - m for m, b in zip(med, hi, strict=True)]],
                            marker=markers[i % len(markers)], capsize=3, label=e, linewidth=1.5,
                            color=colours[e])
        if log:
            ax.set_yscale("log")
        ax.set_xlabel("number of objects n")
        ax.set_ylabel(label)
        ax.set_xticks(sizes)
        ax.grid(True, alpha=0.35)
    limit = max(r["time_limit"] for r in rows)
    axes[1].axhline(limit, color="0.5", linestyle=":", linewidth=1)
    axes[1].annotate("time limit", (sizes[0], limit), xytext=(2, 3), textcoords="offset points", fontsize=8,
                     color="0.4")
    axes[0].set_title("(a) states expanded (at a time limit: so far)", fontsize=11)
    axes[1].set_title("(b) running time")
    axes[2].set_title("(c) solution cost (runs with a plan)", fontsize=11)
    axes[2].legend(fontsize=9)
    seeds = len({r["seed"] for r in rows})
    fig.suptitle(f"Figure 5 setting (Section 6.1): m = 2, C1 = 1, C2 = 3, L = 100 cm, 3 m x 3 m, F1; "
                 f"{seeds} random instances per n; median, bars = min-max", fontsize=11)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def fig11_figure(runs: Sequence[dict[str, Any]], path: Path) -> None:
    rows = [r for r in runs if r["bench"] == "fig11" and r.get("cost") is not None]
    if not rows:
        return
    engines = _ordered(r["engine"] for r in rows)
    fig, ax = plt.subplots(figsize=(9, 4.8), dpi=100)
    width = 0.8 / max(len(engines), 1)
    for i, e in enumerate(engines):
        xs, hs, labels = [], [], []
        for k, mode in enumerate(FIG11_MODES):
            r = next((r for r in rows if r["engine"] == e and r["mode"] == mode), None)
            if r is None:
                continue
            xs.append(k + (i - (len(engines) - 1) / 2) * width)
            hs.append(r["cost"])
            labels.append(f"{r['steps']}{'*' if r['status'] == 'optimal' else ''}")
        bars = ax.bar(xs, hs, width=width * 0.92, label=e)
        for b, lab in zip(bars, labels, strict=True):
            ax.annotate(lab, (b.get_x() + b.get_width() / 2, b.get_height()), ha="center", va="bottom",
                        fontsize=7.5, xytext=(0, 2), textcoords="offset points")
    ax.set_xticks(range(len(FIG11_MODES)))
    ax.set_xticklabels([f"{m}\n(paper: T = {PAPER_FIG11[m]['steps']}, executed in {PAPER_FIG11[m]['execution_s']} s)"
                        for m in FIG11_MODES])
    ax.set_ylabel("predicted plan cost (cm, max combine)")
    ax.set_title("Figure 11: predicted cost of the three planning settings (label: steps; * = proven optimal)")
    ax.legend(fontsize=8, ncol=3)
    ax.grid(True, axis="y", alpha=0.35)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def scenario_figures(runs: Sequence[dict[str, Any]], out_dir: Path) -> list[str]:
    """The best plan found for each Section 6.3 scenario, one panel per step."""
    from mocct_smt.loader import load_instance
    from mocct_smt.plan import plan_from_json
    from mocct_smt.plot import plot_file

    written = []
    for name in SEC63:
        cands = [r for r in runs if r["bench"] == "sec63" and r.get("scenario") == name and r.get("plan")]
        if not cands:
            continue
        rank = {e: i for i, e in enumerate(ENGINE_ORDER)}
        cands.sort(key=lambda r: (r["status"] != "optimal", r["cost"], rank.get(r["engine"], 99), r["engine"]))
        best = cands[0]
        plan_path = out_dir / f"sec63_{name}_plan.json"
        # named as the instance names itself, so that verify has nothing to warn about
        inst = load_instance(ROOT / best["instance"])
        doc = {"instance": inst.name, "engine": best["engine"], "status": best["status"], "cost": best["cost"],
               "steps": best["plan"]}
        plan_from_json(doc)
        write_atomic(plan_path, json.dumps(doc, indent=1) + "\n")
        png = out_dir / f"sec63_{name}.png"
        plot_file(ROOT / best["instance"], plan_path, png)
        written.append(png.name)
    return written


def write_markdown(runs: Sequence[dict[str, Any]], path: Path, info: dict[str, Any], figures: list[str]) -> None:
    best = _best_optimal(runs)
    lines = ["# Paper experiments (Section 6): latest results", "",
             f"Machine: {info['cpu']}, {info['cores']} cores, {info['system']}, Python {info['python']}; "
             f"run {info['date']}. Regenerate with `make bench` (see bench/README.md).", ""]
    # Figure 5
    f5 = [r for r in runs if r["bench"] == "fig5"]
    if f5:
        engines = _ordered(r["engine"] for r in f5)
        lines += ["## Figure 5: random instances of Section 6.1", "",
                  "Per n and engine: runs proven optimal / runs with a plan / runs; median wall time (s); "
                  "median states expanded; mean gap of the plan cost over the best proven optimum of the same "
                  "instance (only instances with one).", "",
                  "| n | engine | optimal/plan/runs | median time (s) | median states | mean gap (%) |",
                  "|---|---|---|---|---|---|"]
        for n in sorted({r["n"] for r in f5}):
            for e in engines:
                rs = [r for r in f5 if r["n"] == n and r["engine"] == e]
                if not rs:
                    continue
                if all(r["status"] == "unavailable" for r in rs):
                    lines.append(f"| {n} | {e} | unavailable | – | – | – |")
                    continue
                opt = sum(r["status"] == "optimal" for r in rs)
                plan = sum(r["status"] in ("optimal", "feasible") for r in rs)
                times = [r["time_s"] for r in rs if isinstance(r.get("time_s"), int | float)]
                states = [r["expanded"] for r in rs if isinstance(r.get("expanded"), int | float)]
                gaps = [100 * (r["cost"] - best[r["instance"]]) / best[r["instance"]] for r in rs
                        if r.get("cost") is not None and r["instance"] in best and best[r["instance"]] > 0]
                lines.append(f"| {n} | {e} | {opt}/{plan}/{len(rs)} | {_fmt(statistics.median(times) if times else None, 2)} "
                             f"| {_fmt(int(statistics.median(states)) if states else None)} "
                             f"| {_fmt(statistics.mean(gaps) if gaps else None, 2)} |")
        lines += ["", "![Figure 5](fig5.png)", ""]
    f11 = [r for r in runs if r["bench"] == "fig11"]
    if f11:
        lines += ["## Figure 11: the physical experiment in three settings", "",
                  "| setting | engine | status | cost | steps | time (s) | states | paper (ONS, Matlab) |",
                  "|---|---|---|---|---|---|---|---|"]
        for mode in FIG11_MODES:
            p = PAPER_FIG11[mode]
            for e in _ordered(r["engine"] for r in f11):
                r = next((r for r in f11 if r["mode"] == mode and r["engine"] == e), None)
                if r is None:
                    continue
                lines.append(f"| {mode} | {e} | {r['status']} | {_fmt(r.get('cost'))} | {_fmt(r.get('steps'))} "
                             f"| {_fmt(r.get('time_s'), 2)} | {_fmt(r.get('expanded'))} "
                             f"| T = {p['steps']}, {p['time_s']:g} s, {p['states']} states |")
        lines += ["", "![Figure 11](fig11.png)", ""]
    s63 = [r for r in runs if r["bench"] == "sec63"]
    if s63:
        lines += ["## Section 6.3: S1, S2 and F3", "",
                  "| scenario | engine | status | cost | steps | time (s) | states | plan |",
                  "|---|---|---|---|---|---|---|---|"]
        for name in SEC63:
            p = PAPER_SEC63[name]
            lines.append(f"| {p['label']} | **paper** (ONS) | – | – | {p['steps']} | {p['time_s']:g} | "
                         f"{p['states']} | {p['plan'].replace('|', chr(92) + '|')} |")
            for e in _ordered(r["engine"] for r in s63):
                r = next((r for r in s63 if r["scenario"] == name and r["engine"] == e), None)
                if r is None:
                    continue
                status = r["status"] + (f" (lb {r['lower_bound']:.1f})" if r["status"] == "feasible"
                                        and r.get("lower_bound") is not None else "")
                lines.append(f"| {p['label']} | {e} | {status} | {_fmt(r.get('cost'))} | {_fmt(r.get('steps'))} "
                             f"| {_fmt(r.get('time_s'), 2)} | {_fmt(r.get('expanded'))} | {_plan_text(r.get('plan'))} |")
        lines.append("")
        for fig in figures:
            lines += [f"![{fig}]({fig})", ""]
    errs = [r for r in runs if r.get("status") in ("error", "timeout")]
    if errs:
        lines += ["## Runs that failed", "", "| run | status | error |", "|---|---|---|"]
        lines += [f"| {r['id']} | {r['status']} | {str(r.get('error', '')).replace('|', '/')[:160]} |" for r in errs]
        lines.append("")
    write_atomic(path, "\n".join(lines))


def report(jobs: Sequence[Job], out: Path) -> None:
    runs = load_runs(jobs, out / "runs")
    info = machine()
    write_atomic(out / "machine.json", json.dumps(info, indent=1) + "\n")
    write_csv(runs, out / "paper_runs.csv")
    fig5_figure(runs, out / "fig5.png")
    fig11_figure(runs, out / "fig11.png")
    figs = scenario_figures(runs, out)
    write_markdown(runs, out / "paper.md", info, figs)
    print(f"paper.py: wrote {out / 'paper_runs.csv'}, {out / 'paper.md'} and figures ({len(runs)} runs)",
          file=sys.stderr)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--benches", nargs="+", choices=["fig5", "fig11", "sec63"], default=["fig5", "fig11", "sec63"])
    p.add_argument("--engines", nargs="+", help="engines to run (default: every registered engine)")
    p.add_argument("--pddl-benches", nargs="*", choices=["fig5", "fig11", "sec63"], default=["sec63"],
                   help="benchmarks the pddl:* engines run in (default: sec63)")
    p.add_argument("--sizes", nargs="+", type=int, default=[4, 5, 6], help="n for Figure 5 (paper: 4..8)")
    p.add_argument("--seeds", type=int, default=3, help="random instances per n (paper: 10)")
    p.add_argument("--time-limit", type=float, default=20.0, help="seconds per run (default 20)")
    p.add_argument("--fig11-time-limit", type=float, default=60.0,
                   help="seconds per Figure 11 run (default 60: astar proves two of the settings in about that)")
    p.add_argument("--f3-time-limit", type=float, default=300.0,
                   help="seconds for the F3 runs of --f3-long-engines (default 300)")
    p.add_argument("--f3-long-engines", nargs="+", default=["smt"],
                   help="engines given --f3-time-limit on F3 (default: smt, the one that proves it in minutes)")
    p.add_argument("--workers", type=int, default=2, help="parallel runs on a local Dask cluster (default 2)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="run on this Dask cluster instead (tcp://HOST:PORT; see README, Sweeps)")
    p.add_argument("--out", type=Path, default=RESULTS)
    p.add_argument("--fresh", action="store_true", help="delete the stored runs first")
    p.add_argument("--report-only", action="store_true", help="only rebuild tables and figures")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    runs_dir = args.out / "runs"
    if args.fresh and runs_dir.exists():
        shutil.rmtree(runs_dir)
    runs_dir.mkdir(parents=True, exist_ok=True)
    jobs = make_jobs(args)
    if not args.report_only:
        run_jobs(jobs, runs_dir, max(1, args.workers), args.scheduler)
    report(jobs, args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

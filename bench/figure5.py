"""Figure 5 of the paper on its Section 6.1 setting, with proven optima to compare against.

n = 4..8 objects, m = 2 robots, C1 = 1, C2 = 3, L = 100 cm, a 3 m x 3 m arena,
one goal at the centre, goal F1, 10 seeds per n (``mocct-smt generate``).
Every engine runs on every instance, each run in its own process through the
executor of ``mocct-smt batch`` (:func:`mocct_smt.batch.execute`): one run at
a time by default (``--workers``, or ``--scheduler ADDRESS`` for a Dask
cluster), with a per-run time limit (``--time-limit``, overridden per engine
and n by ``--engine-limit ENGINE N SECONDS``).

Resumable: each finished run is appended at once (one whole line, then
``fsync``) to ``bench/results/NAME.csv``; a rerun of the same command skips
every (n, seed, engine) whose row is there with the same instance (hash of
its text) and the same time limit, and redoes the rows that ended in
``error`` (a crash, a lost worker). ``--fresh`` starts the file over.

The proven optimum of an instance is the cost of any run with status
``optimal`` (exact, astar, smt, auto, or lns when its bound closes). Two
proofs that disagree (1e-6 relative), a plan cheaper than the optimum, a
lower bound above it, or a plan that failed validation prove a bug: the
script prints each such instance and exits 1 without writing the table or
the figure.

Writes ``bench/results/NAME.csv`` (one row per run), ``NAME.md`` (medians per
n and engine, seeds proven, and what the paper's text says beside them) and
``NAME.png`` (three panels like Figure 5: states expanded, time, cost
relative to the proven optimum; one marker per run, hollow where the run was
stopped by a limit, and a line through the medians).

Usage::

    .venv/bin/python bench/figure5.py [--sizes 4 5 6 7 8] [--seeds 10] [--time-limit 4]
        [--engines exact basic ons astar smt auto] [--name figure5] [--workers 1]
        [--engine-limit exact 6 30 ...] [--fresh] [--replot]
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import io
import json
import math
import statistics
import sys
import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from mocct_smt import Status
from mocct_smt.api import FINISHED
from mocct_smt.batch import ResultsFile, Run, RunResult, execute, kill_deadline
from mocct_smt.engines import NEVER_PROVE, get_engine
from mocct_smt.errors import MocctError, UsageError
from mocct_smt.generate import generate_instance
from mocct_smt.io import write_atomic

#: The engines of ``make bench`` (bench/run_all.py); the paper-scale sweep adds smt and auto.
ENGINES = ("exact", "basic", "ons", "astar")
#: Every engine of the full-scale Figure 5, in the order of the table.
ALL_ENGINES = ("exact", "basic", "ons", "astar", "smt", "auto")
RESULTS = Path(__file__).resolve().parent / "results"

#: Relative tolerance of the agreement checks (costs are validator costs in cm).
REL_TOL = 1e-6

#: One row per run, in this order (the CSV's header).
COLUMNS: tuple[str, ...] = (
    "n", "seed", "engine", "instance_sha1", "status", "cost", "lower_bound", "expanded", "generated",
    "z3_conflicts", "time_s", "peak_memory_mb", "stopped", "time_limit_s", "proved_by", "message", "finished",
)

#: Rows of these statuses are run again on a resume (the run did not give an engine's answer).
RETRY_STATUSES = ("error",)

Limits = dict[tuple[str, int], float]
Key = tuple[int, int, str]


def limit_of(limits: Limits, default: float, engine: str, n: int) -> float:
    """The per-run time limit of ``engine`` at ``n`` objects."""
    return limits.get((engine, n), default)


def instance_text(n: int, seed: int) -> str:
    """The Section 6.1 instance of ``n`` objects and ``seed``, as the text every run gets."""
    return json.dumps(generate_instance(n, 2, seed))


def text_sha1(text: str) -> str:
    """A short hash of an instance's text: a resumed row must be of the same instance."""
    return hashlib.sha1(text.encode("utf-8")).hexdigest()[:12]


def proves(engine: str) -> bool:
    """Whether ``engine`` can prove an optimum (so that a run without a proof was stopped)."""
    return engine not in NEVER_PROVE


def stopped_reason(engine: str, res: RunResult) -> str:
    """Why the run stopped short, or ``""`` for a run that finished.

    A run stopped by a limit (time, memory, a kill) says so in
    ``stats["stopped"]`` (``finished``: the engine ran to its own end); a
    proving engine that returns without a proof (``feasible`` or
    ``unknown``) was stopped too, whatever its stats say.
    """
    reason = res.stats.get("stopped")
    if reason and reason != FINISHED:
        return str(reason)
    if proves(engine) and res.status in (Status.FEASIBLE.value, Status.UNKNOWN.value):
        return "no proof within the limit"
    return ""


def _num(x: Any, nd: int = 9) -> Any:
    return round(x, nd) if isinstance(x, float) and math.isfinite(x) else x


def row_of(n: int, seed: int, engine: str, sha: str, time_limit: float, res: RunResult) -> dict[str, Any]:
    """The CSV row of one run.

    ``expanded`` / ``generated`` are the search engines' node counts (for
    ``auto``, those of the engine that answered, when it was a search);
    ``smt`` has no states, so they stay blank and ``z3_conflicts`` says how
    hard z3 worked instead.
    """
    st = res.stats
    return {
        "n": n,
        "seed": seed,
        "engine": engine,
        "instance_sha1": sha,
        "status": res.status,
        "cost": _num(res.cost),
        "lower_bound": _num(res.lower_bound),
        "expanded": st.get("expanded"),
        "generated": st.get("generated"),
        "z3_conflicts": st.get("z3_conflicts"),
        "time_s": res.time_s,
        "peak_memory_mb": res.peak_memory_mb,
        "stopped": stopped_reason(engine, res),
        "time_limit_s": time_limit,
        "proved_by": st.get("proved_by") or "",
        "message": res.message,
        "finished": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }


def _opt_float(x: Any) -> float | None:
    if x is None or x == "":
        return None
    return float(x)


def _opt_int(x: Any) -> int | None:
    if x is None or x == "":
        return None
    return int(float(x))


def typed(row: Mapping[str, Any]) -> dict[str, Any]:
    """A row read back from the CSV, with the types :func:`row_of` gives.

    Rows of the first version of this script (2026-12-13) (no ``instance_sha1``,
    ``proved_by``, ...) read too, for ``--replot``.
    """
    out = {c: row.get(c, "") for c in COLUMNS}
    out["n"], out["seed"] = int(row["n"]), int(row["seed"])
    for c in ("cost", "lower_bound", "time_s", "peak_memory_mb", "time_limit_s"):
        out[c] = _opt_float(row.get(c))
    for c in ("expanded", "generated", "z3_conflicts"):
        out[c] = _opt_int(row.get(c))
    if out["engine"] == "smt" and out["expanded"] == 0 and "z3_conflicts" not in row:
        out["expanded"] = None  # the old script wrote 0 for "no states"
    return out


def read_rows(path: Path) -> list[dict[str, Any]]:
    """The runs of ``path`` (the last row of each (n, seed, engine) wins), typed."""
    with path.open(newline="") as fh:
        raw = list(csv.DictReader(fh))
    latest: dict[Key, dict[str, Any]] = {}
    for r in raw:
        t = typed(r)
        latest[(t["n"], t["seed"], t["engine"])] = t
    return ordered(latest.values())


def ordered(rows: Iterable[dict[str, Any]]) -> list[dict[str, Any]]:
    """Rows by n, seed, then the engines in the order of :data:`ALL_ENGINES` (others last)."""
    rank = {e: i for i, e in enumerate(ALL_ENGINES)}
    return sorted(rows, key=lambda r: (r["n"], r["seed"], rank.get(r["engine"], len(rank)), r["engine"]))


def csv_text(rows: Sequence[Mapping[str, Any]]) -> str:
    """The whole CSV (header and rows) as :class:`ResultsFile` writes it row by row."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(COLUMNS)
    for r in rows:
        w.writerow(["" if r.get(c) is None else " ".join(str(r[c]).splitlines()) for c in COLUMNS])
    return buf.getvalue()


def sweep(
    sizes: Sequence[int],
    seeds: int,
    time_limit: float,
    limits: Limits | None = None,
    *,
    engines: Sequence[str] = ENGINES,
    path: Path,
    workers: int = 1,
    scheduler: str | None = None,
    memory_limit: float | None = None,
    fresh: bool = False,
    dry_run: bool = False,
) -> list[dict[str, Any]]:
    """Run every engine on every instance not already in ``path``; every row of ``path`` after.

    The runs go through the shared executor of ``mocct-smt batch``, each in
    its own process, smaller n first (an interrupted sweep has its small
    sizes complete). Each result is appended to ``path`` as it comes; at the
    end the file is rewritten with one row per (n, seed, engine), the latest,
    in order. Rows of sizes, seeds or engines not asked for this time are
    kept (a sweep can be grown piece by piece).

    Raises
    ------
    mocct_smt.errors.UsageError
        When ``path`` holds rows of another column layout (use ``fresh``).
    """
    limits = limits or {}
    results = ResultsFile(path, COLUMNS)
    try:
        previous = [] if fresh else results.read()
    except UsageError:
        raise UsageError(f"{path}: its columns are not this script's (an older figure5.py wrote it); "
                         "use --fresh to start it over, --name for another file, or --replot to redraw it") from None
    latest: dict[Key, dict[str, Any]] = {}
    for r in previous:
        t = typed(r)
        latest[(t["n"], t["seed"], t["engine"])] = t
    todo: list[Run] = []
    what: dict[str, tuple[int, int, str, str]] = {}  # run key -> n, seed, engine, instance hash
    resumed = 0
    for n in sizes:
        for seed in range(seeds):
            text = instance_text(n, seed)
            sha = text_sha1(text)
            for engine in engines:
                limit = limit_of(limits, time_limit, engine, n)
                old = latest.get((n, seed, engine))
                if (old is not None and old["instance_sha1"] == sha and old["time_limit_s"] == limit
                        and old["status"] not in RETRY_STATUSES):
                    resumed += 1
                    continue
                key = f"n{n}-s{seed}-{engine}"
                what[key] = (n, seed, engine, sha)
                todo.append(Run(key=key, engine=engine, source=f"n{n}-s{seed}.json",
                                text=text, time_limit=limit, memory_limit=memory_limit, priority=-n))
    print(f"figure5: {len(todo)} run(s) to do, {resumed} already in {path}", file=sys.stderr, flush=True)
    if dry_run:
        # every run at its limit, plus the kill's grace (the worst case, never reached by a run that stops itself)
        worst = sum(kill_deadline(r.time_limit) or 0.0 for r in todo) / max(1, workers)
        limit_sum = sum(r.time_limit or 0.0 for r in todo) / max(1, workers)
        print(f"figure5: dry run; at most {limit_sum / 3600:.2f} h of limits on {max(1, workers)} worker(s) "
              f"({worst / 3600:.2f} h with every run killed at its deadline)", file=sys.stderr)
        return ordered(latest.values())

    def keep(r: Run, res: RunResult) -> None:
        n, seed, engine, sha = what[r.key]
        assert r.time_limit is not None
        row = row_of(n, seed, engine, sha, r.time_limit, res)
        results.append(row)
        latest[(row["n"], row["seed"], engine)] = row
        note = f" [{row['stopped']}]" if row["stopped"] else ""
        msg = f" ({res.message})" if res.message else ""
        t = f"{res.time_s:.3f}s" if res.time_s is not None else "-"
        print(f"n={n} seed={seed} {engine:6s} {res.status:9s} cost={row['cost']} "
              f"expanded={row['expanded']} t={t}{note}{msg}", flush=True)

    results.start(fresh=fresh)
    try:
        execute(todo, keep, workers=workers, scheduler=scheduler, label="figure5", progress=False)
    finally:
        results.close()
    rows = ordered(latest.values())
    write_atomic(path, csv_text(rows))
    return rows


# ---------------------------------------------------------------------- optima and their checks


def same(a: float, b: float) -> bool:
    """Equal costs, to :data:`REL_TOL` relative (absolute below 1)."""
    return abs(a - b) <= REL_TOL * max(1.0, abs(a), abs(b))


@dataclass
class Optima:
    """The proven optimum of each instance, and every contradiction found among the rows.

    Attributes
    ----------
    value
        ``(n, seed)`` -> the proven optimum, for instances some run proved.
    infeasible
        Instances some run proved to have no plan (none expected here).
    problems
        One line per contradiction: each proves a bug in an engine or in the
        validator.
    """

    value: dict[tuple[int, int], float]
    infeasible: set[tuple[int, int]]
    problems: list[str]


def optima(rows: Sequence[Mapping[str, Any]]) -> Optima:
    """The proven optima, checked against every other row of the same instance.

    A contradiction is: two ``optimal`` runs with different costs; a plan
    cheaper than the optimum; a lower bound above it; ``infeasible`` beside a
    plan; a plan that failed validation (status ``invalid``).
    """
    by: dict[tuple[int, int], list[Mapping[str, Any]]] = {}
    for r in rows:
        by.setdefault((r["n"], r["seed"]), []).append(r)
    value: dict[tuple[int, int], float] = {}
    infeasible: set[tuple[int, int]] = set()
    problems: list[str] = []
    for (n, seed), rs in sorted(by.items()):
        where = f"n={n} seed={seed}"
        for r in rs:
            if r["status"] == "invalid":
                problems.append(f"{where}: {r['engine']}'s plan failed validation: {r['message']}")
        proofs = [(r["engine"], float(r["cost"])) for r in rs
                  if r["status"] == Status.OPTIMAL.value and r["cost"] is not None]
        if proofs:
            ref_engine, ref = proofs[0]
            for engine, cost in proofs[1:]:
                if not same(cost, ref):
                    problems.append(f"{where}: {ref_engine} proved the optimum {ref:.9g}, "
                                    f"{engine} proved {cost:.9g}")
            value[(n, seed)] = min(c for _, c in proofs)
        planned = [r for r in rs if r["cost"] is not None and r["status"] in
                   (Status.OPTIMAL.value, Status.FEASIBLE.value)]
        if any(r["status"] == Status.INFEASIBLE.value for r in rs):
            infeasible.add((n, seed))
            for r in planned:
                problems.append(f"{where}: proved infeasible, but {r['engine']} has a plan of cost {r['cost']:.9g}")
        opt = value.get((n, seed))
        if opt is None:
            continue
        for r in planned:
            if r["cost"] < opt and not same(r["cost"], opt):
                problems.append(f"{where}: {r['engine']}'s plan costs {r['cost']:.9g}, below the proven optimum "
                                f"{opt:.9g}")
        for r in rs:
            lb = r["lower_bound"]
            if lb is not None and lb > opt and not same(lb, opt):
                problems.append(f"{where}: {r['engine']}'s lower bound {lb:.9g} is above the proven optimum "
                                f"{opt:.9g}")
    return Optima(value, infeasible, problems)


# ---------------------------------------------------------------------- the table


def _median(xs: Sequence[float]) -> float | None:
    return statistics.median(xs) if xs else None


def summarise(rows: Sequence[Mapping[str, Any]], opt: Optima) -> list[dict[str, Any]]:
    """Per (n, engine) in the rows: medians, seeds proven, runs stopped, errors.

    A stopped run counts the states it expanded and the time it took up to
    its limit: each is at most what the run needs, so the median over runs
    some of which stopped is a lower bound on the true median (``*_bound``).
    Cost / optimum is over the runs with a plan on instances with a proven
    optimum.
    """
    sizes = sorted({r["n"] for r in rows})
    engines = [e for e in ALL_ENGINES if any(r["engine"] == e for r in rows)]
    engines += sorted({r["engine"] for r in rows} - set(engines))
    out = []
    for n in sizes:
        for engine in engines:
            rs = [r for r in rows if r["n"] == n and r["engine"] == engine]
            if not rs:
                continue
            ok = [r for r in rs if r["status"] not in ("error", "invalid")]
            exp = [r for r in ok if r["expanded"] is not None]
            tim = [r for r in ok if r["time_s"] is not None]
            ratios = [r["cost"] / opt.value[(n, r["seed"])] for r in ok
                      if r["cost"] is not None and opt.value.get((n, r["seed"]), 0) > 0]
            out.append({
                "n": n,
                "engine": engine,
                "runs": len(rs),
                "proven": sum(r["status"] in (Status.OPTIMAL.value, Status.INFEASIBLE.value) for r in rs),
                "stopped": sum(bool(r["stopped"]) for r in ok),
                "errors": len(rs) - len(ok),
                "median_expanded": _median([float(r["expanded"]) for r in exp]),
                "expanded_bound": any(r["stopped"] for r in exp),
                "median_time_s": _median([float(r["time_s"]) for r in tim]),
                "time_bound": any(r["stopped"] for r in tim),
                "median_cost_ratio": _median(ratios),
                "mean_cost_ratio": statistics.fmean(ratios) if ratios else None,
                "max_cost_ratio": max(ratios) if ratios else None,
                "ratio_over": len(ratios),
                "time_limit_s": max((r["time_limit_s"] or 0.0) for r in rs),
            })
    return out


def per_instance_ratio(rows: Sequence[Mapping[str, Any]], n: int, slow: str, fast: str,
                       field: str = "time_s") -> tuple[float | None, int, bool]:
    """Median over instances of ``slow``'s / ``fast``'s ``field`` at ``n``, side by side.

    Returns the median, the instances it is over, and whether it is a lower
    bound (``slow`` stopped on some of them, so its value there is at most
    what it needs; ``fast`` finished on all of them, or the instance is left out).
    """
    by = {(r["seed"], r["engine"]): r for r in rows if r["n"] == n}
    ratios, bound = [], False
    for (seed, engine), s in by.items():
        f = by.get((seed, fast))
        if engine != slow or f is None or s[field] is None or f[field] is None or f["stopped"]:
            continue
        if s["status"] in ("error", "invalid") or f["status"] in ("error", "invalid"):
            continue
        ratios.append(float(s[field]) / max(float(f[field]), 1e-9 if field == "time_s" else 1.0))
        bound |= bool(s["stopped"])
    return _median(ratios), len(ratios), bound


#: What the paper's text says about Figure 5 (Section 6.1, and the claim of Section 1),
#: quoted; keyed by (n, engine) for the "paper" column of the table. The figure's
#: own values are only in its images, which the text does not give.
PAPER_CELLS: dict[tuple[int, str], str] = {
    (6, "exact"): "state space > 10^6 states [a]",
    (4, "basic"): "optimal, reasonable time [b]",
    (5, "basic"): "optimal, reasonable time [b]",
    (6, "basic"): "optimal, reasonable time [b]",
    (8, "basic"): "~10^5 states [c]",
    (8, "ons"): "10-100x faster than A*, negligible cost loss [d]",
}

PAPER_QUOTES = """\
What the paper says about its Figure 5 (the plotted values are only in the figure's
images; these are all the numbers its text gives). Its setting is this script's: two
robots, C1 = 1, C2 = 3, mass 1, L = 100 cm, 3 m x 3 m, one goal, n = 4..8, 10 random
instances per n; Matlab with an SMT solver on an Intel Core i7 3.2 GHz. Its panels:
"(a) State-space sizes for five settings", "(b) Running times for five settings",
"(c) Solution costs for five settings" (ours plots cost relative to the proven optimum
instead of the cost itself, so that instances of different sizes compare).

- [a] Section 6.1: "even 6 objects with fixed parameters (...) has over one million
  states" (Figure 5(a): the size of the state space, not the states a search expands;
  the paper's *Exact* is an uninformed breadth-first search).
- [b] "*Basic* finds an optimal solution in a reasonable time on small instances
  (n <= 6)".
- [c] "even a small problem has a huge search space (approximately a hundred thousand
  states when n = 8)".
- [d] Section 1: "the opportunistic algorithm is able to save between one and two
  orders of magnitude running-time over standard A* search (with 8 objects, 2 robots,
  and single goal) with negligible loss in solution quality"; Section 6.1:
  "*Opportunistic* reduces a search space as reflected in its running-time, while the
  quality of solutions it finds remains high (see Figure 5(c))".
"""


def _fmt(x: float | None, bound: bool = False, nd: int = 3) -> str:
    if x is None:
        return "-"
    text = f"{x:.{nd}f}" if abs(x) < 1000 else f"{x:.0f}"
    return ("≥ " if bound else "") + text


def table(rows: Sequence[Mapping[str, Any]], opt: Optima, summary: Sequence[Mapping[str, Any]]) -> str:
    """The Markdown report: per-(n, engine) medians, the paper beside them, and the paper's claims checked."""
    sizes = sorted({r["n"] for r in rows})
    seeds = sorted({r["seed"] for r in rows})
    limits = sorted({s["time_limit_s"] for s in summary})
    lines = [
        f"Section 6.1 setting (m = 2, C1 = 1, C2 = 3, L = 100 cm, 3 m x 3 m, F1), n = "
        f"{', '.join(map(str, sizes))}, seeds {seeds[0]}..{seeds[-1]}; per-run time limit(s) "
        f"{', '.join(f'{x:g}' for x in limits)} s (column 'limit'). One row per n and engine: medians over the "
        "seeds. A run stopped by a limit counts the states it expanded and the time it took up to the limit; "
        "a median over runs of which some stopped is marked ≥ (a lower bound). Cost / optimum is over the runs "
        "with a plan on instances whose optimum some engine proved (count in brackets). 'proven' counts the "
        "runs that proved their optimum; smt has no states (its z3 conflicts are in the CSV).",
        "",
        "Instances with a proven optimum: " + ", ".join(
            f"n = {n}: {sum(1 for (m, _s) in opt.value if m == n)}/{len({r['seed'] for r in rows if r['n'] == n})}"
            for n in sizes
        ) + ".",
        "",
        "| n | engine | limit (s) | proven | stopped | median states expanded | median time (s) "
        "| median cost / optimum | mean | worst | paper (text) |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for s in summary:
        ratio = "-" if s["median_cost_ratio"] is None else f"{s['median_cost_ratio']:.4f} ({s['ratio_over']})"
        worst = "-" if s["max_cost_ratio"] is None else f"{s['max_cost_ratio']:.4f}"
        mean = "-" if s["mean_cost_ratio"] is None else f"{s['mean_cost_ratio']:.4f}"
        proven = f"{s['proven']}/{s['runs']}" if proves(s["engine"]) else "- (heuristic)"
        stopped = f"{s['stopped']}/{s['runs']}" + (f", {s['errors']} error(s)" if s["errors"] else "")
        exp = _fmt(s["median_expanded"], s["expanded_bound"], 1)
        lines.append(
            f"| {s['n']} | {s['engine']} | {s['time_limit_s']:g} | {proven} | {stopped} | {exp} | "
            f"{_fmt(s['median_time_s'], s['time_bound'])} | {ratio} | {mean} | {worst} | "
            f"{PAPER_CELLS.get((s['n'], s['engine']), '')} |"
        )
    lines += ["", PAPER_QUOTES, "Ours beside those claims (per-instance ratios, both engines in the same sweep):", ""]
    lines += claims(rows, summary)
    lines += ["", "Side by side, per instance (median over the instances of the ratio of the two engines' "
              "values on it; ≥ where the first engine stopped on some, so that its value is a lower bound; "
              "instances where the second stopped are left out):", ""]
    lines += side_by_side(rows)
    return "\n".join(lines) + "\n"


#: The pairs of :func:`side_by_side`: (slower, faster, field, what).
PAIRS: tuple[tuple[str, str, str, str], ...] = (
    ("exact", "astar", "expanded", "states expanded"),
    ("exact", "astar", "time_s", "time"),
    ("smt", "astar", "time_s", "time"),
    ("auto", "astar", "time_s", "time"),
    ("astar", "ons", "time_s", "time"),
    ("basic", "ons", "time_s", "time"),
)


def side_by_side(rows: Sequence[Mapping[str, Any]]) -> list[str]:
    """One table row per n: the per-instance ratios of :data:`PAIRS` (the engines of the sweep only)."""
    engines = {r["engine"] for r in rows}
    pairs = [p for p in PAIRS if p[0] in engines and p[1] in engines]
    if not pairs:
        return ["- (no pair of these engines in the sweep)"]
    out = ["| n | " + " | ".join(f"{a} / {b} {what}" for a, b, _f, what in pairs) + " |",
           "|---|" + "---|" * len(pairs)]
    for n in sorted({r["n"] for r in rows}):
        cells = []
        for a, b, field, _what in pairs:
            med, over, bound = per_instance_ratio(rows, n, a, b, field)
            cells.append("-" if med is None else f"{_fmt(med, bound, 2)}x ({over})")
        out.append(f"| {n} | " + " | ".join(cells) + " |")
    return out


def claims(rows: Sequence[Mapping[str, Any]], summary: Sequence[Mapping[str, Any]]) -> list[str]:
    """One line per claim of the paper, with what this sweep measured (nothing where it did not run)."""

    def get(n: int, engine: str) -> Mapping[str, Any] | None:
        return next((s for s in summary if s["n"] == n and s["engine"] == engine), None)

    out = []
    s6, a6 = get(6, "exact"), get(6, "astar")
    if s6 is not None:
        astar = "not run" if a6 is None else _fmt(a6["median_expanded"], a6["expanded_bound"], 0)
        out.append(f"- [a] n = 6: exact expanded a median {_fmt(s6['median_expanded'], s6['expanded_bound'], 0)} "
                   f"states ({s6['stopped']}/{s6['runs']} runs stopped at the limit); astar {astar}.")
    basic = [s for s in summary if s["engine"] == "basic" and s["n"] <= 6]
    if basic:
        parts = [f"n = {s['n']}: {_fmt(s['median_time_s'])} s, cost / optimum median "
                 f"{_fmt(s['median_cost_ratio'], nd=4)}, worst {_fmt(s['max_cost_ratio'], nd=4)}" for s in basic]
        out.append("- [b] basic: " + "; ".join(parts) + ".")
    b8 = get(8, "basic")
    if b8 is not None:
        out.append(f"- [c] n = 8: basic expanded a median {_fmt(b8['median_expanded'], b8['expanded_bound'], 0)} "
                   "states" + (f", exact {_fmt(e8['median_expanded'], e8['expanded_bound'], 0)}"
                               if (e8 := get(8, "exact")) else "") + ".")
    o8 = get(8, "ons")
    if o8 is not None:
        parts = []
        for slow in ("basic", "astar", "exact", "smt", "auto"):
            med, over, bound = per_instance_ratio(rows, 8, slow, "ons")
            if med is not None:
                parts.append(f"{slow} / ons {_fmt(med, bound, 1)}x (over {over})")
        out.append("- [d] n = 8, median per-instance time ratio: " + ("; ".join(parts) or "no pairs") +
                   f"; ons cost / optimum median {_fmt(o8['median_cost_ratio'], nd=4)} "
                   f"over {o8['ratio_over']} proven instance(s), worst {_fmt(o8['max_cost_ratio'], nd=4)}.")
    ons = [s for s in summary if s["engine"] == "ons" and s["median_cost_ratio"] is not None]
    if ons:
        out.append("- [d] ons cost / optimum, median (worst) per n: " + ", ".join(
            f"n = {s['n']}: {s['median_cost_ratio']:.4f} ({s['max_cost_ratio']:.4f})" for s in ons) + ".")
    return out or ["- (no run of the sizes and engines the paper speaks of)"]


# ---------------------------------------------------------------------- the figure


def plot(rows: Sequence[Mapping[str, Any]], opt: Optima, path: Path) -> None:
    """Three panels like Figure 5: one marker per run (hollow: stopped by a limit), a line through the medians.

    Panel (a) has no smt (it has no states); panel (c) has every run with a
    plan on an instance with a proven optimum (a proving engine that finished
    sits at 1 by definition).
    """
    sizes = sorted({r["n"] for r in rows})
    engines = [e for e in ALL_ENGINES if any(r["engine"] == e for r in rows)]
    engines += sorted({r["engine"] for r in rows} - set(engines))
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
    width = 0.6
    cmap = plt.get_cmap("tab10")

    def value(r: Mapping[str, Any], panel: int) -> float | None:
        if r["status"] in ("error", "invalid"):
            return None
        if panel == 0:
            return None if r["expanded"] is None else max(float(r["expanded"]), 1.0)
        if panel == 1:
            return None if r["time_s"] is None else max(float(r["time_s"]), 1e-4)
        o = opt.value.get((r["n"], r["seed"]))
        return None if r["cost"] is None or not o else float(r["cost"]) / o

    for i, (engine, marker) in enumerate(zip(engines, "osd^vPX*<>", strict=False)):
        color = cmap(i % 10)
        offset = (i - (len(engines) - 1) / 2) * width / max(len(engines), 1)
        for panel, ax in enumerate(axes):
            meds: list[tuple[float, float]] = []
            for n in sizes:
                pts = [(value(r, panel), bool(r["stopped"])) for r in rows if r["n"] == n and r["engine"] == engine]
                vals = [(v, st) for v, st in pts if v is not None]
                if not vals:
                    continue
                x = n + offset
                done = [v for v, st in vals if not st]
                stop = [v for v, st in vals if st]
                ax.plot([x] * len(done), done, marker=marker, linestyle="", color=color, alpha=0.6, markersize=5)
                ax.plot([x] * len(stop), stop, marker=marker, linestyle="", color=color, alpha=0.8, markersize=6,
                        markerfacecolor="none")
                meds.append((x, statistics.median(v for v, _ in vals)))
            if meds:
                ax.plot([x for x, _ in meds], [m for _, m in meds], color=color, linewidth=1.2)
    axes[0].set(yscale="log", xlabel="objects n", ylabel="states expanded", title="(a) search effort (smt: no states)")
    axes[1].set(yscale="log", xlabel="objects n", ylabel="time of the solve (s)", title="(b) running time")
    axes[2].set(xlabel="objects n", ylabel="cost / proven optimum", title="(c) solution cost")
    for ax in axes:
        ax.set_xticks(sizes)
        ax.grid(alpha=0.3)
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=cmap(i % 10), marker=m, label=e)
               for i, (e, m) in enumerate(zip(engines, "osd^vPX*<>", strict=False))]
    handles += [Line2D([], [], color="grey", marker="o", linestyle="", label="finished"),
                Line2D([], [], color="grey", marker="o", linestyle="", markerfacecolor="none",
                       label="stopped by a limit")]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False)
    seeds = len({r["seed"] for r in rows})
    fig.suptitle(
        f"Figure 5 setting: m = 2, C1 = 1, C2 = 3, L = 100 cm, 3 m x 3 m, F1, {seeds} seeds per n; "
        "a marker per run (hollow: stopped by a limit), lines through the medians"
    )
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(path, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------------- the command


def report(rows: list[dict[str, Any]], name: str, out_dir: Path = RESULTS) -> int:
    """Check the optima, then write ``NAME.md`` and ``NAME.png``; the exit code.

    1 without writing anything when the rows contradict each other (a bug),
    1 after writing when some runs ended in ``error`` (a rerun retries them),
    0 otherwise.
    """
    opt = optima(rows)
    if opt.problems:
        for p in opt.problems:
            print(f"figure5: DISAGREEMENT: {p}", file=sys.stderr)
        print(f"figure5: {len(opt.problems)} contradiction(s) among the runs (a bug in an engine); "
              f"{name}.md and {name}.png not written", file=sys.stderr)
        return 1
    summary = summarise(rows, opt)
    text = table(rows, opt, summary)
    write_atomic(out_dir / f"{name}.md", text)
    plot(rows, opt, out_dir / f"{name}.png")
    print(text)
    errors = [r for r in rows if r["status"] == "error"]
    for r in errors:
        print(f"figure5: n={r['n']} seed={r['seed']} {r['engine']}: error: {r['message']}", file=sys.stderr)
    if errors:
        print(f"figure5: {len(errors)} run(s) ended in error; the same command retries them", file=sys.stderr)
        return 1
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    p.add_argument("--sizes", type=int, nargs="+", default=[4, 5, 6, 7, 8])
    p.add_argument("--seeds", type=int, default=10, help="seeds 0..SEEDS-1 per size (default 10)")
    p.add_argument("--time-limit", type=float, default=4.0, help="seconds per run (default 4)")
    p.add_argument(
        "--engine-limit",
        nargs=3,
        action="append",
        default=[],
        metavar=("ENGINE", "N", "SECONDS"),
        help="per-run time limit of ENGINE at N objects (repeatable)",
    )
    p.add_argument("--memory-limit", type=float, metavar="MB",
                   help="per run (default: half the worker's share of the memory)")
    p.add_argument("--engines", nargs="+", default=list(ENGINES),
                   help=f"default: {' '.join(ENGINES)}; the paper-scale sweep: {' '.join(ALL_ENGINES)}")
    p.add_argument("--name", default="figure5", help="output files bench/results/NAME.{csv,md,png}")
    p.add_argument("--out", type=Path, default=RESULTS, help=argparse.SUPPRESS)
    p.add_argument("--workers", type=int, default=1, help="runs at a time on a local Dask cluster (default 1)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run on this Dask cluster instead (tcp://HOST:PORT)")
    p.add_argument("--fresh", action="store_true", help="start NAME.csv over instead of resuming it")
    p.add_argument("--dry-run", action="store_true",
                   help="say how many runs are left and the most time they can take; run nothing, write nothing")
    p.add_argument("--replot", action="store_true",
                   help="redraw the table and figure from bench/results/NAME.csv, run nothing")
    return p


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark; ``argv`` as on the command line."""
    p = build_parser()
    args = p.parse_args(argv)
    out_dir: Path = args.out
    csv_path = out_dir / f"{args.name}.csv"
    if args.replot:
        if not csv_path.exists():
            print(f"figure5: {csv_path}: no such file to replot", file=sys.stderr)
            return 1
        return report(read_rows(csv_path), args.name, out_dir)
    if args.seeds < 1 or any(n < 1 for n in args.sizes):
        p.error("--seeds and --sizes must be positive")
    if args.time_limit <= 0:
        p.error("--time-limit must be positive")
    engines = list(dict.fromkeys(args.engines))
    try:
        for e in engines:
            get_engine(e)
    except MocctError as exc:
        p.error(f"--engines: {exc}")
    limits: Limits = {}
    for engine, n, sec in args.engine_limit:
        if engine not in engines:
            p.error(f"--engine-limit: engine {engine!r} is not among --engines ({', '.join(engines)})")
        try:
            limits[(engine, int(n))] = float(sec)
        except ValueError:
            p.error(f"--engine-limit {engine} {n} {sec}: N must be a whole number and SECONDS a number")
    out_dir.mkdir(parents=True, exist_ok=True)
    try:
        rows = sweep(args.sizes, args.seeds, args.time_limit, limits, engines=engines, path=csv_path,
                     workers=args.workers, scheduler=args.scheduler, memory_limit=args.memory_limit,
                     fresh=args.fresh, dry_run=args.dry_run)
    except MocctError as exc:
        print(f"figure5: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"figure5: interrupted; the finished runs are in {csv_path}: the same command resumes",
              file=sys.stderr)
        return 130
    if args.dry_run:
        return 0
    return report(rows, args.name, out_dir)


if __name__ == "__main__":
    raise SystemExit(main())

"""Proofs side by side: the default engine, astar and smt, with every proven optimum cross-checked.

Three parts, every run through the executor of ``mocct-smt batch`` (each run
in its own process with its own limits; one run at a time by default, so the
engines are measured side by side on the same machine in the same session):

smt runs twice up to ``--z3-max-n``: as it is by default, where an optimum
may be proven by a plan that meets the bound (``proof`` = ``bound``: the
dives before z3 found it, no z3 search), and as ``smt-z3``, whose every
optimum is z3's ``unsat`` below the incumbent. The tables count the proofs by
the bound.

* ``figure5``: the paper's Section 6.1 setting (two robots at the centre of a
  300 × 300 arena, C1 = 1, C2 = 3, L = 100, goal F1, ``combine: max``:
  ``mocct-smt generate --objects N --robots 2 --seed S``), n = 4..8, with
  ``auto`` (the default engine), ``astar``, and ``smt`` up to ``--smt-max-n``.
* ``sum``: the same instances with ``combine: sum`` for n = ``--sum-n``
  (``astar``, ``smt``, ``auto``), so that smt's proofs are measured under both
  combines.
* ``scenarios``: the paper's physical scenarios and ``f3.yaml`` with ``auto``,
  and ``smt`` beside it as a cross-check (its plan may not be cheaper than a
  proven optimum, nor its lower bound above it).

A run that hits the limit counts as the limit in the medians (a median at
the limit means at most half the seeds were proven). Every instance is
cross-checked: proven optima agree (relative 1e-6), no plan is cheaper than a
proven optimum, no proven lower bound is above it. Any disagreement is
printed and the script exits 1.

    .venv/bin/python bench/proofs.py                          # everything, 10 seeds, 60 s
    .venv/bin/python bench/proofs.py --parts figure5 --n 8 --seeds 3 --tag quick
    .venv/bin/python bench/proofs.py --variants --parts figure5 --n 4 5   # smt's bound options A/B
    .venv/bin/python bench/proofs.py --static --n 4 5 6                  # static bounds vs none vs astar
    .venv/bin/python bench/proofs.py --static --n 8 --smt-max-n 8 --engines astar smt-static smt-z3

``smt-static`` is smt with the encoding's static bounds and z3's proof alone
(``bounds="static"``: no propagator, no dives, no proof by the bound, no
search heuristic imported), the ``smt`` independent of astar's heuristic;
``smt-static-0`` the same with the static bounds of 2026-12-19 only (no delivery
groups' bound, no earliest order: the baseline, rerun beside it);
``smt-static-assume`` smt-static with every check assuming the goal literal
(``goal_asserted=False``, the engine before 2026-12-24); ``smt-static-cold``
smt-static without the warm start (``warm_start="off"``: under ``sum`` the
engine before the warm start was on there without the propagator); ``smt-plain``
the same encoding without any bound. ``--static`` also runs ``smt-z3`` (the
propagator, z3's proof alone) and ``smt-z3-both`` (the propagator with the
static constraints), to see where the propagator still pays.

Every smt row also records two of the engine's phases (``stats.phases_s``):
``encode_s``, building the formula (the encoding's action enumeration and its
z3 terms), and ``check_s``, the checks (z3's search and, with the
propagator, its Python callbacks); the tables add their medians beside
astar's whole solve. A results file from before these columns keeps its own
header on a rerun.

Writes ``bench/results/proofs.md`` (tables), ``proofs.csv`` (every run, kept:
a rerun resumes, skipping finished runs) and ``proofs.png`` (median time to
proof against n); ``--tag T`` names them ``T.*``.
"""

from __future__ import annotations

import argparse
import csv
import statistics
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mocct_smt.batch import Run, RunResult, execute  # noqa: E402
from mocct_smt.generate import generate_instance, instance_to_yaml  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "bench" / "results"
SCENARIOS = ("physical-single-only", "physical-pair-only", "physical-both", "f3")
FIELDS = ["part", "instance", "n", "combine", "seed", "engine", "status", "cost", "lower_bound", "time_s",
          "proved_by", "expanded", "proof", "encode_s", "check_s"]
REL = 1e-6


#: smt with z3's proof alone: no dives before the check, no proof by the bound (every
#: optimum is z3's ``unsat`` below the incumbent)
SMT_Z3: dict[str, Any] = {"dive_seconds": 0, "close_gap": False}

#: smt with the encoding's static bounds and z3's proof alone: no propagator, no
#: dives, no proof by the bound, no search heuristic imported (an smt independent of astar's)
SMT_STATIC: dict[str, Any] = {"bounds": "static", "dive_seconds": 0, "close_gap": False}

#: ``smt-static-0`` (in ``--static``) is smt-static as it was before the delivery
#: groups' bound and the earliest order (2026-12-24): the baseline rerun beside it

#: the same without any bound: the encoding alone
SMT_PLAIN: dict[str, Any] = {"bounds": "none", "dive_seconds": 0, "close_gap": False}

#: ``--static``: the static bounds beside no bounds and astar (label -> engine, options)
STATIC: dict[str, tuple[str, dict[str, Any]]] = {
    "astar": ("astar", {}),
    "smt-plain": ("smt", SMT_PLAIN),
    "smt-static-0": ("smt", {**SMT_STATIC, "earliest": False, "groups": False}),
    "smt-static": ("smt", SMT_STATIC),
    "smt-static-assume": ("smt", {**SMT_STATIC, "goal_asserted": False}),
    "smt-static-cold": ("smt", {**SMT_STATIC, "warm_start": "off"}),
    "smt-z3": ("smt", SMT_Z3),
    "smt-z3-both": ("smt", {**SMT_Z3, "bounds": "both"}),
}

#: ``--variants``: smt's bound options side by side with astar (label -> engine, options)
VARIANTS: dict[str, tuple[str, dict[str, Any]]] = {
    "astar": ("astar", {}),
    "smt-s4": ("smt", {"cut": False, "incremental": True}),  # session 4's defaults
    "smt-nocut": ("smt", {"cut": False}),
    "smt-incremental": ("smt", {"incremental": True}),
    "smt-nowarm": ("smt", {"warm_start": "off"}),
    "smt-nomerge": ("smt", {"merge": False}),
    "smt-nodive": ("smt", {"dive_seconds": 0}),
    "smt-z3": ("smt", SMT_Z3),
    "smt-static": ("smt", SMT_STATIC),
    "smt": ("smt", {}),
}


#: every engine label a table or figure shows, in order
LABELS = ("auto", *VARIANTS, "smt-z3-both", "smt-static-assume", "smt-static-cold", "smt-static-0", "smt-plain")


def _runs(
    parts: list[str], ns: list[int], sum_ns: list[int], seeds: int, smt_max_n: int, limit: float,
    variants: bool = False, z3_max_n: int = 6, static: bool = False,
) -> list[Run]:
    runs: list[Run] = []

    def gen(part: str, n: int, combine: str, seed: int) -> None:
        data = generate_instance(n, 2, seed, combine=combine)
        text = instance_to_yaml(data)
        if static:
            labels = {k: v for k, v in STATIC.items() if k == "astar" or n <= smt_max_n}
        elif variants:
            labels = {k: v for k, v in VARIANTS.items() if k == "astar" or n <= smt_max_n}
        else:
            labels = {e: (e, {}) for e in ["auto", "astar"] + (["smt"] if n <= smt_max_n else [])}
            if n <= min(smt_max_n, z3_max_n):
                labels["smt-z3"] = ("smt", SMT_Z3)
                labels["smt-static"] = ("smt", SMT_STATIC)
        for label, (engine, options) in labels.items():
            runs.append(Run(f"{part}|n{n}-{combine}-s{seed}|{n}|{combine}|{seed}|{label}", engine,
                            f"gen:{n}:{seed}:{combine}", text, limit, options=options))

    if "figure5" in parts:
        for n in ns:
            for seed in range(seeds):
                gen("figure5", n, "max", seed)
    if "sum" in parts:
        for n in sum_ns:
            for seed in range(seeds):
                gen("sum", n, "sum", seed)
    if "scenarios" in parts and not variants and not static:
        for name in SCENARIOS:
            path = ROOT / "domains" / "paper" / f"{name}.yaml"
            for e in ("auto", "smt"):
                runs.append(Run(f"scenarios|{name}|||" + f"|{e}", e, str(path), path.read_text(), limit))
    return runs


def _row(run: Run, res: RunResult) -> dict[str, Any]:
    part, instance, n, combine, seed, engine = run.key.split("|")
    return {
        "part": part, "instance": instance, "n": n, "combine": combine, "seed": seed, "engine": engine,
        "status": res.status, "cost": res.cost, "lower_bound": res.lower_bound, "time_s": round(res.time_s, 4),
        "proved_by": res.stats.get("proved_by", ""), "expanded": res.stats.get("expanded", ""),
        "proof": res.stats.get("proof", ""),
        # smt's own phases (stats.phases_s): building the formula, and z3's checks
        "encode_s": _phase(res, "encode"), "check_s": _phase(res, "check"),
    }


def _phase(res: RunResult, name: str) -> float | str:
    phases = res.stats.get("phases_s") or {}
    return round(float(phases[name]), 4) if name in phases else ""


def _num(v: Any) -> float | None:
    return None if v in (None, "") else float(v)


def cross_check(rows: list[dict[str, Any]]) -> list[str]:
    """Every disagreement between the rows of one instance (empty: none)."""
    problems: list[str] = []
    by_inst: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for r in rows:
        by_inst.setdefault((r["part"], r["instance"]), []).append(r)
    for (part, inst), rs in sorted(by_inst.items()):
        optima = {r["engine"]: _num(r["cost"]) for r in rs if r["status"] == "optimal"}
        vals = [v for v in optima.values() if v is not None]
        if not vals:
            continue
        opt = min(vals)
        tol = REL * max(1.0, abs(opt))
        if max(vals) - opt > tol:
            problems.append(f"{part} {inst}: proven optima differ: {optima}")
        for r in rs:
            cost, lb = _num(r["cost"]), _num(r["lower_bound"])
            if cost is not None and cost < opt - tol:
                problems.append(f"{part} {inst}: {r['engine']}'s plan ({cost}) is cheaper than the optimum {opt}")
            if lb is not None and lb > opt + tol:
                problems.append(f"{part} {inst}: {r['engine']}'s lower bound ({lb}) is above the optimum {opt}")
    return problems


def _median_time(rs: list[dict[str, Any]], limit: float) -> float:
    return statistics.median(float(r["time_s"]) if r["status"] in ("optimal", "infeasible") else limit for r in rs)


def tables(rows: list[dict[str, Any]], limit: float, seeds: int) -> str:
    """The markdown tables of the three parts."""
    out: list[str] = []
    for part, combine in (("figure5", "max"), ("sum", "sum")):
        rs = [r for r in rows if r["part"] == part]
        if not rs:
            continue
        engines = [e for e in LABELS if any(r["engine"] == e for r in rs)]
        out.append(f"### {part}: Section 6.1 setting, F1, combine {combine}, {seeds} seeds, limit {limit:g} s\n")
        ratios = [e for e in ("smt", "smt-z3", "smt-z3-both", "smt-static", "smt-static-assume", "smt-static-cold",
                              "smt-static-0", "smt-plain") if e in engines and "astar" in engines]
        out.append("| n | " + " | ".join(f"{e} median s | {e} proven" for e in engines)
                   + "".join(f" | {e} / astar" for e in ratios) + " |")
        out.append("|---|" + "---|---|" * len(engines) + "---|" * len(ratios))
        for n in sorted({int(r["n"]) for r in rs}):
            cells, med = [], {}
            for e in engines:
                er = [r for r in rs if int(r["n"]) == n and r["engine"] == e]
                if not er:
                    cells.append("– | –")
                    continue
                med[e] = _median_time(er, limit)
                proven = sum(r["status"] == "optimal" for r in er)
                # smt's optima met by its bound (no z3 search), as opposed to z3's unsat
                by_bound = sum(r["status"] == "optimal" and r.get("proof") == "bound" for r in er)
                note = f" ({by_bound} by the bound)" if e.startswith("smt") and by_bound else ""
                cells.append(f"{med[e]:.2f} | {proven}/{len(er)}{note}")
            cols = [f"{med[e] / med['astar']:.1f}" if e in med and med.get("astar") else "–" for e in ratios]
            out.append(f"| {n} | " + " | ".join(cells) + "".join(f" | {c}" for c in cols) + " |")
        out.append("")
        out.extend(_time_split(rs, engines))
    rs = [r for r in rows if r["part"] == "scenarios"]
    if rs:
        out.append(f"### scenarios: the paper's physical scenarios and f3, limit {limit:g} s\n")
        out.append("| scenario | auto | auto s | proved by | smt | smt s | smt lower bound |")
        out.append("|---|---|---|---|---|---|---|")
        for name in SCENARIOS:
            a = next((r for r in rs if r["instance"] == name and r["engine"] == "auto"), None)
            s = next((r for r in rs if r["instance"] == name and r["engine"] == "smt"), None)
            if a is None:
                continue

            def fmt(v: Any) -> str:
                return "–" if v in (None, "") else f"{float(v):.3f}"

            out.append(
                f"| {name} | {a['status']} {fmt(a['cost'])} | {float(a['time_s']):.1f} | {a['proved_by'] or '–'} | "
                + (f"{s['status']} {fmt(s['cost'])} | {float(s['time_s']):.1f} | {fmt(s['lower_bound'])} |" if s else "– | – | – |")
            )
        out.append("")
    return "\n".join(out)


def _time_split(rs: list[dict[str, Any]], engines: list[str]) -> list[str]:
    """Where smt's time goes: median seconds building the formula and in z3's checks, beside astar's whole solve.

    Rows written before these columns existed (or by another engine) have no
    phases and are left out; the table is empty when no smt row has them.
    """
    split = [e for e in engines if e.startswith("smt")
             and any(r["engine"] == e and _num(r.get("encode_s")) is not None for r in rs)]
    if not split:
        return []
    out = ["Where smt's time goes (median s over the seeds, every run; astar's whole solve beside it):\n",
           "| n | astar s | " + " | ".join(f"{e} encode s | {e} check s" for e in split) + " |",
           "|---|---|" + "---|---|" * len(split)]
    for n in sorted({int(r["n"]) for r in rs}):
        at_n = [r for r in rs if int(r["n"]) == n]
        astar = [float(r["time_s"]) for r in at_n if r["engine"] == "astar"]
        cells = [f"{statistics.median(astar):.2f}" if astar else "–"]
        for e in split:
            for field in ("encode_s", "check_s"):
                vals = [v for r in at_n if r["engine"] == e and (v := _num(r.get(field))) is not None]
                cells.append(f"{statistics.median(vals):.2f}" if vals else "–")
        out.append(f"| {n} | " + " | ".join(cells) + " |")
    out.append("")
    return out


def figure(rows: list[dict[str, Any]], path: Path, limit: float) -> None:
    """Median time to proof against n, one panel per combine."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    parts = [p for p in ("figure5", "sum") if any(r["part"] == p for r in rows)]
    if not parts:
        return
    fig, axes = plt.subplots(1, len(parts), figsize=(4.5 * len(parts), 3.5), squeeze=False)
    for ax, part in zip(axes[0], parts, strict=True):
        rs = [r for r in rows if r["part"] == part]
        for e in LABELS:
            ns = sorted({int(r["n"]) for r in rs if r["engine"] == e})
            if not ns:
                continue
            med = [_median_time([r for r in rs if int(r["n"]) == n and r["engine"] == e], limit) for n in ns]
            ax.plot(ns, med, marker="o", label=e)
        ax.axhline(limit, color="grey", ls=":", lw=1)
        ax.set_xticks(sorted({int(r["n"]) for r in rs}))
        ax.set_yscale("log")
        ax.set_xlabel("objects n")
        ax.set_title("combine: max (Figure 5)" if part == "figure5" else "combine: sum")
    axes[0][0].set_ylabel("median time to proof, s")
    axes[0][0].legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _header(path: Path) -> list[str]:
    """The columns of an existing, non-empty results file (its first line)."""
    with open(path, newline="") as fh:
        return next(csv.reader(fh))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--parts", nargs="+", default=["figure5", "sum", "scenarios"],
                    choices=["figure5", "sum", "scenarios"])
    ap.add_argument("--n", type=int, nargs="+", default=[4, 5, 6, 7, 8])
    ap.add_argument("--sum-n", type=int, nargs="+", default=[4, 5, 6])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--smt-max-n", type=int, default=6, help="largest n smt runs at (default 6)")
    ap.add_argument("--z3-max-n", type=int, default=6,
                    help="largest n smt-z3 (z3's proof alone: no dives, no proof by the bound) runs at (default 6)")
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--workers", type=int, default=1, help="runs at a time (default 1: side by side)")
    ap.add_argument("--scheduler", help="a Dask scheduler's address, to run on a cluster")
    ap.add_argument("--tag", help="output names bench/results/TAG.{md,csv,png} (default proofs, or proofs_variants)")
    ap.add_argument("--variants", action="store_true",
                    help="smt's options side by side beside astar (VARIANTS; no scenarios)")
    ap.add_argument("--static", action="store_true",
                    help="the static bounds (smt-static) beside no bounds (smt-plain) and astar (STATIC; no scenarios)")
    ap.add_argument("--engines", nargs="+", metavar="LABEL",
                    help="run only these columns (e.g. astar smt-static smt-z3); default all of the set")
    a = ap.parse_args(argv)
    a.tag = a.tag or ("proofs_variants" if a.variants else "proofs_static" if a.static else "proofs")

    RESULTS.mkdir(exist_ok=True)
    csv_path = RESULTS / f"{a.tag}.csv"
    rows: list[dict[str, Any]] = []
    if csv_path.exists():
        with open(csv_path, newline="") as fh:
            rows = list(csv.DictReader(fh))
    done = {"|".join([r["part"], r["instance"], r["n"], r["combine"], r["seed"], r["engine"]]) for r in rows}
    planned = _runs(a.parts, a.n, a.sum_n, a.seeds, a.smt_max_n, a.time_limit, a.variants, a.z3_max_n, a.static)
    known = {r.key.rsplit("|", 1)[1] for r in planned}
    if a.engines and not set(a.engines) <= known:
        ap.error(f"--engines: unknown label(s) {sorted(set(a.engines) - known)} for this set; known: {sorted(known)}")
    runs = [r for r in planned if r.key not in done and (not a.engines or r.key.rsplit("|", 1)[1] in a.engines)]
    new = not csv_path.exists() or csv_path.stat().st_size == 0
    # a file from before a column was added keeps its own header (the new column is left out of it)
    fields = FIELDS if new else _header(csv_path)
    if dropped := [f for f in FIELDS if f not in fields]:
        print(f"{csv_path.name}: an older header; new rows leave out {', '.join(dropped)}", file=sys.stderr)
    with open(csv_path, "w" if new else "a", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=fields)
        if new:
            writer.writeheader()

        def on_result(run: Run, res: RunResult) -> None:
            # the tables are made from what the file keeps (its header's columns)
            row = {k: v for k, v in _row(run, res).items() if k in fields}
            rows.append(row)
            writer.writerow(row)
            fh.flush()
            print(f"{row['part']} {row['instance']} {row['engine']}: {row['status']} {row['cost']} "
                  f"in {row['time_s']} s", flush=True)

        if runs:
            execute(runs, on_result, scheduler=a.scheduler, workers=a.workers, label="proofs")
    for r in rows:
        r["time_s"] = float(r["time_s"])
    text = tables(rows, a.time_limit, a.seeds)
    (RESULTS / f"{a.tag}.md").write_text(text)
    figure(rows, RESULTS / f"{a.tag}.png", a.time_limit)
    print(text)
    problems = cross_check(rows)
    for p in problems:
        print("DISAGREEMENT", p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

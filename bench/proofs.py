"""Proofs side by side: smt against astar on the paper's Section 6.1 setting (issue 12).

Two robots at the centre of a 300 × 300 arena, C1 = 1, C2 = 3, L = 100, goal
F1 (``mocct-smt generate --objects N --robots 2 --seed S``), horizon auto,
``combine: max`` and ``sum``. For every instance both engines run in this
one process, one after the other, with the same time limit; a run that hits
the limit counts as the limit in the medians (so a median at the limit means
at most half the seeds were proven). Wherever both prove optimality their
costs must agree (within the encoding's rounding): any disagreement stops
the run with exit code 1.

    .venv/bin/python bench/proofs.py --n 4 5 6 --seeds 10 --time-limit 60
    .venv/bin/python bench/proofs.py --n 5 --seeds 5 --variants    # smt's bound options A/B

Writes ``bench/results/proofs.md`` (the table), ``proofs.csv`` (every run) and
``proofs.png`` (median times against n); ``--tag T`` names them ``T.*``.
"""

from __future__ import annotations

import argparse
import csv
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mocct_smt import solve  # noqa: E402
from mocct_smt.generate import generate_instance  # noqa: E402
from mocct_smt.model import Instance  # noqa: E402
from mocct_smt.plan import Status  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results"

# engine label -> (engine, extra options)
ENGINES = {"astar": ("astar", {}), "smt": ("smt", {})}
VARIANTS = {
    "astar": ("astar", {}),
    "smt-plain": ("smt", {"bounds": False}),
    "smt-bounds": ("smt", {"steer": False}),
    "smt-bounds-steer": ("smt", {}),
}


def run(ns: list[int], seeds: int, limit: float, engines: dict[str, tuple[str, dict]], tag: str | None = None) -> int:
    rows: list[dict] = []
    table = [
        "| n | combine | " + " | ".join(f"{k} median s | {k} proven" for k in engines) + " | smt / astar |",
        "|---|---|" + "---|---|" * len(engines) + "---|",
    ]
    failures = 0
    for n in ns:
        for combine in ("max", "sum"):
            times: dict[str, list[float]] = {k: [] for k in engines}
            proven: dict[str, int] = dict.fromkeys(engines, 0)
            for seed in range(seeds):
                d = generate_instance(n, 2, seed)
                d["combine"] = combine
                inst = Instance.from_dict(d)
                costs = {}
                for label, (engine, extra) in engines.items():
                    t = time.perf_counter()
                    r = solve(inst, engine, time_limit=limit, **extra)
                    dt = min(time.perf_counter() - t, limit)
                    times[label].append(dt)
                    ok = r.status is Status.OPTIMAL
                    proven[label] += ok
                    if ok:
                        costs[label] = r.cost
                    rows.append(
                        {"n": n, "combine": combine, "seed": seed, "engine": label, "status": r.status.value,
                         "cost": r.cost, "lower_bound": r.lower_bound, "time_s": round(dt, 4)}
                    )
                vals = list(costs.values())
                if vals and max(vals) - min(vals) > 1e-4 * max(1.0, max(vals)):
                    print(f"DISAGREEMENT n={n} {combine} seed={seed}: {costs}", flush=True)
                    failures += 1
                print(f"n={n} {combine} seed={seed} " + "  ".join(
                    f"{k} {times[k][-1]:.2f}s" for k in engines), flush=True)
            med = {k: statistics.median(v) for k, v in times.items()}
            ratio = med["smt"] / med["astar"] if "smt" in med else med["smt-bounds-steer"] / med["astar"]
            table.append(
                f"| {n} | {combine} | " + " | ".join(f"{med[k]:.2f} | {proven[k]}/{seeds}" for k in engines)
                + f" | {ratio:.1f} |"
            )
            print(table[-1], flush=True)
    RESULTS.mkdir(exist_ok=True)
    tag = tag or ("proofs" if engines is ENGINES else "proofs_variants")
    with open(RESULTS / f"{tag}.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    head = (
        f"Section 6.1 setting, F1, horizon auto, {seeds} seeds, time limit {limit:g} s "
        "(a run at the limit counts as the limit).\n\n"
    )
    (RESULTS / f"{tag}.md").write_text(head + "\n".join(table) + "\n")
    _figure(rows, engines, RESULTS / f"{tag}.png", limit)
    print("\n".join(table))
    if failures:
        print(f"{failures} disagreement(s) between proven optima", file=sys.stderr)
        return 1
    return 0


def _figure(rows: list[dict], engines: dict, path: Path, limit: float) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.5), sharey=True)
    for ax, combine in zip(axes, ("max", "sum"), strict=True):
        for label in engines:
            ns = sorted({r["n"] for r in rows})
            med = [statistics.median(r["time_s"] for r in rows if r["n"] == n and r["engine"] == label
                                     and r["combine"] == combine) for n in ns]
            ax.plot(ns, med, marker="o", label=label)
        ax.axhline(limit, color="grey", ls=":", lw=1)
        ax.set_yscale("log")
        ax.set_xlabel("objects n")
        ax.set_title(f"combine: {combine}")
    axes[0].set_ylabel("median time to proof, s")
    axes[0].legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, nargs="+", default=[4, 5, 6])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--variants", action="store_true", help="astar and smt's bound options")
    ap.add_argument("--tag", help="output file names bench/results/TAG.{md,csv,png} (default proofs)")
    a = ap.parse_args()
    return run(a.n, a.seeds, a.time_limit, VARIANTS if a.variants else ENGINES, a.tag)


if __name__ == "__main__":
    sys.exit(main())

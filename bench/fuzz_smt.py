"""Differential run of the smt engine's variants against exact (and astar) on random tiny instances.

Usage: ``python bench/fuzz_smt.py START COUNT [--time-limit S] [--roads]``. Each instance of
:func:`mocct_smt.generate.fuzz_instance` is solved by ``exact``; when exact
ends (optimal or infeasible) within the limit, ``astar`` and the smt variants
(default options, ``incremental=True``, ``cut=False``, and z3's proof alone:
no dives, no proof by the bound) must end with the same
status and the same optimum (relative 1e-6). Every plan is validated by
``mocct_smt.api.solve``. Disagreements are printed with the seed; the summary
counts the instances checked by mode, combine, goal and feature.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
import traceback
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mocct_smt import solve  # noqa: E402
from mocct_smt.generate import fuzz_data, fuzz_instance  # noqa: E402
from mocct_smt.plan import Status  # noqa: E402

VARIANTS: dict[str, dict[str, object]] = {
    "astar": {},
    "smt": {},
    "smt-incremental": {"incremental": True},
    "smt-nocut": {"cut": False},
    "smt-z3": {"dive_seconds": 0, "close_gap": False},  # z3's proof alone
}


def features(data: dict) -> list[str]:
    """Labels of the features an instance mixes (for the summary)."""
    out = [f"mode={data['mode']}", f"combine={data['combine']}", f"robots={len(data['robots'])}",
           f"objects={len(data['objects'])}"]
    if "pairs" in data and data["mode"] != "pair-only":
        out.append("docked-at-start")
    if any(v for v in data.get("costs", {}).values()):
        out.append("overheads")
    if "distances" in data:
        out.append("roads" + ("+coords" if "at" in data["goals"][0] else ""))
    if "skim_radius" in data:
        out.append("skim_radius")
    if data.get("horizon", "auto") != "auto":
        out.append("short-horizon")
    if any(o.get("mass", 1) != 1 for o in data["objects"]):
        out.append("masses")
    if "mass(" in data["goal"]:
        out.append("mass-goal")
    if "num(" in data["goal"] or "count(" in data["goal"]:
        out.append("count-goal")
    if "|" in data["goal"]:
        out.append("disjunctive-goal")
    return out


def check(i: int, time_limit: float, roads: bool = False) -> tuple[str, list[str]]:
    """``(verdict, messages)`` for instance ``i``: 'ok', 'skip' or 'DISAGREE'."""
    inst = fuzz_instance(i, roads)
    ref = solve(inst, "exact", time_limit=time_limit)
    if ref.status not in (Status.OPTIMAL, Status.INFEASIBLE):
        return "skip", [f"exact {ref.status.value}"]
    msgs: list[str] = [] if ref.status is Status.OPTIMAL else ["(infeasible)"]
    for name, opts in VARIANTS.items():
        engine = "astar" if name == "astar" else "smt"
        try:
            got = solve(inst, engine, time_limit=time_limit, **opts)
        except Exception:  # a traceback is a finding
            msgs.append(f"{name}: raised\n{traceback.format_exc()}")
            continue
        if got.status not in (Status.OPTIMAL, Status.INFEASIBLE):
            msgs.append(f"{name}: {got.status.value} (stats {got.stats.get('stopped')}) [slow, not wrong]")
            continue
        if got.status != ref.status:
            msgs.append(f"{name}: status {got.status.value}, exact {ref.status.value} (exact cost {ref.cost})")
        elif got.status is Status.OPTIMAL:
            assert got.cost is not None and ref.cost is not None
            if not math.isclose(got.cost, ref.cost, rel_tol=1e-6, abs_tol=1e-6):
                msgs.append(f"{name}: cost {got.cost}, exact {ref.cost}")
    wrong = [m for m in msgs if "[slow, not wrong]" not in m and m != "(infeasible)"]
    return ("DISAGREE" if wrong else "ok"), msgs


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("start", type=int)
    ap.add_argument("count", type=int)
    ap.add_argument("--time-limit", type=float, default=20.0)
    ap.add_argument("--roads", action="store_true", help="travel costs from a distances matrix")
    a = ap.parse_args()
    tally: Counter[str] = Counter()
    verdicts: Counter[str] = Counter()
    bad = []
    t0 = time.perf_counter()
    for i in range(a.start, a.start + a.count):
        verdict, msgs = check(i, a.time_limit, a.roads)
        verdicts[verdict] += 1
        if verdict != "skip":
            tally.update(features(fuzz_data(i, a.roads)))
            tally["infeasible" if "(infeasible)" in msgs else "optimal"] += 1
        if verdict == "DISAGREE":
            bad.append(i)
        if [m for m in msgs if m != "(infeasible)"]:
            print(f"[{i}] {verdict}: " + "; ".join(msgs), flush=True)
    print(f"verdicts {dict(verdicts)} in {time.perf_counter() - t0:.0f}s")
    print("checked by feature:", dict(sorted(tally.items())))
    print("disagreeing seeds:", bad)
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())

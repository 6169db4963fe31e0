"""The premise fuzz at scale: every catalog bound and every engine's claims against exact, with counts.

Usage: ``python bench/premise_fuzz.py START COUNT [--max-objects N] [--engines] [--max-expanded K]``.
Each instance :func:`mocct_smt.audit.fuzz_case` makes (goals over the whole
goal grammar, crossed with the shapes the premises are about) is solved by
``exact`` within ``K`` expansions; where it ends, every bound of
:data:`mocct_smt.bounds.CATALOG` is checked at every state of its optimal
plan against the cost still to pay, and (with ``--engines``) every engine's
``optimal``, lower bound and plan cost against exact's optimum. The summary
counts, per goal form and per shape, the instances exact ended on and the
violations; any violation is printed with the instance's number and the
exit code is 1.
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mocct_smt.audit import check_bounds, check_engines, fuzz_case, shapes  # noqa: E402
from mocct_smt.plan import Status  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("start", type=int)
    ap.add_argument("count", type=int)
    ap.add_argument("--max-objects", type=int, default=5)
    ap.add_argument("--max-expanded", type=int, default=100_000)
    ap.add_argument("--engines", action="store_true", help="check every engine's claims too")
    ap.add_argument("--time-limit", type=float, default=20.0, help="per engine run (with --engines)")
    args = ap.parse_args(argv)
    ended: Counter[str] = Counter()
    bad: Counter[str] = Counter()
    checks: Counter[str] = Counter()
    statuses: Counter[str] = Counter()
    for i in range(args.start, args.start + args.count):
        inst, forms = fuzz_case(i, args.max_objects)
        rep = check_bounds(inst, max_expanded=args.max_expanded)
        statuses[rep.status.value if rep.status else "none"] += 1
        if rep.status not in (Status.OPTIMAL, Status.INFEASIBLE):
            continue
        if args.engines:
            eng = check_engines(inst, rep.optimum, rep.status, time_limit=args.time_limit)
            rep.violations += eng.violations
            rep.checked += eng.checked
        checks += rep.checked
        labels = sorted(forms | shapes(inst))
        ended.update(labels)
        if rep.violations:
            bad.update(labels)
            print(f"instance {i}: {inst.goal_text}: {rep.violations}", flush=True)
    _summary(statuses, checks, ended, bad)
    return 1 if sum(bad.values()) else 0


def _summary(statuses: Counter[str], checks: Counter[str], ended: Counter[str], bad: Counter[str]) -> None:
    print("exact:", ", ".join(f"{k} {v}" for k, v in sorted(statuses.items())))
    print("checks:", ", ".join(f"{k} {v}" for k, v in sorted(checks.items())))
    print(f"{'label':<16} {'instances':>9} {'violating':>9}")
    for label, n in sorted(ended.items()):
        print(f"{label:<16} {n:>9} {bad[label]:>9}")


if __name__ == "__main__":
    raise SystemExit(main())

"""Every benchmark of the project, one after the other: ``make bench`` runs this file.

The benchmarks and the arguments they are run with (the same as the commands
recorded in bench/README.md, so that ``make bench`` regenerates every table
and figure under bench/results/ from scratch):

- ``paper``: bench/paper.py — Figure 5, Figure 11 and Section 6.3 with every
  registered engine (about 15 minutes);
- ``figure5``: bench/figure5.py — Figure 5 with exact, basic, ons and
  astar at short limits (about 10 minutes);
- ``ons``: bench/ons_choices.py — the merge rule and heuristic count inside
  ons against astar's optimum (about 5 minutes);
- ``smt``: bench/smt_vs_exact.py — smt against exact, Section 6.1 setting;
- ``pddl``: bench/pddl_vs_optimal.py — the lifted PDDL export against the ground
  one, SymK against astar.

``--only paper,smt`` picks some; every other argument goes to bench/paper.py
(``make bench BENCH_ARGS="--fresh"``). The machine has two cores, so the
benchmarks run one at a time.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import figure5  # noqa: E402
import ons_choices  # noqa: E402
import paper  # noqa: E402
import pddl_vs_optimal  # noqa: E402
import smt_vs_exact  # noqa: E402

RESULTS = HERE / "results"

BENCHMARKS: dict[str, tuple[Callable[[list[str]], int], list[str]]] = {
    "paper": (paper.main, []),
    "figure5": (
        figure5.main,
        [
            "--fresh",  # figure5.py resumes its CSV; make bench recomputes every run, as before
            "--time-limit",
            "2",
            "--engine-limit",
            "exact",
            "5",
            "15",
            "--engine-limit",
            "exact",
            "6",
            "25",
            "--engine-limit",
            "astar",
            "6",
            "25",
            "--engine-limit",
            "astar",
            "8",
            "4",
        ],
    ),
    "ons": (ons_choices.main, []),
    "smt": (
        smt_vs_exact.main,
        [
            "--n",
            "4",
            "5",
            "--seeds",
            "10",
            "--time-limit",
            "30",
            "-o",
            str(RESULTS / "smt_vs_exact.md"),
        ],
    ),
    "pddl": (
        pddl_vs_optimal.main,
        [
            # bench/README.md's command (no --give-up since the lifted export)
            "--n",
            "4",
            "--seeds",
            "10",
            "--time-limit",
            "30",
        ],
    ),
}


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--only", default=",".join(BENCHMARKS), help="comma-separated: " + ", ".join(BENCHMARKS)
    )
    args, rest = ap.parse_known_args(argv)
    names = [n.strip() for n in args.only.split(",") if n.strip()]
    unknown = [n for n in names if n not in BENCHMARKS]
    if unknown:
        ap.error(f"unknown benchmark {unknown[0]!r} (choose from {', '.join(BENCHMARKS)})")
    code = 0
    for name in names:
        fn, fixed = BENCHMARKS[name]
        print(f"== bench {name}", file=sys.stderr)
        code |= fn(fixed + rest if name == "paper" else fixed) or 0
    return code


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

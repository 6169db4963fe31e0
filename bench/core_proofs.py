"""Time to prove and memory per stored state: one astar (or auto) solve per process, for issue 31's targets.

Two subcommands, each one run in this process, printing one JSON line (run
it once per tree to compare, e.g. ``PYTHONPATH=/path/to/other/tree``):

``prove NAME [--engine astar] [--time-limit 100] [--core compiled]``
    solve ``NAME`` (``f3``, ``physical-*`` from domains/paper, or
    ``fig5-N-SEED``: Figure 5's generator, 2 robots, ``combine: max``) and
    print its status, cost, lower bound, wall and process CPU seconds and
    expansions. On a loaded machine the CPU seconds are the comparable
    figure (both cores make the same expansions).
``memory [--core compiled] [--max-expanded 30000] [--rss]``
    astar on Figure 5 n = 8 (seed 0, max) to the node limit: the peak of
    tracemalloc's traced memory (or, with ``--rss``, the growth of the peak
    resident set) over the nodes stored, in bytes per stored state.

Usage::

    .venv/bin/python bench/core_proofs.py prove f3
    .venv/bin/python bench/core_proofs.py memory --core compiled
"""

from __future__ import annotations

import argparse
import gc
import json
import resource
import time
import tracemalloc
from pathlib import Path

from mocct_smt import Instance, load_instance
from mocct_smt.api import solve
from mocct_smt.generate import generate_instance

ROOT = Path(__file__).resolve().parents[1]


def instance(name: str) -> Instance:
    """``fig5-N-SEED`` (generated) or a scenario of domains/paper."""
    if name.startswith("fig5-"):
        _, n, seed = name.split("-")
        return Instance.from_dict(generate_instance(int(n), 2, int(seed)), source=f"<{name}>")
    return load_instance(ROOT / "domains" / "paper" / f"{name}.yaml")


def prove(name: str, engine: str, time_limit: float, core: str | None) -> dict[str, object]:
    """One solve (with astar's ``core``, where given): its result, wall and CPU seconds."""
    inst = instance(name)
    options = {} if core is None else {"core": core}
    wall, cpu = time.perf_counter(), time.process_time()
    r = solve(inst, engine, time_limit=time_limit, **options)
    return {
        "instance": name, "engine": engine, "core": core, "status": r.status.value, "cost": r.cost, "lower_bound": r.lower_bound,
        "wall_s": round(time.perf_counter() - wall, 2), "cpu_s": round(time.process_time() - cpu, 2),
        "expanded": r.stats.get("expanded"),
    }


def memory(core: str, max_expanded: int, rss: bool) -> dict[str, object]:
    """Peak memory over the stored nodes of one bounded astar run on Figure 5 n = 8 (seed 0, max)."""
    inst = instance("fig5-8-0")
    solve(inst, "astar", max_expanded=5, memory_limit=float("inf"), core=core)  # imports and first-use tables
    gc.collect()
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    if not rss:
        tracemalloc.start()
    r = solve(inst, "astar", max_expanded=max_expanded, memory_limit=float("inf"), core=core)
    stored = int(r.stats["stored"])
    if rss:
        peak = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss0) * 1024.0  # ru_maxrss is in KiB
    else:
        peak = float(tracemalloc.get_traced_memory()[1])
    return {"core": core, "measure": "rss" if rss else "traced", "stored": stored, "peak_mb": round(peak / 1e6, 1),
            "bytes_per_stored": round(peak / stored)}


def main(argv: list[str] | None = None) -> int:
    """Run one subcommand and print its JSON line."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("prove")
    p.add_argument("name")
    p.add_argument("--engine", default="astar")
    p.add_argument("--time-limit", type=float, default=100.0)
    p.add_argument("--core", choices=["compiled", "python"], help="astar's core (default: the engine's own)")
    m = sub.add_parser("memory")
    m.add_argument("--core", default="compiled")
    m.add_argument("--max-expanded", type=int, default=30000)
    m.add_argument("--rss", action="store_true")
    args = ap.parse_args(argv)
    if args.cmd == "prove":
        out = prove(args.name, args.engine, args.time_limit, args.core)
    else:
        out = memory(args.core, args.max_expanded, args.rss)
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

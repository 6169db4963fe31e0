"""The search for a counterexample to "MOCCT ≥ CVRP" (docs/ROUTING_BOUNDS.md): small instances where a transfer could pay.

Usage::

    .venv/bin/python bench/mocct_vs_cvrp.py [--seeds 0:720] [--limit 60] [--template 200000]

Part 1, random instances: each seed draws 4–6 customers (masses 1..C), 2–3
robots at the depot, a capacity C of 3–5 and an integer Euclidean matrix on a
grid of 10, 30 or 100. The CVRP optimum is brute force (every set partition
into groups that fit, every tour of each group). Where the routing bound's
relaxation (no degree equations) is below it, a plan with transfers could be
cheaper: astar then solves the MOCCT instance (``--limit`` seconds), and a
proven optimum or any plan below the CVRP optimum is a counterexample.

Part 2, the transfer template (``--template N`` random placements and
masses): robot A walks to s and tows it to t, leaves it, then collects u
from t; robot B collects w into t, takes on what is there, collects y and
delivers; the plan's cost against the CVRP optimum of the five customers.

Part 3 (``--cvrp FILES``): the CVRP optimum of each imported file's closed
matrix, by the two-index MILP (degree 2 at every customer, capacity cuts
separated exactly at integer points by the support's components, HiGHS):
the bound the degree equations would give, were "MOCCT ≥ CVRP" proven.

Appends to ``bench/results/mocct_vs_cvrp.jsonl`` (one line per instance, and
one for the template) and prints the counts of this run; exits 1 if a
counterexample is found.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import random
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from more_itertools import set_partitions  # noqa: E402

from mocct_smt import Instance, solve  # noqa: E402
from mocct_smt.bounds.routing import routing_lower_bound  # noqa: E402
from mocct_smt.routing import routing_view  # noqa: E402

RESULTS = ROOT / "bench" / "results" / "mocct_vs_cvrp.jsonl"


def instance(seed: int) -> Instance:
    """Seed ``seed``'s random pure routing instance."""
    pick = random.Random(seed)
    n, robots, cap, grid = pick.choice([4, 5, 5, 6]), pick.choice([2, 3]), pick.choice([3, 4, 5]), pick.choice([10, 30, 100])
    rng = random.Random(seed)  # the sites and masses from a fresh stream of the same seed
    pts = [(rng.randint(0, grid), rng.randint(0, grid)) for _ in range(n + 1)]
    masses = [rng.randint(1, cap) for _ in range(n)]
    names = ["D"] + [f"c{i}" for i in range(n)]
    data = {
        "mode": "single-only", "combine": "sum", "costs": {"hook": 0}, "goals": [{"id": "D"}],
        "robots": [{"id": f"r{j}", "at": "D", "solo_capacity": cap} for j in range(robots)],
        "objects": [{"id": f"c{i}", "mass": masses[i]} for i in range(n)],
        "goal": "forall o. at(o, D)",
        "distances": {"sites": names, "matrix": [[round(math.dist(p, q)) for q in pts] for p in pts]},
    }
    return Instance.from_dict(data, source=f"<mocct-vs-cvrp {seed}>")


def cvrp_optimum(sites: Sequence[int], demand: Sequence[int], cap: int, d: Callable[[int, int], float], depot: int) -> float:
    """The CVRP optimum by brute force: every partition into groups that fit, every tour of each group."""
    tours: dict[tuple[int, ...], float] = {}

    def tour(group: tuple[int, ...]) -> float:
        if group not in tours:
            tours[group] = min(
                sum(d(a, b) for a, b in zip([depot, *p], [*p, depot], strict=True)) for p in itertools.permutations(group)
            )
        return tours[group]

    best = math.inf
    for part in set_partitions(range(len(sites))):
        if all(sum(demand[i] for i in g) <= cap for g in part):
            best = min(best, sum(tour(tuple(sites[i] for i in g)) for g in part))
    return best


def _distance(inst: Instance) -> Callable[[int, int], float]:
    dist = inst.dist
    return lambda a, b: dist[a][b]


def random_part(seeds: range, limit: float) -> list[dict[str, object]]:
    rows = []
    for seed in seeds:
        inst = instance(seed)
        view = routing_view(inst)
        assert view is not None
        cvrp = cvrp_optimum(view.customers, view.demand, max(view.capacity), _distance(inst), view.depot)
        relax = routing_lower_bound(inst, view).value
        row: dict[str, object] = {"part": "random", "seed": seed, "n": view.n, "robots": inst.n_robots,
                                  "capacity": max(view.capacity), "cvrp": cvrp, "relaxation": relax}
        if relax < cvrp - 1e-9:
            res = solve(inst, "astar", time_limit=limit)
            row.update(status=res.status.value, mocct=res.cost)
            row["counterexample"] = res.cost is not None and res.cost < cvrp - 1e-9
        rows.append(row)
        print(json.dumps(row), flush=True)
    return rows


def template_part(trials: int, seed: int = 1) -> dict[str, object]:
    rng = random.Random(seed)
    s, t, u, w, y = 1, 2, 3, 4, 5
    closest, found = math.inf, 0
    for _ in range(trials):
        cap = rng.randint(4, 12)
        pts = [(0.0, 0.0)] + [(rng.uniform(-10, 10), rng.uniform(-10, 10)) for _ in range(5)]
        ms, mt, mu, mw, my = (rng.randint(1, cap) for _ in range(5))
        if mw + ms + mt + my > cap:  # B's last tow carries w, s, t and y
            continue

        def d(a: int, b: int, pts: list[tuple[float, float]] = pts) -> float:
            return math.dist(pts[a], pts[b])

        plan = d(0, s) + d(s, t) + d(t, u) + d(u, 0) + d(0, w) + d(w, t) + d(t, y) + d(y, 0)
        margin = plan - cvrp_optimum([s, t, u, w, y], [ms, mt, mu, mw, my], cap, d, 0)
        closest = min(closest, margin)
        found += margin < -1e-9
    return {"part": "template", "trials": trials, "closest_margin": round(closest, 4), "counterexamples": found}


def cvrp_milp(path: Path) -> dict[str, object]:
    """The exact CVRP optimum of an imported file's closure (two-index MILP, lazily separated capacity cuts)."""
    import time

    import numpy as np
    from scipy.optimize import Bounds, LinearConstraint, milp
    from scipy.sparse import csr_array
    from scipy.sparse.csgraph import connected_components

    from mocct_smt import load_instance
    from mocct_smt.bounds.network import route_network

    inst = load_instance(path)
    view = routing_view(inst)
    assert view is not None and view.pure
    net = route_network(inst, view, other_sites=False)
    n, m = net.n_nodes, net.n_edges
    degree = np.zeros((n - 1, m))
    for k in range(m):
        for v in (net.tail[k], net.head[k]):
            if v:
                degree[v - 1, k] = 1.0
    cuts = [frozenset(range(1, n))]
    t0 = time.perf_counter()
    while True:
        rows = [degree] + [np.isin(np.arange(m), net.cut_edges(u))[None].astype(float) for u in cuts]
        low = np.concatenate([np.full(n - 1, 2.0), [2.0 * net.trips_out(u) for u in cuts]])
        high = np.concatenate([np.full(n - 1, 2.0), np.full(len(cuts), np.inf)])
        res = milp(net.cost, integrality=np.ones(m, dtype=np.int_), bounds=Bounds(0, np.where(net.tail == 0, 2.0, 1.0)),
                   constraints=LinearConstraint(np.vstack(rows), low, high), options={"mip_rel_gap": 1e-9})
        assert res.x is not None, res.message
        x = np.round(res.x)
        w = np.zeros((n, n))
        on = x > 0.5
        w[net.tail[on], net.head[on]] = w[net.head[on], net.tail[on]] = 1.0
        _, label = connected_components(csr_array(w[1:, 1:]), directed=False)
        parts = [frozenset((np.flatnonzero(label == c) + 1).tolist()) for c in np.unique(label)]
        new = [u for u in parts if x[net.cut_edges(u)].sum() < 2 * net.trips_out(u) - 0.5 and u not in cuts]
        if not new:
            return {"part": "cvrp", "file": path.name, "cvrp": float(net.cost @ x), "cuts": len(cuts),
                    "time_s": round(time.perf_counter() - t0, 1)}
        cuts += new


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="0:720", help="first:last seed of the random part (default 0:720)")
    ap.add_argument("--limit", type=float, default=60.0, help="astar's seconds per candidate (default 60)")
    ap.add_argument("--template", type=int, default=200_000, help="trials of the transfer template (0: none)")
    ap.add_argument("--cvrp", nargs="*", default=[], help="imported files whose CVRP optimum to compute")
    args = ap.parse_args(argv)
    first, last = (int(v) for v in args.seeds.split(":"))
    rows = random_part(range(first, last), args.limit)
    if args.template:
        rows.append(template_part(args.template))
        print(json.dumps(rows[-1]), flush=True)
    for f in args.cvrp:
        rows.append(cvrp_milp(Path(f)))
        print(json.dumps(rows[-1]), flush=True)
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    with RESULTS.open("a") as fh:  # appended: a part run alone adds to the rows of earlier runs
        fh.write("".join(json.dumps(r) + "\n" for r in rows))
    cands = [r for r in rows if "mocct" in r]
    bad = [r for r in rows if r.get("counterexample") or r.get("counterexamples")]
    print(f"{len(rows)} rows; {len(cands)} where the relaxation is below the CVRP optimum; "
          f"{sum(r['status'] == 'optimal' for r in cands)} proven by astar; counterexamples: {len(bad)}")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())

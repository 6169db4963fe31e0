"""A MOCCT-valid flow relaxation of a pure routing instance, by HiGHS: does it prove more than the cut MILP?

Usage::

    .venv/bin/python bench/mocct_flows.py FILE.yaml [--integer-flows | --lazy] [--whole SITE...] [--dump OUT.json]
                                         [--limit 200] [--cut-seconds 60]

The relaxation (docs/ROUTING_BOUNDS.md, "P-n16-k8 and P-n20-k2"): integer
directed move counts ``x_ij`` between the depot and the customers; each
customer's trajectory a unit flow ``f^o`` from its site to the depot (real,
or integer with ``--integer-flows``: bundles never split, so each object
rides whole); the mass towed along each arc ``Σ_o m_o f^o_ij ≤ C·x_ij``; at
every site other than the depot no more departures than arrivals (robots
start at the depot); at most ``k`` walks ending away from the depot; and the
rounded capacity cuts that the routing bound's LP separates in
``--cut-seconds``, in both directions (at least ``b(U)`` moves out of and
into every set ``U``). Every plan gives a feasible point of equal cost, so
its optimum (or HiGHS's dual bound at the limit) is a lower bound on the
MOCCT optimum. With ``--lazy`` the customers whose flow HiGHS splits get
integer flows and the MILP is solved again, until no flow splits (an
integer point: then the bound is the relaxation's integer optimum). Prints a
JSON line per solve and one at the end: the cut LP, HiGHS's status, its dual
bound and incumbent, seconds. Not part of the package: too slow for the
bound's share of a solve (30-110 s with real flows on P-n16-k8 and
P-n20-k2 on the shared machine; with integer flows HiGHS does not close in
200 s).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy.optimize import Bounds, LinearConstraint, milp
from scipy.sparse import coo_array

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mocct_smt import load_instance  # noqa: E402
from mocct_smt.bounds import routing as routing_module  # noqa: E402
from mocct_smt.bounds.cuts import violated_capacity_cuts  # noqa: E402
from mocct_smt.bounds.network import RouteNetwork, route_network  # noqa: E402
from mocct_smt.bounds.relaxation import CutLP  # noqa: E402
from mocct_smt.deadline import Deadline, clock  # noqa: E402
from mocct_smt.routing import routing_view  # noqa: E402


class Rows:
    """A sparse constraint matrix built row by row."""

    def __init__(self) -> None:
        self.r: list[int] = []
        self.c: list[int] = []
        self.v: list[float] = []
        self.lo: list[float] = []
        self.hi: list[float] = []

    def add(self, entries: list[tuple[int, float]], lo: float, hi: float) -> None:
        k = len(self.lo)
        for col, val in entries:
            self.r.append(k)
            self.c.append(col)
            self.v.append(val)
        self.lo.append(lo)
        self.hi.append(hi)

    def constraint(self, n_vars: int) -> LinearConstraint:
        m = coo_array((self.v, (self.r, self.c)), shape=(len(self.lo), n_vars)).tocsr()
        return LinearConstraint(m, self.lo, self.hi)


def cut_pool(net: RouteNetwork, seconds: float) -> tuple[float, list[frozenset[int]]]:
    """The routing bound's LP and its cuts (:func:`~mocct_smt.bounds.routing._priced_loop`)."""
    deadline = Deadline(clock() + seconds)
    loop = routing_module._priced_loop
    pool = [*(frozenset({v}) for v, m in enumerate(net.demand) if m), frozenset(range(1, net.n_nodes))]
    got = loop(CutLP(net, routing_module._start_edges(net), []), pool, routing_module._Clock(deadline),
               lambda x: violated_capacity_cuts(net, x, deadline))
    assert got is not None
    return got[0].value, got[1]


def flow_bound(path: Path, integer_flows: bool, limit: float, cut_seconds: float, lazy: bool = False,
               whole_sites: tuple[str, ...] = (), dump: Path | None = None) -> dict[str, object]:
    inst = load_instance(path)
    view = routing_view(inst)
    assert view is not None and view.pure
    net = route_network(inst, view, other_sites=False)
    lp, cuts = cut_pool(net, cut_seconds)
    n, cap, mass = net.n_nodes, net.capacity, net.demand
    d = inst.dist
    arcs = [(i, j) for i in range(n) for j in range(n) if i != j]
    a_n = len(arcs)
    objs = [v for v in range(1, n) if mass[v]]
    n_vars = a_n * (1 + len(objs))

    def f(o: int, a: int) -> int:
        return a_n * (1 + o) + a

    out_of = [[a for a, (i, _) in enumerate(arcs) if i == v] for v in range(n)]
    into = [[a for a, (_, j) in enumerate(arcs) if j == v] for v in range(n)]
    rows = Rows()
    for a in range(a_n):
        rows.add([(f(o, a), float(mass[v])) for o, v in enumerate(objs)] + [(a, -float(cap))], -np.inf, 0.0)
    for o, site in enumerate(objs):
        for v in range(n):
            rhs = float(v == site) - float(v == 0)
            rows.add([(f(o, a), 1.0) for a in out_of[v]] + [(f(o, a), -1.0) for a in into[v]], rhs, rhs)
    for v in range(1, n):
        rows.add([(a, 1.0) for a in out_of[v]] + [(a, -1.0) for a in into[v]], -np.inf, 0.0)
    ends = [(a, 1.0) for v in range(1, n) for a in into[v]] + [(a, -1.0) for v in range(1, n) for a in out_of[v]]
    rows.add(ends, -np.inf, float(inst.n_robots))
    for u in cuts:
        need = float(net.trips_out(u))
        rows.add([(a, 1.0) for a, (i, j) in enumerate(arcs) if i in u and j not in u], need, np.inf)
        rows.add([(a, 1.0) for a, (i, j) in enumerate(arcs) if j in u and i not in u], need, np.inf)
    cost = np.concatenate([[d[net.sites[i]][net.sites[j]] for i, j in arcs], np.zeros(n_vars - a_n)])
    ids = inst.site_ids
    whole = set(range(len(objs))) if integer_flows else {o for o, v in enumerate(objs) if ids[net.sites[v]] in whole_sites}
    t0 = time.perf_counter()
    constraint = rows.constraint(n_vars)
    while True:
        integrality = np.ones(n_vars)
        integrality[a_n:] = [1.0 if o in whole else 0.0 for o in range(len(objs)) for _ in range(a_n)]
        res = milp(cost, integrality=integrality, bounds=Bounds(0, np.inf), constraints=constraint,
                   options={"time_limit": limit, "mip_rel_gap": 1e-9})
        split = set()
        if res.x is not None:
            flows = res.x[a_n:].reshape(len(objs), a_n)
            split = {o for o in range(len(objs)) if np.any(np.abs(flows[o] - np.round(flows[o])) > 1e-6)}
        print(json.dumps({"whole": len(whole), "status": int(res.status), "dual_bound": getattr(res, "mip_dual_bound", None),
                          "split": sorted(objs[o] for o in split), "time_s": round(time.perf_counter() - t0, 1)}), flush=True)
        if not lazy or res.status != 0 or not split:
            break
        whole |= split  # (a MILP with more integer flows is a tighter relaxation, still valid)
    if dump is not None and res.x is not None:
        moves = {f"{ids[net.sites[i]]}>{ids[net.sites[j]]}": int(round(res.x[a])) for a, (i, j) in enumerate(arcs) if res.x[a] > 0.5}
        paths = {ids[net.sites[v]]: {f"{ids[net.sites[i]]}>{ids[net.sites[j]]}": round(float(res.x[f(o, a)]), 6)
                                     for a, (i, j) in enumerate(arcs) if res.x[f(o, a)] > 1e-6} for o, v in enumerate(objs)}
        dump.write_text(json.dumps({"moves": moves, "flows": paths}, indent=1))
    return {"file": path.name, "integer_flows": integer_flows, "lazy": lazy, "whole": len(whole), "cut_lp": lp,
            "cuts": len(cuts), "status": int(res.status), "dual_bound": getattr(res, "mip_dual_bound", None),
            "incumbent": res.fun, "hooks": inst.costs.hook * view.n, "time_s": round(time.perf_counter() - t0, 1)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file")
    ap.add_argument("--integer-flows", action="store_true", help="every customer's flow integer")
    ap.add_argument("--whole", nargs="*", default=[], help="site ids whose flows start integer")
    ap.add_argument("--dump", type=Path, help="write the last solution's moves and flows (JSON)")
    ap.add_argument("--lazy", action="store_true", help="make the flows HiGHS splits integer, and solve again, until none splits")
    ap.add_argument("--limit", type=float, default=200.0)
    ap.add_argument("--cut-seconds", type=float, default=60.0)
    args = ap.parse_args(argv)
    print(json.dumps(flow_bound(Path(args.file), args.integer_flows, args.limit, args.cut_seconds, args.lazy,
                                  tuple(args.whole), args.dump)), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

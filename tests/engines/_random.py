"""Seeded random small instances shared by the engine tests (all modes, combines, F1/F2/F3)."""

from __future__ import annotations

from mocct_smt import Instance
from mocct_smt.generate import F1, generate_instance

# F2 and F3 of the paper need 4 and 6 objects; these keep their form (a count
# of tagged objects plus a site count; strict chains of site counts) with
# constants scaled to 3 objects, so that exact search stays fast.
F2_SMALL = "count(o. pink(o) & at(o, G1)) >= 1 & num(G1) == 2"
F3_SMALL = "0 < num(G2) < num(G1) & num(G3) == num(G1) - num(G2) - 1"

MODES = ("both", "single-only", "pair-only")
COMBINES = ("max", "sum")
FORMS = ("F1", "F2", "F3")


def random_instance(i: int) -> Instance:
    """The ``i``-th seeded instance: combine, mode and goal form cycle with ``i``."""
    combine = COMBINES[i % 2]
    mode = MODES[(i // 2) % 3]
    form = FORMS[(i // 6) % 3]
    if form == "F1":
        data = generate_instance(3, 2, seed=i, side=200, mode=mode, combine=combine, goal=F1, tags=["pink", "yellow"])
    elif form == "F2":
        data = generate_instance(3, 2, seed=i, side=200, mode=mode, combine=combine, goal=F2_SMALL, tags=["pink", "yellow"])
    else:
        data = generate_instance(3, 2, seed=i, side=200, goals=3, goal_at="random", mode=mode, combine=combine, goal=F3_SMALL)
    # a solo capacity of 2 on odd seeds lets single robots tow merged bundles too
    if i % 4 == 1:
        data["capacity"] = {"solo": 2, "pair": 3}
    return Instance.from_dict(data, source=f"<random {i}>")


def routing_instance(customers: int, robots: int, seed: int = 0) -> Instance:
    """A routing-shaped instance: one depot, ``customers`` objects of mass 1, robots at the depot, single-only, sum, an integer distance matrix."""
    import math
    import random

    rng = random.Random(seed)
    pts = [(50.0, 50.0)] + [(rng.uniform(0, 100), rng.uniform(0, 100)) for _ in range(customers)]
    matrix = [[round(math.dist(a, b)) for b in pts] for a in pts]
    names = ["D"] + [f"o{i}" for i in range(1, customers + 1)]
    data = {
        "name": f"routing-{customers}-{robots}",
        "mode": "single-only",
        "combine": "sum",
        "capacity": {"solo": customers, "pair": customers},
        "distances": {"sites": names, "matrix": matrix},
        "goals": [{"id": "D"}],
        "objects": [{"id": f"o{i}", "mass": 1} for i in range(1, customers + 1)],
        "robots": [{"id": f"r{j}", "at": "D"} for j in range(1, robots + 1)],
        "goal": "forall o. at(o, D)",
    }
    return Instance.from_dict(data, source=f"<routing {customers}x{robots}>")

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

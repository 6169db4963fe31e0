"""Random tiny instances mixing every feature the smt engine's bounds must survive.

Shared by ``tests/engines/test_smt_review.py`` (a ``--runslow`` property test)
and ``bench/fuzz_smt.py`` (a longer differential run against ``exact``).
"""

from __future__ import annotations

import random
from typing import Any

from mocct_smt import Instance
from mocct_smt.generate import generate_instance

#: goal formulas over objects tagged pink/yellow and goals G1..G3 (2 or 3 goals)
GOALS_ONE = [
    "forall o. pink(o) -> at(o, G1)",
    "forall o. at(o, G1)",
    "count(o. pink(o) & at(o, G1)) >= 1 & num(G1) == 2",
    "num(G1) >= 2",
    "mass(G1) >= 2",
    "exists o. yellow(o) & at(o, G1)",
    "!(exists o. pink(o) & !at(o, G1))",
]
GOALS_MANY = [
    "forall o. pink(o) -> (at(o, G1) | at(o, G2))",
    "0 < num(G2) < num(G1)",
    "num(G1) == 2 | num(G2) == 2",
    "forall o. (pink(o) -> at(o, G1)) & (yellow(o) -> at(o, G2))",
    "mass(G1) >= 1 & mass(G2) >= 1",
    "num(G1) + num(G2) >= 3",
]


def fuzz_data(i: int, roads: bool = False) -> dict[str, Any]:
    """The ``i``-th random instance as a mapping (seeded by ``i``); ``roads``: with a distances matrix."""
    rng = random.Random(91_000 + i + (500_000 if roads else 0))
    n = rng.choice([3, 3, 4, 4, 5])
    mode = rng.choice(["both", "both", "single-only", "pair-only"])
    m = rng.choice([2, 2, 3]) if mode != "pair-only" else 2
    goals = rng.choice([1, 1, 2, 3])
    data: dict[str, Any] = generate_instance(
        n, m, seed=i, side=rng.choice([100.0, 200.0, 300.0]), goals=goals,
        goal_at=rng.choice(["center", "random"]), mode=mode, combine=rng.choice(["max", "sum"]),
        tags=["pink", "yellow"],
    )
    data["goal"] = rng.choice(GOALS_ONE if goals == 1 else GOALS_ONE + GOALS_MANY if goals >= 2 else GOALS_ONE)
    data["capacity"] = {"solo": rng.choice([1, 1, 2, 1.5, 0.5]), "pair": rng.choice([1, 2, 3, 3, 3.5, 5])}
    if rng.random() < 0.35:
        for o in data["objects"]:
            o["mass"] = rng.choice([1, 1, 1.2, 1.5, 0.5, 2])
    if rng.random() < 0.4:
        data["costs"] = {"hook": rng.choice([0, 10, 30.5]), "dock": rng.choice([0, 15, 0.3]),
                         "split": rng.choice([0, 5, 40])}
    if rng.random() < 0.25:
        data["skim_radius"] = rng.choice([0, 30, 80, 150, 400])
    if rng.random() < 0.3:
        for r in data["robots"]:
            if rng.random() < 0.5:
                r["tail_length"] = rng.choice([0, 50, 120, 300])
    if rng.random() < 0.25:
        for r in data["robots"]:
            if rng.random() < 0.5:
                r["solo_capacity"] = rng.choice([0.5, 1, 2, 3])
    # robots start on a site (a goal or object), off the goal, or docked
    if mode != "pair-only":
        if rng.random() < 0.3:
            r0 = data["robots"][0]
            r0["at"] = rng.choice(["G1", data["objects"][0]["id"], [rng.uniform(0, 300), rng.uniform(0, 300)]])
        if m >= 2 and mode == "both" and rng.random() < 0.3:
            a, b = data["robots"][0], data["robots"][1]
            b["at"] = a["at"]
            data["pairs"] = [[a["id"], b["id"]]]
    if rng.random() < 0.25:
        data["horizon"] = rng.choice([1, 2, max(1, n - 1)])
    if roads:
        _add_roads(data, rng)
    return data


def _add_roads(data: dict[str, Any], rng: random.Random) -> None:
    """Travel costs from a road matrix: detours (up to 1.6 × Euclidean), some missing roads,
    coordinates kept (so pairs still skim, with perimeters from coordinates) or dropped."""
    sites = [o["id"] for o in data["objects"]] + [g["id"] for g in data["goals"]]
    at = {o["id"]: o["at"] for o in data["objects"]} | {g["id"]: g["at"] for g in data["goals"]}
    k = len(sites)
    matrix: list[list[float | None]] = [[0.0] * k for _ in range(k)]
    for a in range(k):
        for b in range(a + 1, k):
            (xa, ya), (xb, yb) = at[sites[a]], at[sites[b]]
            d = ((xa - xb) ** 2 + (ya - yb) ** 2) ** 0.5
            v = None if rng.random() < 0.2 else round(d * rng.uniform(1.0, 1.6), 1)
            matrix[a][b] = matrix[b][a] = v
    data["distances"] = {"sites": sites, "matrix": matrix}
    for r in data["robots"]:
        if not isinstance(r["at"], str):
            r["at"] = rng.choice(sites)
    if rng.random() < 0.5:  # no coordinates: no skimming
        for item in (*data["objects"], *data["goals"]):
            del item["at"]
        data.pop("skim_radius", None)
    if "pairs" in data:  # docked robots must share their start
        a, b = data["pairs"][0]
        ra = next(r for r in data["robots"] if r["id"] == a)
        rb = next(r for r in data["robots"] if r["id"] == b)
        rb["at"] = ra["at"]


def fuzz_instance(i: int, roads: bool = False) -> Instance:
    """The ``i``-th random instance (``roads``: travel costs from a matrix)."""
    return Instance.from_dict(fuzz_data(i, roads), source=f"<fuzz {i}{' roads' if roads else ''}>")

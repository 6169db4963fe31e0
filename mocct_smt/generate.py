"""Random instances in the setting of the paper's Section 6.1, and the cooperative lab family.

:func:`generate_instance`: a square open arena (default 300 × 300 cm), ``n``
objects of mass 1 placed uniformly at random, one goal (by default at the
centre), ``m`` robots starting at the goal, C1 = 1, C2 = 3, L = 100, and the
goal F1. :func:`cooperative_instance` (``generate --family cooperative``):
objects in clusters within the tails' reach, some too heavy for one robot.
The same seed gives the same instance, byte for byte.

:func:`fuzz_data` and :func:`fuzz_instance` give tiny random instances that mix
every feature (goals with counts and masses, overheads, radii, docked starts,
short horizons, road matrices): the differential tests of the smt engine and
``bench/fuzz_smt.py`` run on them.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import yaml

from .errors import UsageError
from .limits import MAX_LENGTH, MAX_MASS, MAX_OBJECTS, MAX_ROBOTS, MAX_SITES

if TYPE_CHECKING:
    from .model import Instance

__all__ = ["F1", "F2", "F3", "cooperative_instance", "fuzz_data", "fuzz_instance", "generate_instance", "instance_to_yaml"]

F1 = "forall o. pink(o) & cylinder(o) -> at(o, G1)"
F2 = "count(o. pink(o) & at(o, G1)) >= 2 & num(G1) == 4"
F3 = "0 < num(G2) < num(G1) & num(G3) == num(G1) + num(G2)"


def generate_instance(
    objects: int,
    robots: int = 2,
    seed: int = 0,
    *,
    side: float = 300.0,
    goals: int = 1,
    goal_at: str = "center",
    solo_capacity: float = 1,
    pair_capacity: float = 3,
    tail_length: float = 100,
    mode: str = "both",
    combine: str = "max",
    goal: str | None = None,
    tags: Sequence[str] | None = None,
    name: str | None = None,
    decimals: int = 1,
) -> dict[str, Any]:
    """A random instance as a mapping ready for :meth:`Instance.from_dict`.

    Parameters
    ----------
    objects, robots
        Numbers of objects (n) and robots (m).
    seed
        Seed of the random layout (numpy's PCG64).
    side
        Side of the square arena, in cm.
    goals
        Number of goals (G1, G2, ...).
    goal_at
        ``"center"`` puts G1 at the arena's centre (other goals at random);
        ``"random"`` puts every goal at random.
    solo_capacity, pair_capacity, tail_length
        C1, C2 and L.
    mode, combine
        As in the instance file.
    goal
        The goal formula; default F1 (every pink cylinder at G1).
    tags
        When given, each object gets one tag drawn uniformly from this list
        (plus ``cylinder``); otherwise every object is a pink cylinder.
    name
        The instance name; default ``rand-n{objects}-m{robots}-s{seed}``.
    decimals
        Coordinates are rounded to this many decimals.

    Returns
    -------
    dict
    """
    _check_options(objects, robots, goals, side, solo_capacity, pair_capacity, tail_length, goal_at)
    rng = np.random.default_rng(seed)
    goal_list, object_list = _layout(rng, objects, goals, side, goal_at, tags, decimals)
    data: dict[str, Any] = {
        "name": name or f"rand-n{objects}-m{robots}-s{seed}",
        "mode": mode,
        "combine": combine,
        "horizon": "auto",
        "tail_length": tail_length,
        "capacity": {"solo": solo_capacity, "pair": pair_capacity},
        "goals": goal_list,
        "robots": [{"id": f"r{j + 1}", "at": "G1"} for j in range(robots)],
        "objects": object_list,
        "goal": goal or F1,
    }
    if mode == "pair-only":
        data["pairs"] = [[f"r{j + 1}", f"r{j + 2}"] for j in range(0, robots - 1, 2)]
    if tags:
        data["tags"] = sorted({*tags, "cylinder", "pink"})
    return data


def _check_options(
    objects: int,
    robots: int,
    goals: int,
    side: float,
    solo_capacity: float,
    pair_capacity: float,
    tail_length: float,
    goal_at: str,
) -> None:
    """The sizes and numbers within :mod:`mocct_smt.limits`, and a known ``goal_at``: a UsageError otherwise."""
    for flag, count, top in (
        ("--objects", objects, MAX_OBJECTS),
        ("--robots", robots, MAX_ROBOTS),
        ("--goals", goals, MAX_OBJECTS),
    ):
        if not 1 <= count <= top:
            raise UsageError(f"{flag} must be a whole number from 1 to {top}, got {count}")
    if objects + goals > MAX_SITES:
        raise UsageError(f"--objects plus --goals must be at most {MAX_SITES} sites, got {objects + goals}")
    if not 0 < side <= MAX_LENGTH:
        # larger arenas let path lengths overflow; the loader refuses such coordinates
        raise UsageError(f"--side must be positive and at most {MAX_LENGTH:.0e}, got {side:g}")
    for flag, value, top in (
        ("--solo-capacity", solo_capacity, MAX_MASS),
        ("--pair-capacity", pair_capacity, MAX_MASS),
        ("--tail-length", tail_length, MAX_LENGTH),
    ):
        if not 0 <= value <= top:
            raise UsageError(f"{flag} must be from 0 to {top:.0e}, got {value:g}")
    if goal_at not in ("center", "random"):
        raise UsageError("--goal-at must be 'center' or 'random'")


def _layout(
    rng: np.random.Generator,
    objects: int,
    goals: int,
    side: float,
    goal_at: str,
    tags: Sequence[str] | None,
    decimals: int,
) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """The goals (G1 at the centre with ``goal_at='center'``), then the objects, at random points of the arena."""

    def point() -> list[float]:
        """A random point of the arena, rounded."""
        xy = rng.uniform(0.0, side, size=2)
        return [round(float(xy[0]), decimals), round(float(xy[1]), decimals)]

    goal_list = []
    for k in range(goals):
        at = [side / 2, side / 2] if (k == 0 and goal_at == "center") else point()
        goal_list.append({"id": f"G{k + 1}", "at": at})
    object_list = []
    for i in range(objects):
        obj_tags = ["pink", "cylinder"] if not tags else [str(rng.choice(list(tags))), "cylinder"]
        object_list.append({"id": f"o{i + 1}", "at": point(), "mass": 1, "tags": obj_tags})
    return goal_list, object_list


def instance_to_yaml(data: dict[str, Any], comment: str | None = None) -> str:
    """Deterministic YAML text for an instance mapping (flow style for short items)."""
    lines: list[str] = []
    if comment:
        lines += [f"# {c}" for c in comment.splitlines()]
    for key, value in data.items():
        if isinstance(value, list) and value and isinstance(value[0], dict):
            lines.append(f"{key}:")
            for item in value:
                lines.append("  - " + _flow(item))
        else:
            lines.append(f"{key}: {_flow(value)}")
    return "\n".join(lines) + "\n"


def _flow(value: Any) -> str:
    return yaml.safe_dump(value, default_flow_style=True, width=10_000, sort_keys=False).strip().removesuffix("...").strip()


# ---------------------------------------------------------------------- fuzzing

#: goal formulas over objects tagged pink/yellow and goals G1..G3 (2 or 3 goals)
FUZZ_GOALS_ONE = [
    "forall o. pink(o) -> at(o, G1)",
    "forall o. at(o, G1)",
    "count(o. pink(o) & at(o, G1)) >= 1 & num(G1) == 2",
    "num(G1) >= 2",
    "mass(G1) >= 2",
    "exists o. yellow(o) & at(o, G1)",
    "!(exists o. pink(o) & !at(o, G1))",
]
FUZZ_GOALS_MANY = [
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
    data["goal"] = rng.choice(FUZZ_GOALS_ONE if goals == 1 else FUZZ_GOALS_ONE + FUZZ_GOALS_MANY if goals >= 2 else FUZZ_GOALS_ONE)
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
    from .model import Instance

    return Instance.from_dict(fuzz_data(i, roads), source=f"<fuzz {i}{' roads' if roads else ''}>")


# ---------------------------------------------------------------------- cooperative


def cooperative_instance(
    objects: int,
    robots: int = 2,
    seed: int = 0,
    *,
    side: float = 600.0,
    clusters: int | None = None,
    radius: float = 45.0,
    tail_length: float = 100.0,
    heavy: float = 0.2,
    light: float = 0.1,
    robots_at: str = "goal",
    goals: int = 1,
    combine: str = "max",
    decimals: int = 1,
    name: str | None = None,
) -> dict[str, Any]:
    """A lab-scale cooperative instance: clustered objects, some of which only a pair can tow.

    ``clusters`` centres are drawn in a ``side`` × ``side`` arena (at least
    ``radius`` from its border); the objects are handed to the centres in
    turn and placed uniformly in the disc of ``radius`` around theirs. A
    share ``heavy`` of the objects has mass 2 (above C1 = 1: only a docked
    pair, C2 = 3, moves them), a share ``light`` mass 0.5, the rest mass 1.
    G1 is the arena's centre, further goals are random; the goal sends every
    object to a goal site (``forall o. at(o, G1)`` with one goal). Robots
    start at G1 (``robots_at="goal"``) or at random points
    (``robots_at="spread"``); mode ``both``.

    Parameters
    ----------
    objects, robots
        Numbers of objects and robots.
    seed
        Seed of the layout (numpy's PCG64): the same arguments give the same instance.
    side
        Side of the arena.
    clusters
        Number of cluster centres (default ``max(1, objects // 5)``).
    radius
        Radius of a cluster; against ``tail_length`` it decides how much a pair can skim at once.
    tail_length
        Every robot's tail length L (a pair's reach).
    heavy, light
        Shares of the objects of mass 2 and of mass 0.5 (rounded to whole objects).
    robots_at
        ``"goal"`` or ``"spread"``.
    goals
        Number of goal sites.
    combine
        ``"max"`` or ``"sum"``.
    decimals
        Coordinates are rounded to this many decimals.
    name
        Default ``coop-n{objects}-m{robots}-s{seed}-{combine}``.

    Returns
    -------
    dict
        A mapping ready for :meth:`Instance.from_dict`.
    """
    k = max(1, objects // 5) if clusters is None else clusters
    _check_options(objects, robots, goals, side, 1, 3, tail_length, "center")
    if not 1 <= k <= objects:
        raise UsageError(f"--clusters must be a whole number from 1 to --objects ({objects}), got {k}")
    if not 0 <= radius <= side / 2:
        raise UsageError(f"--cluster-radius must be from 0 to half the arena's side ({side / 2:g}), got {radius:g}")
    if min(heavy, light) < 0 or heavy + light > 1:
        raise UsageError(f"--heavy plus --light must be at most 1, got {heavy:g} and {light:g}")
    if robots_at not in ("goal", "spread"):
        raise UsageError("--robots-at must be 'goal' or 'spread'")
    rng = np.random.default_rng(seed)
    centres = rng.uniform(radius, side - radius, size=(k, 2))
    masses: list[float] = [1.0] * objects
    order = rng.permutation(objects)
    n_heavy, n_light = round(heavy * objects), round(light * objects)
    for i in order[:n_heavy]:
        masses[int(i)] = 2.0
    for i in order[n_heavy : n_heavy + n_light]:
        masses[int(i)] = 0.5
    object_list = []
    for i in range(objects):
        angle, rho = rng.uniform(0.0, 2 * np.pi), radius * np.sqrt(rng.uniform(0.0, 1.0))
        cx, cy = centres[i % k]
        at = [round(float(cx + rho * np.cos(angle)), decimals), round(float(cy + rho * np.sin(angle)), decimals)]
        mass: float | int = int(masses[i]) if masses[i].is_integer() else masses[i]
        object_list.append({"id": f"o{i + 1}", "at": at, "mass": mass})
    goal_list = [{"id": "G1", "at": [side / 2, side / 2]}]
    for g in range(1, goals):
        xy = rng.uniform(0.0, side, size=2)
        goal_list.append({"id": f"G{g + 1}", "at": [round(float(xy[0]), decimals), round(float(xy[1]), decimals)]})
    robot_list: list[dict[str, Any]] = []
    for j in range(robots):
        if robots_at == "goal":
            robot_list.append({"id": f"r{j + 1}", "at": "G1"})
        else:
            xy = rng.uniform(0.0, side, size=2)
            robot_list.append({"id": f"r{j + 1}", "at": [round(float(xy[0]), decimals), round(float(xy[1]), decimals)]})
    goal = " | ".join(f"at(o, {g['id']})" for g in goal_list)
    return {
        "name": name or f"coop-n{objects}-m{robots}-s{seed}-{combine}",
        "mode": "both",
        "combine": combine,
        "horizon": "auto",
        "tail_length": tail_length,
        "capacity": {"solo": 1, "pair": 3},
        "goals": goal_list,
        "robots": robot_list,
        "objects": object_list,
        "goal": f"forall o. {goal}" if goals == 1 else f"forall o. ({goal})",
    }

"""Random instances in the setting of the paper's Section 6.1.

A square open arena (default 300 × 300 cm), ``n`` objects of mass 1 placed
uniformly at random, one goal (by default at the centre), ``m`` robots starting
at the goal, C1 = 1, C2 = 3, L = 100, and the goal F1. The same seed gives the
same instance, byte for byte.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import yaml

from .errors import UsageError
from .limits import MAX_LENGTH, MAX_MASS, MAX_OBJECTS, MAX_ROBOTS, MAX_SITES

__all__ = ["F1", "F2", "F3", "generate_instance", "instance_to_yaml"]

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
    rng = np.random.default_rng(seed)

    def point() -> list[float]:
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

"""The MOCCT instance: sites, distances, robots, objects, capacities and the goal.

An :class:`Instance` is built once, validated once (SPEC Section 1) and never
changed afterwards. Everything the engines need is precomputed here or cached
on first use: the site list, the distance closure, reaches, hull perimeters.

Sites are numbered in one fixed order — objects (in file order), then goals,
then the start sites of robots given by coordinates — and every engine works on
those integer indices; ids appear again only in plans.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from enum import Enum
from functools import cached_property
from itertools import combinations
from pathlib import Path
from typing import Any

import networkx as nx
import yaml

from .errors import InstanceError
from .goals import (
    GoalError,
    GoalSyntaxError,
    GoalVocabulary,
    Node,
    compile_goal,
    parse_goal,
)

__all__ = [
    "Combine",
    "Costs",
    "Instance",
    "Mode",
    "ObjectSpec",
    "RobotSpec",
    "SiteKind",
    "convex_hull",
    "hull_perimeter",
    "load_instance",
]

IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_-]*\Z")
INF = math.inf


class Mode(Enum):
    """Which units may act (paper, Section 6.2.3)."""

    BOTH = "both"
    SINGLE_ONLY = "single-only"
    PAIR_ONLY = "pair-only"

    @property
    def allows_solo(self) -> bool:
        return self is not Mode.PAIR_ONLY

    @property
    def allows_pairs(self) -> bool:
        return self is not Mode.SINGLE_ONLY


class Combine(Enum):
    """How the path lengths of the robots acting in one step make its cost."""

    MAX = "max"
    SUM = "sum"


class SiteKind(Enum):
    OBJECT = "object"
    GOAL = "goal"
    ROBOT_START = "robot"


@dataclass(frozen=True, slots=True)
class Costs:
    """Constant overheads added to a robot's path, in distance units."""

    hook: float = 0.0
    dock: float = 0.0
    split: float = 0.0


@dataclass(frozen=True, slots=True)
class ObjectSpec:
    id: str
    site: int
    mass: float
    tags: frozenset[str]


@dataclass(frozen=True, slots=True)
class RobotSpec:
    id: str
    start: int
    tail_length: float
    solo_capacity: float


def convex_hull(points: Sequence[tuple[float, float]]) -> list[tuple[float, float]]:
    """Vertices of the convex hull of ``points``, counter-clockwise.

    Andrew's monotone chain; exact for degenerate inputs, where scipy's Qhull
    refuses: one vertex for coincident points, two for collinear points.
    """
    pts = sorted({(float(x), float(y)) for x, y in points})
    if len(pts) <= 2:
        return pts

    def cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[tuple[float, float]] = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list[tuple[float, float]] = []
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def hull_perimeter(points: Sequence[tuple[float, float]]) -> float:
    """Perimeter of the convex hull of ``points``.

    0 for one point (or coincident points), twice the extent for collinear
    points (the hull is then a segment, walked there and back).

    Parameters
    ----------
    points
        The points, in any order; duplicates allowed.

    Returns
    -------
    float
        The hull's perimeter.
    """
    hull = convex_hull(points)
    if len(hull) <= 1:
        return 0.0
    return sum(math.dist(hull[i], hull[(i + 1) % len(hull)]) for i in range(len(hull)))


@dataclass(frozen=True)
class Instance:
    """A validated, immutable MOCCT instance (SPEC Section 1).

    Build it with :func:`load_instance` or :meth:`Instance.from_dict`; change
    it only through :meth:`replace`, which validates again.

    Attributes
    ----------
    name
        The instance name (defaults to the file stem).
    mode, combine
        The unit mode and the step-cost combination.
    horizon
        The maximum number of steps (``auto`` resolved to the number of objects).
    site_ids, site_kinds, coords
        The sites in index order, their kinds, and their coordinates (``None``
        when the instance gives travel costs and no coordinates).
    dist
        ``dist[i][j]``: shortest travel cost from site ``i`` to site ``j``
        (``inf`` where no path joins them).
    objects, goal_sites, robots
        Objects with their initial site, goal site indices, robots.
    pair_capacity
        C2, the mass a pair tows.
    skim_radius
        The pair gathering radius, or ``None`` for the pair's shorter tail.
    costs
        Constant overheads (hook, dock, split).
    initial_partner
        ``initial_partner[r]`` is the robot docked to ``r`` at the start (``r``
        itself when solo).
    goal_text, goal
        The goal formula as written and as a parsed AST.
    tags
        Every tag the goal may name.
    source
        Where the instance came from, for error messages.
    """

    name: str
    mode: Mode
    combine: Combine
    horizon: int
    horizon_auto: bool
    site_ids: tuple[str, ...]
    site_kinds: tuple[SiteKind, ...]
    coords: tuple[tuple[float, float], ...] | None
    dist: tuple[tuple[float, ...], ...]
    objects: tuple[ObjectSpec, ...]
    goal_sites: tuple[int, ...]
    robots: tuple[RobotSpec, ...]
    pair_capacity: float
    skim_radius: float | None
    costs: Costs
    initial_partner: tuple[int, ...]
    goal_text: str
    goal: Node = field(compare=False)
    tags: frozenset[str]
    source: str = field(default="<dict>", compare=False)

    def __post_init__(self) -> None:
        err = self._invariant_error()
        if err is not None:
            raise InstanceError(self.source, err[0], err[1])

    def _invariant_error(self) -> tuple[str, str] | None:
        n_sites = len(self.site_ids)
        if self.horizon < 1:
            return "horizon", "must be a positive integer"
        if len(self.dist) != n_sites or any(len(row) != n_sites for row in self.dist):
            return "distances", "matrix does not match the sites"
        partner = self.initial_partner
        for r, p in enumerate(partner):
            if partner[p] != r:
                return "pairs", f"robot {self.robots[r].id} is paired inconsistently"
            if p != r and self.dist[self.robots[r].start][self.robots[p].start] != 0:
                return "pairs", (
                    f"robots {self.robots[r].id} and {self.robots[p].id} are docked at the "
                    "start but do not share a position"
                )
        if self.mode is Mode.PAIR_ONLY:
            for r, p in enumerate(partner):
                if p == r:
                    return "pairs", (
                        f"robot {self.robots[r].id} is in no pair; in pair-only mode every "
                        "robot starts in exactly one pair"
                    )
        return None

    # ------------------------------------------------------------------ construction

    @classmethod
    def from_dict(
        cls,
        data: Mapping[str, Any],
        *,
        source: str = "<dict>",
        lines: Mapping[str, int] | None = None,
        name: str | None = None,
    ) -> Instance:
        """Build and validate an instance from its file contents.

        Parameters
        ----------
        data
            The parsed YAML/JSON mapping of SPEC Section 1.
        source
            The file name used in error messages.
        lines
            Optional map from field path (``"objects[2].mass"``) to its line
            in the file, for error messages.
        name
            The default name (the file stem) when ``data`` has none.

        Returns
        -------
        Instance

        Raises
        ------
        InstanceError
            Naming the file, the field (and line) and the rule broken.
        """
        return _Builder(data, source, lines or {}, name).build()

    def replace(self, **changes: Any) -> Instance:
        """A copy with some fields changed, validated again."""
        return dataclasses.replace(self, **changes)

    def with_overrides(
        self,
        *,
        mode: Mode | str | None = None,
        combine: Combine | str | None = None,
        horizon: int | str | None = None,
    ) -> Instance:
        """A copy with the command line's ``--mode``, ``--combine``, ``--horizon``.

        Switching to ``pair-only`` pairs the robots that start solo in file
        order (first with second, ...), as the loader does when ``pairs`` is
        absent; an odd robot out is refused.
        """
        changes: dict[str, Any] = {}
        if combine is not None:
            changes["combine"] = Combine(combine)
        if horizon is not None:
            if horizon == "auto":
                changes["horizon"], changes["horizon_auto"] = len(self.objects), True
            else:
                h = int(horizon)
                if h < 1:
                    raise InstanceError(self.source, "horizon", "must be a positive integer")
                changes["horizon"], changes["horizon_auto"] = h, False
        if mode is not None:
            new_mode = Mode(mode)
            changes["mode"] = new_mode
            if new_mode is Mode.PAIR_ONLY:
                partner = list(self.initial_partner)
                solo = [r for r, p in enumerate(partner) if p == r]
                for a, b in zip(solo[::2], solo[1::2], strict=False):
                    partner[a], partner[b] = b, a
                changes["initial_partner"] = tuple(partner)
        return self.replace(**changes) if changes else self

    # ------------------------------------------------------------------ derived data

    @property
    def n_objects(self) -> int:
        return len(self.objects)

    @property
    def n_robots(self) -> int:
        return len(self.robots)

    @property
    def n_sites(self) -> int:
        return len(self.site_ids)

    @cached_property
    def site_index(self) -> dict[str, int]:
        """Site id to site index."""
        return {s: i for i, s in enumerate(self.site_ids)}

    @cached_property
    def robot_index(self) -> dict[str, int]:
        """Robot id to robot index."""
        return {r.id: i for i, r in enumerate(self.robots)}

    @cached_property
    def object_index(self) -> dict[str, int]:
        """Object id to object index."""
        return {o.id: i for i, o in enumerate(self.objects)}

    @cached_property
    def bundle_sites(self) -> tuple[int, ...]:
        """Sites that may hold bundles: object and goal sites (destinations)."""
        return tuple(
            i for i, k in enumerate(self.site_kinds) if k is not SiteKind.ROBOT_START
        )

    @cached_property
    def masses(self) -> tuple[float, ...]:
        return tuple(o.mass for o in self.objects)

    def reach(self, r: int, q: int) -> float:
        """The gathering radius of the pair ``{r, q}`` (SPEC Section 3)."""
        if self.skim_radius is not None:
            return self.skim_radius
        return min(self.robots[r].tail_length, self.robots[q].tail_length)

    @property
    def can_skim(self) -> bool:
        """Whether a pair may gather more than one site (needs coordinates)."""
        return self.coords is not None

    def perimeter(self, sites: Sequence[int]) -> float:
        """g(S): the hull perimeter of the sites of a skim set."""
        if len(sites) <= 1:
            return 0.0
        key = tuple(sorted(sites))
        cache = self._perimeter_cache
        value = cache.get(key)
        if value is None:
            if self.coords is None:
                raise InstanceError(
                    self.source, "skim_radius", "skimming more than one site needs coordinates"
                )
            value = hull_perimeter([self.coords[s] for s in key])
            cache[key] = value
        return value

    @cached_property
    def _perimeter_cache(self) -> dict[tuple[int, ...], float]:
        return {}

    @cached_property
    def goal_vocabulary(self) -> GoalVocabulary:
        return _vocabulary(self.objects, self.site_ids, self.site_kinds, self.tags)

    @cached_property
    def goal_uses_mass(self) -> bool:
        """Whether the goal mentions ``mass(...)``: real arithmetic, not only integers."""
        from .goals import Op

        stack = [self.goal]
        while stack:
            node = stack.pop()
            if node.op is Op.MASS:
                return True
            stack.extend(node.args)
        return False

    @cached_property
    def goal_test(self) -> Any:
        """A fast test of the goal on a tuple of object site indices."""
        return compile_goal(
            self.goal,
            [o.id for o in self.objects],
            list(self.site_ids),
            {o.id: o.tags for o in self.objects},
            {o.id: o.mass for o in self.objects},
        )

    def describe(self) -> str:
        """A one-line summary for logs."""
        return (
            f"{self.name}: {self.n_objects} objects, {self.n_robots} robots, "
            f"{len(self.goal_sites)} goals, mode {self.mode.value}, combine "
            f"{self.combine.value}, horizon {self.horizon}"
        )


def _vocabulary(
    objects: Sequence[ObjectSpec],
    site_ids: Sequence[str],
    kinds: Sequence[SiteKind],
    tags: frozenset[str],
) -> GoalVocabulary:
    return GoalVocabulary(
        objects=tuple(o.id for o in objects),
        sites=tuple(s for s, k in zip(site_ids, kinds, strict=True) if k is not SiteKind.ROBOT_START),
        tags=tags,
    )


# ---------------------------------------------------------------------- loading


def _json_instance(text: str, source: str) -> Any:
    """``text`` read as JSON (duplicate keys refused), or ``None`` if it is not JSON."""
    import json

    def pairs(items: list[tuple[str, Any]]) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for k, v in items:
            if k in out:
                raise InstanceError(source, k, "given twice")
            out[k] = v
        return out

    try:
        return json.loads(text, object_pairs_hook=pairs)
    except json.JSONDecodeError:
        return None


def _compose(text: str, source: str) -> tuple[Any, dict[str, int]]:
    """Parse YAML and remember the line of every field path."""
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError as exc:
        if text.lstrip().startswith("{"):
            # JSON that YAML refuses (tabs for indentation): read it as JSON,
            # without line numbers in later messages
            data = _json_instance(text, source)
            if data is not None:
                return data, {}
        mark = getattr(exc, "problem_mark", None)
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        for token, words in (("'<scalar>'", "a value"), ("'<block end>'", "the end of a block")):
            problem = problem.replace(token, words)
        line = mark.line + 1 if mark is not None else None
        raise InstanceError(source, "", f"malformed YAML: {problem}", line) from None
    lines: dict[str, int] = {}
    if root is None:
        return None, lines

    def walk(node: yaml.Node, path: str) -> None:
        lines.setdefault(path, node.start_mark.line + 1)
        if isinstance(node, yaml.MappingNode):
            seen: dict[str, int] = {}
            for key, value in node.value:
                k = key.value if isinstance(key, yaml.ScalarNode) else "?"
                here = f"{path}.{k}" if path else str(k)
                if k in seen:
                    # YAML keeps the last silently: a file saying two things is refused
                    raise InstanceError(
                        source, here, f"given twice (lines {seen[k]} and {key.start_mark.line + 1})",
                        key.start_mark.line + 1,
                    )
                seen[k] = key.start_mark.line + 1
                walk(value, here)
                lines.setdefault(f"{path}.{k}" if path else str(k), key.start_mark.line + 1)
        elif isinstance(node, yaml.SequenceNode):
            for i, item in enumerate(node.value):
                walk(item, f"{path}[{i}]")

    try:
        walk(root, "")
    except RecursionError:
        raise InstanceError(source, "", "malformed YAML: an alias refers to itself") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:  # pragma: no cover - compose already parsed it
        raise InstanceError(source, "", f"malformed YAML: {exc}") from None
    return data, lines


def load_instance(
    path: str | Path,
    *,
    mode: Mode | str | None = None,
    combine: Combine | str | None = None,
    horizon: int | str | None = None,
) -> Instance:
    """Load and validate an instance file (YAML or JSON).

    Parameters
    ----------
    path
        The instance file.
    mode, combine, horizon
        Overrides of the file's values, as the command line's options.

    Returns
    -------
    Instance

    Raises
    ------
    InstanceError
        For a missing or unreadable file, malformed YAML, or any broken rule.
    """
    p = Path(path)
    source = str(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InstanceError(source, "", "no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InstanceError(source, "", f"cannot read the file ({exc.__class__.__name__})") from None
    data, lines = _compose(text, source)
    overrides: dict[str, Any] = {}
    if isinstance(data, dict):
        data = dict(data)
        if mode is not None:
            data["mode"] = Mode(mode).value
        if combine is not None:
            data["combine"] = Combine(combine).value
        if horizon is not None:
            overrides["horizon"] = horizon
    try:
        inst = Instance.from_dict(data, source=source, lines=lines, name=p.stem)
    except InstanceError as exc:
        given = [f"--mode {Mode(mode).value}"] if mode is not None else []
        given += [f"--combine {Combine(combine).value}"] if combine is not None else []
        if not given:
            raise
        # the rule may be broken by the override, not by the file: say so
        raise InstanceError(
            exc.source, exc.field, f"{exc.message} (with {' '.join(given)})", exc.line, exc.detail
        ) from None
    return inst.with_overrides(**overrides) if overrides else inst


class _Builder:
    """Turns the file's mapping into an :class:`Instance`, one rule at a time."""

    KNOWN_TOP = {
        "name", "mode", "combine", "horizon", "tail_length", "capacity", "skim_radius",
        "costs", "goals", "robots", "pairs", "objects", "distances", "goal", "tags",
    }

    def __init__(
        self, data: Any, source: str, lines: Mapping[str, int], name: str | None
    ) -> None:
        self.data = data
        self.source = source
        self.lines = lines
        self.default_name = name or "instance"

    def fail(self, fieldpath: str, message: str) -> InstanceError:
        line = self.lines.get(fieldpath)
        if line is None and fieldpath:
            # fall back to the nearest enclosing field the parser saw
            parent = fieldpath
            while line is None and parent:
                shorter = re.sub(r"(\.[^.\[]*|\[\d+\])$", "", parent)
                parent = "" if shorter == parent else shorter
                line = self.lines.get(parent) if parent else None
        return InstanceError(self.source, fieldpath, message, line)

    # -- scalar helpers

    def number(self, value: Any, fieldpath: str, *, positive: bool = False) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.fail(fieldpath, f"must be a number, got {value!r}")
        x = float(value)
        if not math.isfinite(x):
            raise self.fail(fieldpath, "must be finite")
        if positive and x <= 0:
            raise self.fail(fieldpath, f"must be > 0, got {value!r}")
        if x < 0:
            raise self.fail(fieldpath, f"must be >= 0, got {value!r}")
        return x

    def ident(self, value: Any, fieldpath: str) -> str:
        if not isinstance(value, str) or not IDENTIFIER.match(value):
            raise self.fail(fieldpath, f"must be an identifier [A-Za-z_][A-Za-z0-9_-]*, got {value!r}")
        return value

    def point(self, value: Any, fieldpath: str) -> tuple[float, float]:
        if (
            not isinstance(value, list)
            or len(value) != 2
            or any(isinstance(v, bool) or not isinstance(v, int | float) for v in value)
        ):
            raise self.fail(fieldpath, f"must be [x, y] coordinates, got {value!r}")
        x, y = float(value[0]), float(value[1])
        if not (math.isfinite(x) and math.isfinite(y)):
            raise self.fail(fieldpath, "coordinates must be finite")
        return (x, y)

    def listing(self, key: str) -> list[Any]:
        value = self.data.get(key)
        if value is None:
            raise self.fail(key, "is required")
        if not isinstance(value, list):
            raise self.fail(key, "must be a list")
        for i, item in enumerate(value):
            if not isinstance(item, dict):
                raise self.fail(f"{key}[{i}]", "must be a mapping")
        return value

    def enum(self, key: str, cls: type[Enum], default: Enum) -> Any:
        value = self.data.get(key, default.value)
        try:
            return cls(value)
        except ValueError:
            choices = " | ".join(str(m.value) for m in cls)
            raise self.fail(key, f"must be one of {choices}, got {value!r}") from None

    # -- the build

    def build(self) -> Instance:
        data = self.data
        if not isinstance(data, dict):
            raise self.fail("", "the instance must be a mapping of fields")
        for key in data:
            if key not in self.KNOWN_TOP:
                close = _closest(str(key), sorted(self.KNOWN_TOP))
                hint = f"; did you mean '{close}'?" if close else ""
                raise self.fail(str(key), f"unknown field{hint}")

        name = data.get("name", self.default_name)
        if not isinstance(name, str) or not name:
            raise self.fail("name", "must be a non-empty string")
        mode: Mode = self.enum("mode", Mode, Mode.BOTH)
        combine: Combine = self.enum("combine", Combine, Combine.MAX)
        tail_default = self.number(data.get("tail_length", 100), "tail_length")

        cap = data.get("capacity", {}) or {}
        if not isinstance(cap, dict):
            raise self.fail("capacity", "must be a mapping {solo: C1, pair: C2}")
        for key in cap:
            if key not in ("solo", "pair"):
                raise self.fail(f"capacity.{key}", "unknown field (solo | pair)")
        solo_cap = self.number(cap.get("solo", 1), "capacity.solo")
        pair_cap = self.number(cap.get("pair", 3), "capacity.pair")

        costs_raw = data.get("costs", {}) or {}
        if not isinstance(costs_raw, dict):
            raise self.fail("costs", "must be a mapping {hook, dock, split}")
        for key in costs_raw:
            if key not in ("hook", "dock", "split"):
                raise self.fail(f"costs.{key}", "unknown field (hook | dock | split)")
        costs = Costs(
            hook=self.number(costs_raw.get("hook", 0), "costs.hook"),
            dock=self.number(costs_raw.get("dock", 0), "costs.dock"),
            split=self.number(costs_raw.get("split", 0), "costs.split"),
        )

        skim_raw = data.get("skim_radius")
        skim_radius = None if skim_raw is None else self.number(skim_raw, "skim_radius")

        goals_raw = self.listing("goals")
        objects_raw = self.listing("objects")
        robots_raw = self.listing("robots")
        if not goals_raw:
            raise self.fail("goals", "needs at least one goal")
        if not robots_raw:
            raise self.fail("robots", "needs at least one robot")

        # ids: unique across objects, goals and robots
        seen: dict[str, str] = {}
        for key, items in (("objects", objects_raw), ("goals", goals_raw), ("robots", robots_raw)):
            for i, item in enumerate(items):
                fp = f"{key}[{i}].id"
                if "id" not in item:
                    raise self.fail(f"{key}[{i}]", "needs an id")
                ident = self.ident(item["id"], fp)
                if ident in seen:
                    raise self.fail(fp, f"duplicate id '{ident}' (already used in {seen[ident]})")
                seen[ident] = key
        for key, items, allowed in (
            ("objects", objects_raw, {"id", "at", "mass", "tags"}),
            ("goals", goals_raw, {"id", "at"}),
            ("robots", robots_raw, {"id", "at", "tail_length", "solo_capacity"}),
        ):
            for i, item in enumerate(items):
                for k in item:
                    if k not in allowed:
                        raise self.fail(
                            f"{key}[{i}].{k}", f"unknown field ({' | '.join(sorted(allowed))})"
                        )

        distances = data.get("distances")
        site_ids: list[str] = [o["id"] for o in objects_raw] + [g["id"] for g in goals_raw]
        kinds: list[SiteKind] = [SiteKind.OBJECT] * len(objects_raw) + [SiteKind.GOAL] * len(goals_raw)
        coords: list[tuple[float, float] | None] = []
        for key, items in (("objects", objects_raw), ("goals", goals_raw)):
            for i, item in enumerate(items):
                if "at" in item and item["at"] is not None:
                    coords.append(self.point(item["at"], f"{key}[{i}].at"))
                elif distances is None:
                    raise self.fail(f"{key}[{i}].at", "needs [x, y] coordinates (or give a distances matrix)")
                else:
                    coords.append(None)
        has_coords = all(c is not None for c in coords)
        if distances is not None and not has_coords and any(c is not None for c in coords):
            first = next(i for i, c in enumerate(coords) if c is None)
            raise self.fail(
                self._site_field(first, len(objects_raw)) + ".at",
                "either every object and goal has coordinates or none does",
            )

        # robots: start site, either a site id or coordinates (a new site)
        robot_start: list[int] = []
        robot_specs_raw: list[tuple[str, float, float]] = []
        object_goal_ids = {s: i for i, s in enumerate(site_ids)}
        for i, item in enumerate(robots_raw):
            fp = f"robots[{i}].at"
            at = item.get("at")
            if at is None:
                raise self.fail(fp, "is required: [x, y] or the id of a goal or object site")
            if isinstance(at, str):
                if at not in object_goal_ids:
                    close = _closest(at, list(object_goal_ids))
                    hint = f"; did you mean '{close}'?" if close else ""
                    raise self.fail(fp, f"unknown site '{at}'{hint}")
                robot_start.append(object_goal_ids[at])
            else:
                if distances is not None:
                    raise self.fail(fp, "with a distances matrix, robots start at a site id")
                coords.append(self.point(at, fp))
                site_ids.append(item["id"])
                kinds.append(SiteKind.ROBOT_START)
                robot_start.append(len(site_ids) - 1)
            tail = self.number(item.get("tail_length", tail_default), f"robots[{i}].tail_length")
            c1 = self.number(item.get("solo_capacity", solo_cap), f"robots[{i}].solo_capacity")
            robot_specs_raw.append((item["id"], tail, c1))

        objects: list[ObjectSpec] = []
        tags_known: set[str] = set()
        for i, item in enumerate(objects_raw):
            mass = self.number(item.get("mass", 1), f"objects[{i}].mass", positive=True)
            tags_raw = item.get("tags", []) or []
            if not isinstance(tags_raw, list):
                raise self.fail(f"objects[{i}].tags", "must be a list of tags")
            tags = frozenset(self.ident(t, f"objects[{i}].tags") for t in tags_raw)
            tags_known |= tags
            objects.append(ObjectSpec(item["id"], i, mass, tags))
        extra_tags = data.get("tags", []) or []
        if not isinstance(extra_tags, list):
            raise self.fail("tags", "must be a list of tags")
        tags_known |= {self.ident(t, "tags") for t in extra_tags}
        reserved = {"forall", "exists", "not", "and", "or", "true", "false", "at", "num", "mass", "count"}
        for t in sorted(tags_known & reserved):
            raise self.fail("tags", f"'{t}' is a keyword of the goal language, not a tag")

        n_sites = len(site_ids)
        final_coords: tuple[tuple[float, float], ...] | None = None
        if has_coords:
            final_coords = tuple(c for c in coords if c is not None)
            assert len(final_coords) == n_sites
        if distances is None:
            assert final_coords is not None
            dist = tuple(
                tuple(math.dist(final_coords[a], final_coords[b]) for b in range(n_sites))
                for a in range(n_sites)
            )
        else:
            dist = self.distance_closure(distances, site_ids)

        if skim_radius is not None and skim_radius > 0 and final_coords is None:
            raise self.fail(
                "skim_radius",
                "skimming (gathering more than one site) needs coordinates; give the sites "
                "'at' coordinates or set skim_radius: 0",
            )

        robots = tuple(
            RobotSpec(rid, robot_start[i], tail, c1)
            for i, (rid, tail, c1) in enumerate(robot_specs_raw)
        )
        partner = self.initial_pairs(robots, mode)
        horizon_raw = data.get("horizon", "auto")
        if horizon_raw == "auto":
            horizon, horizon_auto = max(1, len(objects)), True
        elif isinstance(horizon_raw, int) and not isinstance(horizon_raw, bool) and horizon_raw >= 1:
            horizon, horizon_auto = horizon_raw, False
        else:
            raise self.fail("horizon", f"must be 'auto' or a positive integer, got {horizon_raw!r}")

        goal_text = data.get("goal")
        if goal_text is not None and not isinstance(goal_text, str):
            raise self.fail("goal", f"must be a formula in a string (SPEC Section 4), got {goal_text!r}")
        if not isinstance(goal_text, str) or not goal_text.strip():
            raise self.fail("goal", "is required: a formula over the final state (SPEC Section 4)")
        vocab = _vocabulary(objects, site_ids, kinds, frozenset(tags_known))
        try:
            goal = parse_goal(goal_text, vocab)
        except GoalError as exc:
            detail = None
            if isinstance(exc, GoalSyntaxError):
                detail = str(exc).partition("\n")[2] or None
            raise InstanceError(
                self.source, "goal", exc.short.removeprefix("goal: "), self.lines.get("goal"), detail
            ) from None

        try:
            return Instance(
                name=name,
                mode=mode,
                combine=combine,
                horizon=horizon,
                horizon_auto=horizon_auto,
                site_ids=tuple(site_ids),
                site_kinds=tuple(kinds),
                coords=final_coords,
                dist=dist,
                objects=tuple(objects),
                goal_sites=tuple(i for i, k in enumerate(kinds) if k is SiteKind.GOAL),
                robots=robots,
                pair_capacity=pair_cap,
                skim_radius=skim_radius,
                costs=costs,
                initial_partner=partner,
                goal_text=goal_text,
                goal=goal,
                tags=frozenset(tags_known),
                source=self.source,
            )
        except InstanceError as exc:
            raise self.fail(exc.field, exc.message) from None

    def _site_field(self, site: int, n_objects: int) -> str:
        return f"objects[{site}]" if site < n_objects else f"goals[{site - n_objects}]"

    def distance_closure(self, distances: Any, site_ids: list[str]) -> tuple[tuple[float, ...], ...]:
        if not isinstance(distances, dict):
            raise self.fail("distances", "must be a mapping {sites: [...], matrix: [[...]]}")
        for key in distances:
            if key not in ("sites", "matrix"):
                raise self.fail(f"distances.{key}", "unknown field (sites | matrix)")
        listed = distances.get("sites")
        matrix = distances.get("matrix")
        if not isinstance(listed, list):
            raise self.fail("distances.sites", "must list every object and goal site once")
        known = set(site_ids)
        seen: set[str] = set()
        for i, s in enumerate(listed):
            fp = f"distances.sites[{i}]"
            if not isinstance(s, str) or s not in known:
                close = _closest(str(s), site_ids)
                hint = f"; did you mean '{close}'?" if close else ""
                raise self.fail(fp, f"unknown site {s!r}{hint}")
            if s in seen:
                raise self.fail(fp, f"site '{s}' is listed twice")
            seen.add(s)
        for s in site_ids:
            if s not in seen:
                raise self.fail(
                    "distances.sites",
                    f"site '{s}' is unreachable: it is missing from distances.sites, so no "
                    "travel cost reaches it (list every object and goal site once)",
                )
        k = len(listed)
        if not isinstance(matrix, list) or len(matrix) != k:
            raise self.fail("distances.matrix", f"must be a {k} x {k} matrix (one row per listed site)")
        graph = nx.DiGraph()
        graph.add_nodes_from(range(k))
        for i, row in enumerate(matrix):
            if not isinstance(row, list) or len(row) != k:
                raise self.fail(f"distances.matrix[{i}]", f"must have {k} entries")
            for j, v in enumerate(row):
                if v is None or i == j:
                    if i == j and v not in (None, 0, 0.0):
                        raise self.fail(f"distances.matrix[{i}]", f"the diagonal entry must be 0, got {v!r}")
                    continue
                w = self.number(v, f"distances.matrix[{i}]")
                graph.add_edge(i, j, weight=w)
        lengths = dict(nx.all_pairs_dijkstra_path_length(graph, weight="weight"))
        order = [listed.index(s) for s in site_ids]
        return tuple(
            tuple(float(lengths[a].get(b, INF)) for b in order) for a in order
        )

    def initial_pairs(self, robots: tuple[RobotSpec, ...], mode: Mode) -> tuple[int, ...]:
        index = {r.id: i for i, r in enumerate(robots)}
        partner = list(range(len(robots)))
        pairs = self.data.get("pairs")
        if pairs is None:
            if mode is Mode.PAIR_ONLY:
                if len(robots) % 2:
                    raise self.fail(
                        "robots",
                        f"pair-only mode needs every robot in one pair; robot {robots[-1].id} "
                        "is left unpaired (robots pair in file order when 'pairs' is absent)",
                    )
                for a in range(0, len(robots), 2):
                    partner[a], partner[a + 1] = a + 1, a
            return tuple(partner)
        if not isinstance(pairs, list):
            raise self.fail("pairs", "must be a list of [robot, robot] pairs")
        for i, pair in enumerate(pairs):
            fp = f"pairs[{i}]"
            if not isinstance(pair, list) or len(pair) != 2:
                raise self.fail(fp, f"must be a pair [robot, robot], got {pair!r}")
            for rid in pair:
                if rid not in index:
                    close = _closest(str(rid), list(index))
                    hint = f"; did you mean '{close}'?" if close else ""
                    raise self.fail(fp, f"unknown robot {rid!r}{hint}")
            a, b = index[pair[0]], index[pair[1]]
            if a == b:
                raise self.fail(fp, f"a robot cannot pair with itself ({pair[0]})")
            for r in (a, b):
                if partner[r] != r:
                    raise self.fail(fp, f"robot {robots[r].id} is already in a pair")
            partner[a], partner[b] = b, a
        if mode is Mode.PAIR_ONLY:
            for r, p in enumerate(partner):
                if p == r:
                    raise self.fail(
                        "pairs",
                        f"robot {robots[r].id} is in no pair; in pair-only mode every robot "
                        "starts in exactly one pair",
                    )
        return tuple(partner)


def _closest(name: str, candidates: Sequence[str]) -> str | None:
    import difflib

    found = difflib.get_close_matches(name, list(candidates), n=1)
    return found[0] if found else None


def skim_candidates(inst: Instance, anchor: int, nonempty: Sequence[int], reach: float) -> list[int]:
    """Non-empty sites (other than ``anchor``) within ``reach`` of ``anchor``."""
    row = inst.dist[anchor]
    return [s for s in nonempty if s != anchor and row[s] <= reach]


def subsets_with(anchor: int, others: Sequence[int]) -> list[tuple[int, ...]]:
    """Every subset of ``others`` plus ``anchor``, as sorted tuples (anchor always in)."""
    out: list[tuple[int, ...]] = []
    for k in range(len(others) + 1):
        for combo in combinations(others, k):
            out.append(tuple(sorted((anchor, *combo))))
    return out

"""The MOCCT instance: sites, distances, robots, objects, capacities and the goal.

An :class:`Instance` is built once, validated once (SPEC Section 1) and never
changed afterwards. Everything the engines need is precomputed here or cached
on first use: the site list, the distance closure, reaches, hull perimeters.

Sites are numbered in one fixed order — objects (in file order), then goals,
then the start sites of robots given by coordinates — and every engine works on
those integer indices; ids appear again only in plans.

Masses and capacities are exact (SPEC Section 1): each carries its value as
written (a :class:`~fractions.Fraction`), and the instance puts them all on one
integer grid (:attr:`Instance.mass_scale`, :attr:`Instance.mass_units`, ...),
which every capacity comparison uses. The parts (modes, costs, objects,
robots) are :mod:`mocct_smt.parts`', re-exported here; the rules of SPEC
Section 1 that :meth:`Instance.from_dict` applies to a mapping are
:mod:`mocct_smt.build`'s, and reading files is :mod:`mocct_smt.loader`'s
(``mocct_smt.load_instance``).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cached_property
from typing import Any

from .build import DistanceTable, InstanceBuilder, distance_table
from .errors import InstanceError
from .exact import format_exact, integer_grid
from .goals import (
    GoalVocabulary,
    Node,
    compile_goal,
)
from .limits import MAX_MASS_DECIMALS
from .parts import (
    Combine,
    Costs,
    Mode,
    ObjectSpec,
    RobotSpec,
    SiteKind,
    _exact_field,
    goal_vocabulary,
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
]

INF = math.inf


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
        (``inf`` where no path joins them); a :data:`~mocct_smt.build.DistanceTable`
        (``array('d')`` rows, 8 bytes an entry, beyond 512 sites; tuples up
        to them; any rows of floats given are stored so).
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
    dist: DistanceTable = field(hash=False)  # arrays are unhashable; the sites and the rest hash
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
    exact_pair_capacity: Fraction = field(default=None)  # type: ignore[assignment]

    def __post_init__(self) -> None:
        object.__setattr__(self, "dist", distance_table(self.dist))
        try:
            exact = _exact_field(self.pair_capacity, self.exact_pair_capacity, "pair_capacity")
        except ValueError as exc:
            raise InstanceError(self.source, "capacity.pair", str(exc)) from None
        object.__setattr__(self, "exact_pair_capacity", exact)
        err = self._invariant_error()
        if err is not None:
            raise InstanceError(self.source, err[0], err[1])

    def _invariant_error(self) -> tuple[str, str] | None:
        n_sites = len(self.site_ids)
        if self.horizon < 1:
            return "horizon", "must be a positive integer"
        if len(self.dist) != n_sites or any(len(row) != n_sites for row in self.dist):
            return "distances", "matrix does not match the sites"
        if self.mass_scale > 10**MAX_MASS_DECIMALS:
            return "objects", (
                "masses and capacities together need a grid finer than "
                f"1e-{MAX_MASS_DECIMALS} (at most {MAX_MASS_DECIMALS} decimal places)"
            )
        if (
            self.skim_radius is not None
            and self.skim_radius > 0
            and self.coords is None
            and self.mode.allows_pairs
        ):
            return "skim_radius", (
                "skimming (gathering more than one site) needs coordinates; give the sites "
                "'at' coordinates or set skim_radius: 0"
            )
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
        builder = InstanceBuilder(data, source, lines or {}, name)
        fields = builder.fields()
        try:
            return cls(**fields)
        except InstanceError as exc:
            raise builder.fail(exc.field, exc.message) from None

    def replace(self, **changes: Any) -> Instance:
        """A copy with some fields changed, validated again.

        A new ``pair_capacity`` without ``exact_pair_capacity`` is taken as written.
        """
        if "pair_capacity" in changes and "exact_pair_capacity" not in changes:
            changes["exact_pair_capacity"] = None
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
        """The objects' masses as floats: for display and distance heuristics, never for capacity."""
        return tuple(o.mass for o in self.objects)

    @cached_property
    def exact_masses(self) -> tuple[Fraction, ...]:
        """The objects' masses exactly as written."""
        return tuple(o.exact_mass for o in self.objects)

    @cached_property
    def _mass_grid(self) -> tuple[int, tuple[int, ...]]:
        values = [
            *self.exact_masses,
            *(r.exact_solo_capacity for r in self.robots),
            self.exact_pair_capacity,
        ]
        return integer_grid(values)

    @property
    def mass_scale(self) -> int:
        """The integer grid of masses and capacities: a mass is ``units / mass_scale`` exactly.

        The least common multiple of the denominators of every mass and
        capacity as written (10 for ``0.1`` and ``0.25``... 100): every
        capacity comparison of every engine and the validator compares the
        integers :attr:`mass_units`, :attr:`solo_capacity_units` and
        :attr:`pair_capacity_units`, so ``0.1 + 0.2 <= 0.3`` holds.
        """
        return self._mass_grid[0]

    @cached_property
    def mass_units(self) -> tuple[int, ...]:
        """Each object's mass on the grid (``mass * mass_scale``, an exact integer).

        Cached: a slice of the grid per read made every loop over the objects
        that reads it quadratic (the validator's step check: 999 objects took
        seconds per plan)."""
        return self._mass_grid[1][: self.n_objects]

    @cached_property
    def solo_capacity_units(self) -> tuple[int, ...]:
        """Each robot's solo capacity C1 on the grid."""
        return self._mass_grid[1][self.n_objects : self.n_objects + self.n_robots]

    @property
    def pair_capacity_units(self) -> int:
        """The pair capacity C2 on the grid."""
        return self._mass_grid[1][-1]

    def format_mass(self, units: int) -> str:
        """A mass given in grid units, written exactly as a user writes it (``"0.3"``)."""
        return format_exact(Fraction(units, self.mass_scale))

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
        return goal_vocabulary(self.objects, self.site_ids, self.site_kinds, self.tags, tuple(r.id for r in self.robots))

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
    def grounded_goal(self) -> Node:
        """The goal with its quantifiers expanded over the objects (:func:`mocct_smt.goals.ground`)."""
        from .goals import ground

        return ground(self.goal, [o.id for o in self.objects], {o.id: o.tags for o in self.objects})

    @cached_property
    def goal_test(self) -> Any:
        """A fast test of the goal on a tuple of object site indices."""
        return compile_goal(
            self.goal,
            [o.id for o in self.objects],
            list(self.site_ids),
            {o.id: o.tags for o in self.objects},
            {o.id: o.exact_mass for o in self.objects},
        )

    def describe(self) -> str:
        """A one-line summary for logs."""
        return (
            f"{self.name}: {self.n_objects} objects, {self.n_robots} robots, "
            f"{len(self.goal_sites)} goals, mode {self.mode.value}, combine "
            f"{self.combine.value}, horizon {self.horizon}"
        )

"""The parts of an instance: modes, combines, site kinds, costs, objects and robots.

Plain values, checked where they are built; :class:`mocct_smt.model.Instance`
puts them together, and :mod:`mocct_smt.build` reads them from a file's
mapping. They live apart from the instance so that the rules that read a
mapping (below the instance: :meth:`Instance.from_dict` applies them) need
not import it. Every name here is re-exported by :mod:`mocct_smt.model`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from enum import Enum
from fractions import Fraction

from .exact import as_fraction
from .goals.vocab import GoalVocabulary

__all__ = ["Combine", "Costs", "Mode", "ObjectSpec", "RobotSpec", "SiteKind", "goal_vocabulary"]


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


def _exact_field(value: float, exact: Fraction | None, what: str) -> Fraction:
    """The exact value behind the float ``value``: ``exact`` when given, else ``value`` as written."""
    if exact is None:
        return as_fraction(value)
    if float(exact) != float(value):
        raise ValueError(f"{what} {value!r} and its exact value {exact} disagree")
    return exact


@dataclass(frozen=True, slots=True)
class ObjectSpec:
    """An object: its site, its mass and its tags.

    ``mass`` is the float for display and heuristics; ``exact_mass`` is the
    mass as written (derived from ``mass`` when not given), and the only one
    any capacity comparison uses (through :attr:`Instance.mass_units`).
    """

    id: str
    site: int
    mass: float
    tags: frozenset[str]
    exact_mass: Fraction = field(default=None)  # type: ignore[assignment]

    def __post_init__(self) -> None:
        object.__setattr__(self, "exact_mass", _exact_field(self.mass, self.exact_mass, "mass"))


@dataclass(frozen=True, slots=True)
class RobotSpec:
    """A robot: its start site, tail length and solo capacity C1 (exact as written)."""

    id: str
    start: int
    tail_length: float
    solo_capacity: float
    exact_solo_capacity: Fraction = field(default=None)  # type: ignore[assignment]

    def __post_init__(self) -> None:
        object.__setattr__(
            self,
            "exact_solo_capacity",
            _exact_field(self.solo_capacity, self.exact_solo_capacity, "solo_capacity"),
        )


def goal_vocabulary(
    objects: Sequence[ObjectSpec],
    site_ids: Sequence[str],
    kinds: Sequence[SiteKind],
    tags: frozenset[str],
    robots: Sequence[str] = (),
) -> GoalVocabulary:
    """The names a goal over these objects, sites and tags may use."""
    return GoalVocabulary(
        objects=tuple(o.id for o in objects),
        sites=tuple(s for s, k in zip(site_ids, kinds, strict=True) if k is not SiteKind.ROBOT_START),
        tags=tags,
        robot_sites=tuple(s for s, k in zip(site_ids, kinds, strict=True) if k is SiteKind.ROBOT_START),
        robots=tuple(robots),
    )

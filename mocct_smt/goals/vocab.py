"""The names a goal may use: objects, sites and tags."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

__all__ = ["GoalVocabulary"]


@dataclass(frozen=True)
class GoalVocabulary:
    """The namespaces that resolve the names of a goal.

    Parameters
    ----------
    objects
        The object ids, in instance order (the domain of the quantifiers).
    sites
        The site ids a goal may name: the object sites (site id = object id)
        and the goal sites. Robot start sites hold no bundle and are not
        valid sites in goals.
    tags
        The known tags: every tag some object carries, and those the instance
        lists under ``tags:``.
    robot_sites
        The start sites of robots given by coordinates (site id = robot id):
        not valid in goals, but known, so that naming one is explained.
    robots
        Every robot id: not valid in goals either (goals speak of objects and
        sites), known so that naming one is explained.

    Any iterables are accepted and stored as tuples (a frozenset for
    ``tags``).
    """

    objects: tuple[str, ...]
    sites: tuple[str, ...]
    tags: frozenset[str]
    robot_sites: tuple[str, ...] = ()
    robots: tuple[str, ...] = ()

    def __init__(
        self,
        objects: Iterable[str],
        sites: Iterable[str],
        tags: Iterable[str],
        robot_sites: Iterable[str] = (),
        robots: Iterable[str] = (),
    ):
        object.__setattr__(self, "objects", tuple(objects))
        object.__setattr__(self, "sites", tuple(sites))
        object.__setattr__(self, "tags", frozenset(tags))
        object.__setattr__(self, "robot_sites", tuple(robot_sites))
        object.__setattr__(self, "robots", tuple(robots))
        for field, names in (("objects", self.objects), ("sites", self.sites)):
            if len(set(names)) != len(names):
                raise ValueError(f"{field} must be unique.")

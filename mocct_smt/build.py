"""From a file's mapping to a valid instance's fields: every rule of SPEC Section 1.

The rules as a user breaks them: each refusal names the file, the field (and
its line, when the mapping came from a file) and the rule. What a number is
follows YAML 1.2 (:mod:`mocct_smt.loader` reads the text; a number too long
to convert arrives as an :class:`OversizedNumber`). Masses and capacities are
kept as exact fractions; the distances are closed under shortest paths.
:meth:`mocct_smt.model.Instance.from_dict` applies these rules; this module
knows the instance's parts (:mod:`mocct_smt.parts`), not the instance.
"""

from __future__ import annotations

import math
import re
from array import array
from collections.abc import Iterable, Mapping, Sequence
from decimal import Decimal
from enum import Enum
from fractions import Fraction
from itertools import repeat
from typing import TYPE_CHECKING, Any, ClassVar, TypeAlias

import yaml

from .errors import InstanceError, one_line
from .exact import as_fraction
from .goals import GoalError, GoalSyntaxError, Node, parse_goal
from .goals.suggest import closest_name
from .limits import MAX_LENGTH, MAX_MASS, MAX_MASS_DECIMALS, MAX_SITES
from .parts import Combine, Costs, Mode, ObjectSpec, RobotSpec, SiteKind, goal_vocabulary

if TYPE_CHECKING:
    import numpy as np
    import numpy.typing as npt

__all__ = ["TUPLE_ROWS", "DistanceTable", "InstanceBuilder", "NumberRow", "OversizedNumber", "distance_table"]

#: ``dist[i][j]``, one row per site. Beyond :data:`TUPLE_ROWS` sites each row is
#: an ``array('d')``: 8 bytes an entry, where a tuple of floats takes 32 (a
#: 4 000-site table: 128 MiB against 512). Up to it, a tuple of floats: the
#: table is small, and reading an entry of a tuple is about 6 ns faster (an
#: array boxes a new float), which the search engines' pure-Python loops feel.
#: ``numpy.asarray(dist)`` reads either as a matrix.
DistanceTable: TypeAlias = "tuple[tuple[float, ...], ...] | tuple[array[float], ...]"
#: The most sites whose distance table is kept as tuples (8 MiB at most).
TUPLE_ROWS = 512

IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_-]*\Z")
INF = math.inf
# The numbers of YAML 1.2's core schema (a superset of JSON's). YAML 1.1, which
# PyYAML implements, also reads 1_000, 0b101, 017 (octal) and 1:30 (base 60) as
# numbers and 1e3 as text; YAML 1.2 reads the former as text, the latter as a number.
_YAML12_INT = re.compile(r"(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)\Z")
_YAML12_FLOAT = re.compile(
    r"(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))\Z"
)
_NUMERIC = re.compile(r"\s*[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?\s*\Z")


class OversizedNumber:
    """A number too long to convert (more than ``MAX_DIGITS`` digits), kept as its length.

    The builder refuses it with the field's name; nothing converts it, so a
    5000-digit integer costs no time and raises no ``ValueError``.
    """

    __slots__ = ("digits",)

    def __init__(self, text: str) -> None:
        self.digits = sum(ch.isdigit() for ch in text)

    def __repr__(self) -> str:
        return f"<a number of {self.digits} digits>"


class NumberRow(Sequence[Any]):
    """A row of ``distances.matrix`` that the loader found written on one line in the plainest form.

    Every entry is an unsigned integer or decimal of at most 30 + 29 digits
    (no exponent) or a null (``null``, ``Null``, ``NULL``, ``~``); the row
    keeps its span of the file's text, not a value an entry: :meth:`floats`
    reads the whole row at once (an entry's float is the correctly rounded
    float of its decimal, as ``float(Decimal(text))``), and an entry is built
    only when asked (``int``, :class:`~decimal.Decimal` or ``None``, what the
    YAML reader builds for it), for a message or the checks of a row that
    breaks a rule.
    """

    __slots__ = ("_end", "_start", "_text", "_values")

    def __init__(self, text: str, start: int, end: int) -> None:
        self._text, self._start, self._end = text, start, end
        self._values: list[Any] | None = None

    def _tokens(self) -> list[str]:
        return self._text[self._start : self._end].split(",")

    def floats(self) -> npt.NDArray[np.float64]:
        """The entries as floats, a null as NaN."""
        import numpy as np

        text = self._text[self._start : self._end]
        for null in _NULL_TOKENS:  # whole tokens (the loader checked): replaced, five times faster than a regex
            if null[0] in text:
                text = text.replace(null, "nan")
        return np.array(text.split(","), dtype=np.float64)

    def values(self) -> list[Any]:
        """The entries as the YAML reader builds them: ``int``, :class:`~decimal.Decimal` or ``None``."""
        if self._values is None:
            self._values = [_plain_value(t.strip(" ")) for t in self._tokens()]
        return self._values

    def __len__(self) -> int:
        return self._text.count(",", self._start, self._end) + 1

    def __getitem__(self, index: Any) -> Any:
        return self.values()[index]

    def __eq__(self, other: object) -> bool:
        if isinstance(other, NumberRow | list):
            return self.values() == list(other)
        return NotImplemented

    # a list's equality, so unhashable as a list is
    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return repr(self.values())


#: The nulls of a :class:`NumberRow`.
_NULL_TOKENS = ("null", "NULL", "Null", "~")


def _plain_value(token: str) -> Any:
    """A token of a :class:`NumberRow` as YAML 1.2 reads it."""
    if token in _NULL_TOKENS:
        return None
    return Decimal(token) if "." in token else int(token)


def _shown(value: Any, width: int = 60) -> str:
    """``value`` for a message: decimals as written, long texts cut to ``width``."""

    def plain(v: Any, depth: int = 0) -> Any:
        if depth > 3:
            return ...
        if isinstance(v, Decimal | Fraction):
            return _Text(str(v))
        if isinstance(v, list | NumberRow):
            return [plain(x, depth + 1) for x in list(v)[:10]]
        if isinstance(v, dict):
            return {k: plain(x, depth + 1) for k, x in list(v.items())[:10]}
        return v

    text = repr(plain(value))
    return text if len(text) <= width else text[: width - 1] + "…"


class _Text(str):
    def __repr__(self) -> str:
        return str(self)


def _magnitude(value: Any) -> Any:
    """``|value|``, exactly; a decimal without its context (which overflows past 1e999999)."""
    return value.copy_abs() if isinstance(value, Decimal) else abs(value)


def _decimal_places(d: Decimal) -> int:
    """Places after the point that ``d`` needs (trailing zeros do not count), without arithmetic."""
    _, digits, exponent = d.as_tuple()
    assert isinstance(exponent, int)  # finite: checked before
    zeros = len(digits) - len("".join(map(str, digits)).rstrip("0"))
    return max(0, -(exponent + zeros)) if any(digits) else 0


def _yaml11_only_number(text: str) -> bool:
    """Whether ``text`` is a number to YAML 1.1 (``1_000``, ``0b101``, ``1:30``) but text to YAML 1.2."""
    if len(text) >= 400 or _YAML12_INT.match(text) or _YAML12_FLOAT.match(text) or not text:
        return False
    rules = yaml.SafeLoader.yaml_implicit_resolvers.get(text[0], [])
    return any(tag in ("tag:yaml.org,2002:int", "tag:yaml.org,2002:float") and rx.match(text) for tag, rx in rules)


def _looks_numeric(text: str) -> bool:
    return len(text) < 400 and bool(_NUMERIC.match(text))


# ---------------------------------------------------------------------- the rules


class InstanceBuilder:
    """Turns a file's mapping into the fields of an :class:`~mocct_smt.model.Instance`, one rule at a time.

    :meth:`fields` applies every rule; :meth:`~mocct_smt.model.Instance.from_dict`
    builds the instance from them and reports its invariants' errors through
    :meth:`fail`, with the field's line.
    """

    KNOWN_TOP = {
        "name", "mode", "combine", "horizon", "tail_length", "capacity", "skim_radius",
        "costs", "goals", "robots", "pairs", "objects", "distances", "goal", "tags",
    }
    #: The fields of every nested mapping (``objects[]``: each item of ``objects``), each checked with
    #: :meth:`unknown_field`, so that a misspelt field gets "did you mean" at every level.
    NESTED_FIELDS: ClassVar[Mapping[str, tuple[str, ...]]] = {
        "capacity": ("solo", "pair"),
        "costs": ("hook", "dock", "split"),
        "distances": ("sites", "matrix"),
        "objects[]": ("at", "id", "mass", "tags"),
        "goals[]": ("at", "id"),
        "robots[]": ("at", "id", "solo_capacity", "tail_length"),
    }

    def __init__(
        self, data: Any, source: str, lines: Mapping[str, int], name: str | None
    ) -> None:
        self.data = data
        self.source = source
        self.lines = lines
        # the file stem, when the file has no name: escaped, never refused (the user did not write it)
        self.default_name = one_line(name) if name else "instance"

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

    def _checked(self, value: Any, fieldpath: str, positive: bool, limit: int) -> Any:
        """``value`` if it is a finite number in ``[0, limit]`` (``> 0`` if ``positive``)."""
        if isinstance(value, OversizedNumber):
            raise self.fail(
                fieldpath,
                f"is out of range: a number of {value.digits} digits (at most {limit:.0e} in absolute value)",
            )
        if isinstance(value, bool) or not isinstance(value, int | float | Decimal | Fraction):
            hint = ""
            if isinstance(value, str) and _yaml11_only_number(value):
                plain = value.replace("_", "")
                fix = f"write {plain}" if "_" in value and _YAML12_INT.match(plain) else "write a decimal number"
                hint = f" (text in YAML 1.2, which mocct-smt follows; {fix})"
            elif isinstance(value, str) and _looks_numeric(value):
                hint = " (a number in quotes is text; write it without quotes)"
            raise self.fail(fieldpath, f"must be a number, got {_shown(value)}{hint}")
        finite = value.is_finite() if isinstance(value, Decimal) else math.isfinite(value)
        if not finite:
            raise self.fail(fieldpath, f"must be finite, got {_shown(value)}")
        if _magnitude(value) > limit:
            raise self.fail(
                fieldpath, f"is out of range: {_shown(value)} exceeds the limit {limit:.0e} in absolute value"
            )
        if positive and value <= 0:
            raise self.fail(fieldpath, f"must be > 0, got {_shown(value)}")
        if value < 0:
            raise self.fail(fieldpath, f"must be >= 0, got {_shown(value)}")
        return value

    def number(self, value: Any, fieldpath: str, *, positive: bool = False) -> float:
        """A length (coordinate part, travel cost, tail, radius, overhead) as a float, within MAX_LENGTH."""
        return float(self._checked(value, fieldpath, positive, MAX_LENGTH))

    def exact(self, value: Any, fieldpath: str, *, positive: bool = False) -> Fraction:
        """A mass or capacity, exactly as written (SPEC Section 1), within MAX_MASS."""
        checked = self._checked(value, fieldpath, positive, MAX_MASS)
        if isinstance(checked, Decimal) and _decimal_places(checked) > MAX_MASS_DECIMALS:
            # before any conversion: Fraction(Decimal("1e-999999999")) would build 10**999999999
            raise self.fail(
                fieldpath, f"has more than {MAX_MASS_DECIMALS} decimal places, got {_shown(value)}"
            )
        x = as_fraction(checked)
        if x.denominator > 10**MAX_MASS_DECIMALS:
            raise self.fail(
                fieldpath, f"has more than {MAX_MASS_DECIMALS} decimal places, got {_shown(value)}"
            )
        return x

    def ident(self, value: Any, fieldpath: str) -> str:
        if not isinstance(value, str) or not IDENTIFIER.match(value):
            raise self.fail(fieldpath, f"must be an identifier [A-Za-z_][A-Za-z0-9_-]*, got {_shown(value)}")
        return value

    def point(self, value: Any, fieldpath: str) -> tuple[float, float]:
        if not isinstance(value, list) or len(value) != 2:
            raise self.fail(fieldpath, f"must be [x, y] coordinates, got {_shown(value)}")
        x = self._checked_coordinate(value[0], fieldpath)
        y = self._checked_coordinate(value[1], fieldpath)
        return (x, y)

    def _checked_coordinate(self, value: Any, fieldpath: str) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float | Decimal | Fraction | OversizedNumber):
            raise self.fail(fieldpath, f"must be [x, y] coordinates, got {_shown(value)}")
        if isinstance(value, OversizedNumber) or (
            (value.is_finite() if isinstance(value, Decimal) else math.isfinite(value))
            and _magnitude(value) > MAX_LENGTH
        ):
            raise self.fail(
                fieldpath,
                f"coordinate {_shown(value)} is out of range (at most {MAX_LENGTH:.0e} in absolute "
                "value, so that no path length can overflow)",
            )
        x = float(value)
        if not math.isfinite(x):
            raise self.fail(fieldpath, "coordinates must be finite")
        return x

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
            raise self.fail(key, f"must be one of {choices}, got {_shown(value)}") from None

    # -- the build

    def fields(self) -> dict[str, Any]:
        """Every rule of SPEC Section 1, in the order they are checked: the instance's fields."""
        data = self.data
        self._check_top_level()
        name = self._name()
        mode: Mode = self.enum("mode", Mode, Mode.BOTH)
        combine: Combine = self.enum("combine", Combine, Combine.MAX)
        tail_default = self.number(data.get("tail_length", 100), "tail_length")
        solo_cap, pair_cap = self._capacities()
        costs = self._costs()

        skim_raw = data.get("skim_radius")
        skim_radius = None if skim_raw is None else self.number(skim_raw, "skim_radius")

        goals_raw = self.listing("goals")
        objects_raw = self.listing("objects")
        robots_raw = self.listing("robots")
        if not goals_raw:
            raise self.fail("goals", "needs at least one goal")
        if not robots_raw:
            raise self.fail("robots", "needs at least one robot")
        self._check_ids(objects_raw, goals_raw, robots_raw)

        distances = data.get("distances")
        site_ids, kinds, coords, has_coords = self._sites(objects_raw, goals_raw, distances)
        robot_start, robot_specs_raw = self._robot_starts(
            robots_raw, distances, site_ids, kinds, coords, tail_default, solo_cap
        )
        objects, tags_known = self._objects(objects_raw)
        final_coords, dist = self._distances(site_ids, coords, has_coords, distances)

        # nobody skims in single-only mode, so there a radius needs no coordinates
        if skim_radius is not None and skim_radius > 0 and final_coords is None and mode.allows_pairs:
            raise self.fail(
                "skim_radius",
                "skimming (gathering more than one site) needs coordinates; give the sites "
                "'at' coordinates or set skim_radius: 0",
            )

        robots = tuple(
            RobotSpec(rid, robot_start[i], tail, float(c1), c1)
            for i, (rid, tail, c1) in enumerate(robot_specs_raw)
        )
        partner = self.initial_pairs(robots, mode)
        horizon, horizon_auto = self._horizon(len(objects))
        goal_text, goal = self._goal(objects, site_ids, kinds, tags_known, robots)

        return dict(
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
            pair_capacity=float(pair_cap),
            exact_pair_capacity=pair_cap,
            skim_radius=skim_radius,
            costs=costs,
            initial_partner=partner,
            goal_text=goal_text,
            goal=goal,
            tags=frozenset(tags_known),
            source=self.source,
        )

    def _check_top_level(self) -> None:
        """The instance is a mapping and every top-level field is known."""
        data = self.data
        if not isinstance(data, dict):
            raise self.fail("", "the instance must be a mapping of fields")
        for key in data:
            if key not in self.KNOWN_TOP:
                raise self.unknown_field("", key, sorted(self.KNOWN_TOP), listed=False)

    def unknown_field(self, where: str, key: Any, allowed: list[str], *, listed: bool = True) -> InstanceError:
        """The error for an unknown field ``key`` of the mapping at ``where``: the closest known
        field as "did you mean", at every level, then (``listed``) every field it may have."""
        close = _closest(str(key), allowed)
        hint = f"; did you mean '{close}'?" if close else ""
        fields = f" ({' | '.join(allowed)})" if listed else ""
        return self.fail(f"{where}.{key}" if where else str(key), f"unknown field{hint}{fields}")

    def _name(self) -> str:
        """The instance's name: non-empty printable text (the file stem by default)."""
        name = self.data.get("name", self.default_name)
        if not isinstance(name, str) or not name:
            raise self.fail("name", "must be a non-empty string")
        if not name.isprintable():
            # as ids are checked at load time: a name is printed raw in every report
            bad = next(ch for ch in name if not ch.isprintable())
            raise self.fail(
                "name",
                f"must be printable text (no control or format character such as NUL or a right-to-left "
                f"override), got {_shown(name)} with {ascii(bad)[1:-1]}",
            )
        return name

    def _capacities(self) -> tuple[Fraction, Fraction]:
        """The default solo capacity and the pair capacity, exactly as written."""
        cap = self.data.get("capacity", {}) or {}
        if not isinstance(cap, dict):
            raise self.fail("capacity", "must be a mapping {solo: C1, pair: C2}")
        for key in cap:
            if key not in self.NESTED_FIELDS["capacity"]:
                raise self.unknown_field("capacity", key, list(self.NESTED_FIELDS["capacity"]))
        solo_cap = self.exact(cap.get("solo", 1), "capacity.solo")
        pair_cap = self.exact(cap.get("pair", 3), "capacity.pair")
        return solo_cap, pair_cap

    def _costs(self) -> Costs:
        """The overheads: hook, dock and split."""
        costs_raw = self.data.get("costs", {}) or {}
        if not isinstance(costs_raw, dict):
            raise self.fail("costs", "must be a mapping {hook, dock, split}")
        for key in costs_raw:
            if key not in self.NESTED_FIELDS["costs"]:
                raise self.unknown_field("costs", key, list(self.NESTED_FIELDS["costs"]))
        return Costs(
            hook=self.number(costs_raw.get("hook", 0), "costs.hook"),
            dock=self.number(costs_raw.get("dock", 0), "costs.dock"),
            split=self.number(costs_raw.get("split", 0), "costs.split"),
        )

    def _check_ids(self, objects_raw: list[Any], goals_raw: list[Any], robots_raw: list[Any]) -> None:
        """Ids unique across objects, goals and robots; no unknown field in any item."""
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
        for key, items in (("objects", objects_raw), ("goals", goals_raw), ("robots", robots_raw)):
            allowed = list(self.NESTED_FIELDS[f"{key}[]"])
            for i, item in enumerate(items):
                for k in item:
                    if k not in allowed:
                        raise self.unknown_field(f"{key}[{i}]", k, allowed)

    def _sites(
        self, objects_raw: list[Any], goals_raw: list[Any], distances: Any
    ) -> tuple[list[str], list[SiteKind], list[tuple[float, float] | None], bool]:
        """The object and goal sites: ids, kinds, coordinates (all or none), and whether all have them."""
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
        return site_ids, kinds, coords, has_coords

    def _robot_starts(
        self,
        robots_raw: list[Any],
        distances: Any,
        site_ids: list[str],
        kinds: list[SiteKind],
        coords: list[tuple[float, float] | None],
        tail_default: float,
        solo_cap: Fraction,
    ) -> tuple[list[int], list[tuple[str, float, Fraction]]]:
        """Each robot's start site (a site id, or coordinates: a new site appended) and its tail and capacity."""
        robot_start: list[int] = []
        robot_specs_raw: list[tuple[str, float, Fraction]] = []
        object_goal_ids = {s: i for i, s in enumerate(site_ids)}
        for i, item in enumerate(robots_raw):
            fp = f"robots[{i}].at"
            at = item.get("at")
            if at is None:
                raise self.fail(fp, "is required: [x, y] or the id of a goal or object site")
            if isinstance(at, str):
                if at not in object_goal_ids and any(r.get("id") == at for r in robots_raw):
                    raise self.fail(
                        fp, f"'{at}' is a robot, not a site: a robot starts at [x, y] or at the id of a goal "
                        "or object site",
                    )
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
            c1 = self.exact(item.get("solo_capacity", solo_cap), f"robots[{i}].solo_capacity")
            robot_specs_raw.append((item["id"], tail, c1))
        return robot_start, robot_specs_raw

    def _objects(self, objects_raw: list[Any]) -> tuple[list[ObjectSpec], set[str]]:
        """The objects (masses exactly as written, tags) and every tag known, none a goal keyword."""
        objects: list[ObjectSpec] = []
        tags_known: set[str] = set()
        for i, item in enumerate(objects_raw):
            mass = self.exact(item.get("mass", 1), f"objects[{i}].mass", positive=True)
            tags_raw = item.get("tags", []) or []
            if not isinstance(tags_raw, list):
                raise self.fail(f"objects[{i}].tags", "must be a list of tags")
            tags = frozenset(self.ident(t, f"objects[{i}].tags") for t in tags_raw)
            tags_known |= tags
            objects.append(ObjectSpec(item["id"], i, float(mass), tags, mass))
        extra_tags = self.data.get("tags", []) or []
        if not isinstance(extra_tags, list):
            raise self.fail("tags", "must be a list of tags")
        tags_known |= {self.ident(t, "tags") for t in extra_tags}
        reserved = {"forall", "exists", "not", "and", "or", "true", "false", "at", "num", "mass", "count"}
        for t in sorted(tags_known & reserved):
            raise self.fail("tags", f"'{t}' is a keyword of the goal language, not a tag")
        return objects, tags_known

    def _distances(
        self,
        site_ids: list[str],
        coords: list[tuple[float, float] | None],
        has_coords: bool,
        distances: Any,
    ) -> tuple[tuple[tuple[float, float], ...] | None, DistanceTable]:
        """The final coordinates (if every site has them) and the distance table, within MAX_SITES."""
        n_sites = len(site_ids)
        if n_sites > MAX_SITES:
            raise self.fail(
                "objects",
                f"the instance has {n_sites} sites (objects, goals, robot starts), more than the "
                f"limit {MAX_SITES}: its distance table of {n_sites}² entries cannot be built",
            )
        final_coords: tuple[tuple[float, float], ...] | None = None
        if has_coords:
            final_coords = tuple(c for c in coords if c is not None)
            assert len(final_coords) == n_sites
        if distances is None:
            assert final_coords is not None
            dist = distance_table(array("d", map(math.dist, repeat(p), final_coords)) for p in final_coords)
        else:
            dist = self.distance_closure(distances, site_ids)
        return final_coords, dist

    def _horizon(self, n_objects: int) -> tuple[int, bool]:
        """The horizon and whether it was 'auto' (one step per object, at least one)."""
        horizon_raw = self.data.get("horizon", "auto")
        if horizon_raw == "auto":
            return max(1, n_objects), True
        if isinstance(horizon_raw, int) and not isinstance(horizon_raw, bool) and horizon_raw >= 1:
            return horizon_raw, False
        raise self.fail("horizon", f"must be 'auto' or a positive integer, got {_shown(horizon_raw)}")

    def _goal(
        self,
        objects: list[ObjectSpec],
        site_ids: list[str],
        kinds: list[SiteKind],
        tags_known: set[str],
        robots: tuple[RobotSpec, ...],
    ) -> tuple[str, Node]:
        """The goal's text and its parse over the instance's vocabulary (SPEC Section 4)."""
        goal_text = self.data.get("goal")
        if goal_text is not None and not isinstance(goal_text, str):
            raise self.fail("goal", f"must be a formula in a string (SPEC Section 4), got {_shown(goal_text)}")
        if not isinstance(goal_text, str) or not goal_text.strip():
            raise self.fail("goal", "is required: a formula over the final state (SPEC Section 4)")
        vocab = goal_vocabulary(objects, site_ids, kinds, frozenset(tags_known), tuple(r.id for r in robots))
        try:
            goal = parse_goal(goal_text, vocab)
        except GoalError as exc:
            detail = None
            if isinstance(exc, GoalSyntaxError):
                detail = str(exc).partition("\n")[2] or None
            raise InstanceError(
                self.source, "goal", exc.short.removeprefix("goal: "), self.lines.get("goal"), detail
            ) from None
        return goal_text, goal

    def _site_field(self, site: int, n_objects: int) -> str:
        return f"objects[{site}]" if site < n_objects else f"goals[{site - n_objects}]"

    def distance_closure(self, distances: Any, site_ids: list[str]) -> DistanceTable:
        """The travel costs of ``distances`` closed under shortest paths, in the order of ``site_ids``.

        A missing entry (``null``) is no road; roads may be one-way (the matrix
        need not be symmetric); sites no path joins are ``inf`` apart.
        """
        listed = self._listed_sites(distances, site_ids)
        k = len(listed)
        matrix = distances.get("matrix")
        if not isinstance(matrix, list) or len(matrix) != k:
            raise self.fail("distances.matrix", f"must be a {k} x {k} matrix (one row per listed site)")
        import numpy as np  # here: files without a matrix never load numpy

        weights = np.full((k, k), INF)
        for i, row in enumerate(matrix):
            if not isinstance(row, list | NumberRow) or len(row) != k:
                raise self.fail(f"distances.matrix[{i}]", f"must have {k} entries")
            fast = _number_row(row, i) if isinstance(row, NumberRow) else _plain_row(row, i)
            weights[i] = fast if fast is not None else self._checked_row(list(row), i)
        index = {s: i for i, s in enumerate(listed)}
        order = [index[s] for s in site_ids]
        return _matrix_table(_closure(weights)[np.ix_(order, order)])

    def _listed_sites(self, distances: Any, site_ids: list[str]) -> list[str]:
        """``distances.sites``: every object and goal site, once."""
        if not isinstance(distances, dict):
            raise self.fail("distances", "must be a mapping {sites: [...], matrix: [[...]]}")
        for key in distances:
            if key not in self.NESTED_FIELDS["distances"]:
                raise self.unknown_field("distances", key, list(self.NESTED_FIELDS["distances"]))
        listed = distances.get("sites")
        if not isinstance(listed, list):
            raise self.fail("distances.sites", "must list every object and goal site once")
        known = set(site_ids)
        seen: set[str] = set()
        for i, s in enumerate(listed):
            fp = f"distances.sites[{i}]"
            if not isinstance(s, str) or s not in known:
                close = _closest(str(s), site_ids)
                hint = f"; did you mean '{close}'?" if close else ""
                raise self.fail(fp, f"unknown site {_shown(s)}{hint}")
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
        return listed

    def _checked_row(self, row: list[Any], i: int) -> list[float]:
        """Row ``i``'s road lengths (``inf``: no road), every entry checked in turn: the first bad one refused."""
        out: list[float] = []
        for j, v in enumerate(row):
            if v is None or i == j:
                if i == j and v not in (None, 0, 0.0):
                    raise self.fail(f"distances.matrix[{i}]", f"the diagonal entry must be 0, got {_shown(v)}")
                out.append(INF)
                continue
            out.append(self.number(v, f"distances.matrix[{i}]"))
        return out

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
                raise self.fail(fp, f"must be a pair [robot, robot], got {_shown(pair)}")
            for rid in pair:
                if rid not in index:
                    close = _closest(str(rid), list(index))
                    hint = f"; did you mean '{close}'?" if close else ""
                    raise self.fail(fp, f"unknown robot {_shown(rid)}{hint}")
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


def _closest(name: str, candidates: list[str]) -> str | None:
    return closest_name(name, candidates)


# ---------------------------------------------------------------------- the distance table


def distance_table(rows: Iterable[Sequence[float]]) -> DistanceTable:
    """``rows`` (any rows of floats) as a :data:`DistanceTable`."""
    if isinstance(rows, tuple) and (
        all(type(row) is tuple for row in rows) if len(rows) <= TUPLE_ROWS
        else all(type(row) is array and row.typecode == "d" for row in rows)
    ):
        return rows
    listed = [array("d", row) for row in rows]
    return tuple(tuple(row) for row in listed) if len(listed) <= TUPLE_ROWS else tuple(listed)


def _matrix_table(matrix: npt.NDArray[np.float64]) -> DistanceTable:
    """A float matrix as a :data:`DistanceTable`, a whole row at a time (no float boxed one by one)."""
    if len(matrix) <= TUPLE_ROWS:
        return tuple(tuple(row) for row in matrix.tolist())
    return tuple(array("d", row.tobytes()) for row in matrix.astype("float64", order="C", copy=False))


#: The types of entries :func:`_plain_row` reads at once (the others, one by one).
_PLAIN = frozenset({int, float, Decimal, type(None)})


def _plain_row(row: list[Any], i: int) -> npt.NDArray[np.float64] | None:
    """Row ``i``'s road lengths (``inf``: no road), if every entry is a number within the rules or null.

    ``None`` where an entry needs :meth:`InstanceBuilder._checked_row` (to be
    refused with its message, or read as only it reads it): a type other than
    int, float, Decimal and null, a value out of range, a NaN, a diagonal entry
    other than 0 or null; and, among decimals, a -0 and the limit itself, where
    the float of a decimal can pass a check the decimal fails.
    """
    import numpy as np

    types = set(map(type, row))
    if not types <= _PLAIN or not (row[i] is None or row[i] == 0):
        return None
    try:
        x = np.array(row, dtype=np.float64)  # null -> nan
    except (OverflowError, ValueError):  # an int past the floats; a signalling NaN
        return None
    road = ~np.isnan(x)
    road[i] = False
    nulls = row.count(None) if type(None) in types else 0  # a Decimal's == None is slow
    if int(road.sum()) + nulls + (row[i] is not None) != len(row):
        return None  # a NaN written as a number
    if not bool(((x[road] >= 0) & (x[road] <= MAX_LENGTH)).all()):
        return None
    if Decimal in types:
        y = x[road]
        if bool(((y == MAX_LENGTH) | ((y == 0) & np.signbit(y))).any()):
            return None
    x[~road] = INF
    return x


def _number_row(row: NumberRow, i: int) -> npt.NDArray[np.float64] | None:
    """Row ``i``'s road lengths (``inf``: no road) from its floats, or ``None`` where :func:`_plain_row` says so.

    A :class:`NumberRow` has no sign, no NaN and no other type, so what is
    left to check is the diagonal and the limit (an entry whose float is the
    limit or more goes the exact way: a decimal just past it can round to it).
    """
    import numpy as np

    x = row.floats()
    road = ~np.isnan(x)
    if road[i] and x[i] != 0:
        return None
    road[i] = False
    if not bool((x[road] < MAX_LENGTH).all()):
        return None
    x[~road] = INF
    return x


def _closure(weights: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """All-pairs shortest path lengths over ``weights`` (``inf``: no road; a directed graph).

    Where every road length is a decimal of at most :data:`EXACT_PLACES`
    places (a float taken as its shortest ``repr``, as a mass is) and every
    sum of two paths, counted in units of the last place, is below 2**53, the
    lengths are exact: Floyd–Warshall over those integers (in the narrowest
    integer type that holds them: 16-bit ones are four times faster than
    floats), each length then rounded once to the nearest float, so ``0.1 +
    0.2`` is the float of 0.3. Otherwise Dijkstra's algorithm (scipy's, as
    networkx's before it) sums each path's roads in floats from its start.
    Where under one pair in 16 has a road, the exact lengths are summed by
    Dijkstra instead (fewer operations, each exact below 2**53). Both run in
    pieces of a few milliseconds, so that a time limit stops a load between
    two (:func:`mocct_smt.deadline.preempting`).
    """
    import numpy as np

    scaled = _scaled(weights)
    if scaled is None:
        return _dijkstra(weights)
    units, places, unreached = scaled
    if _sparse(units, unreached):
        # few roads: Dijkstra's sums of integers below 2**53 are exact too
        out = _dijkstra(np.where(units < unreached, units, INF).astype(np.float64))
    else:
        out = _floyd_warshall(units).astype(np.float64)
        out[out >= unreached] = INF
    return out / 10.0**places if places else out


def _sparse(units: npt.NDArray[Any], unreached: int) -> bool:
    """Whether the roads are few enough (under one in 16 pairs) that Dijkstra, ``k (m + k log k)``, beats Floyd–Warshall."""
    return int((units < unreached).sum()) * 16 < units.size


#: The most decimal places of a road length that the exact closure counts in.
EXACT_PLACES = 15


def _scaled(weights: npt.NDArray[np.float64]) -> tuple[npt.NDArray[Any], int, int] | None:
    """``weights`` as integers in units of ``10**-p``, ``p``, and the length given a missing road; or ``None``.

    ``p`` is the fewest places that give every road length exactly: ``N =
    rint(x · 10**p)`` with ``N / 10**p == x`` in floats. Below 2**52 the
    decimals of ``p`` places are further apart than the floats, so ``N /
    10**p`` is the one such decimal that rounds to ``x``: its shortest
    ``repr``, and the decimal the file wrote if that had at most ``p`` places.
    A missing road (``inf``) is one unit longer than any path can be, so no
    sum of two entries overflows the integer type. ``None`` if no ``p`` up to
    :data:`EXACT_PLACES` does, or a sum of two paths could reach 2**53.
    """
    import numpy as np

    k = len(weights)
    road = np.isfinite(weights)
    lengths = weights[road]
    top = float(lengths.max(initial=0.0))
    for places in range(EXACT_PLACES + 1):
        scale = 10.0**places
        if 2.0 * max(k - 1, 1) * top * scale >= 2.0**53:
            return None  # and for more places too
        sample = lengths[:4096]  # a wrong number of places shows in the first entries
        if not (np.rint(sample * scale) / scale == sample).all():
            continue
        units = np.rint(lengths * scale)
        if (units / scale == lengths).all():
            break
    else:
        return None
    # the longest shortest path: at most its own road where every road is given, else k - 1 roads
    most = int(units.max(initial=0.0))
    every_road = int(road.sum()) - int(np.trace(road)) == k * (k - 1)
    unreached = (most if every_road else max(k - 1, 1) * most) + 1
    dtype = next(t for t in (np.int16, np.int32, np.int64) if 2 * unreached <= np.iinfo(t).max)
    out = np.full((k, k), unreached, dtype=dtype)
    out[road] = units
    return out, places, unreached


def _floyd_warshall(weights: npt.NDArray[Any], rows: int = 0) -> npt.NDArray[Any]:
    """Floyd–Warshall in numpy, in place, ``rows`` rows at a time (0: a block of about 512 KB, which stays in the cache).

    In round ``via`` every length becomes ``min(d[i, j], d[i, via] + d[via, j])``;
    row ``via`` does not change in its own round, as ``d[via, via]`` is 0. As
    fast as scipy's (which reads a road of length 0 as no road), and a time
    limit can stop it between two blocks. ``weights`` may be integers (no
    sum may overflow their type) or floats.
    """
    import numpy as np

    k = len(weights)
    d = weights  # in place: the caller's matrix is its own (a 4 000-site copy is 128 MiB)
    np.fill_diagonal(d, 0)
    rows = rows or max(8, 2**19 // max(k * d.itemsize, 1))
    scratch = np.empty((rows, k), dtype=d.dtype)
    for via in range(k):
        through = d[via]
        for start in range(0, k, rows):
            block = d[start : start + rows]
            tmp = scratch[: len(block)]
            np.add(block[:, via, None], through, out=tmp)
            np.minimum(block, tmp, out=block)
    return d


def _dijkstra(weights: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """Dijkstra's algorithm from every site, a few sources at a time; a road of length 0 stays a road."""
    import numpy as np
    from scipy.sparse.csgraph import csgraph_from_masked, dijkstra

    k = len(weights)
    graph = csgraph_from_masked(np.ma.masked_invalid(weights))  # explicit zeros are roads
    out = np.empty((k, k))
    step = max(1, 2**25 // max(k * k, 1))
    for start in range(0, k, step):
        sources = np.arange(start, min(k, start + step))
        out[sources] = dijkstra(graph, directed=True, indices=sources)
    return out

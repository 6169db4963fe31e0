"""Reading instance files: YAML or JSON text to a validated :class:`Instance`.

Reading is kept apart from the problem data (:mod:`mocct_smt.model`), as
PyVRP keeps its readers apart from its problem data: this module knows about
files, text, line numbers and the rules of SPEC Section 1 as a user breaks
them; the model knows only valid instances.

Numbers are read exactly as written. PyYAML's own constructors turn ``0.1``
into a binary float and a 5000-digit integer into a ``ValueError``; here every
float scalar becomes a :class:`~decimal.Decimal` of its text, an over-long
number an :class:`OversizedNumber` (refused with the field's name and line),
and plain scalars are numbers exactly when YAML 1.2's core schema says so:
``1e3`` is a number (a string to YAML 1.1), ``1_000``, ``0b101`` and ``1:30``
are text (numbers to YAML 1.1), and the builder says so in its message. JSON goes through :func:`json.loads` with ``parse_float=Decimal``. The
builder then checks every number against :mod:`mocct_smt.limits` and keeps
masses and capacities as exact fractions.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping
from decimal import Decimal, InvalidOperation
from pathlib import Path
from typing import Any

import yaml

from .build import _YAML12_FLOAT, _YAML12_INT, OversizedNumber
from .errors import InstanceError
from .io import read_text
from .limits import MAX_DIGITS, MAX_NESTING
from .model import Combine, Instance, Mode

__all__ = ["OversizedNumber", "build_instance", "load_instance", "read_instance_text"]

# ---------------------------------------------------------------------- YAML


class _ExactLoader(yaml.SafeLoader):
    """PyYAML's safe loader, reading numbers exactly (see the module docstring)."""

    def construct_yaml_float(self, node: yaml.ScalarNode) -> Any:
        text = str(node.value)
        if sum(ch.isdigit() for ch in text) > MAX_DIGITS:
            return OversizedNumber(text)
        try:
            return Decimal(text)
        except InvalidOperation:
            # .inf, .nan (the builder refuses non-finite); an explicit !!float of other text
            return super().construct_yaml_float(node)

    def construct_yaml_int(self, node: yaml.ScalarNode) -> Any:
        text = str(node.value)
        if sum(ch.isalnum() for ch in text) > MAX_DIGITS:
            return OversizedNumber(text)
        if _YAML12_INT.match(text):
            base = {"0o": 8, "0x": 16}.get(text[:2], 10)
            return int(text[2:] if base != 10 else text, base)
        return super().construct_yaml_int(node)  # an explicit !!int of YAML 1.1 text


def _yaml12_resolvers() -> dict[Any, list[tuple[str, re.Pattern[str]]]]:
    """SafeLoader's implicit resolvers with YAML 1.2 core numbers instead of YAML 1.1's."""
    numbers = ("tag:yaml.org,2002:int", "tag:yaml.org,2002:float")
    out = {
        ch: [(tag, rx) for tag, rx in rules if tag not in numbers]
        for ch, rules in yaml.SafeLoader.yaml_implicit_resolvers.items()
    }
    for ch in "-+0123456789":  # an int before a float: 12 is an int
        out.setdefault(ch, []).append((numbers[0], _YAML12_INT))
    for ch in "-+0123456789.":
        out.setdefault(ch, []).append((numbers[1], _YAML12_FLOAT))
    return out


_ExactLoader.yaml_implicit_resolvers = _yaml12_resolvers()
_ExactLoader.add_constructor("tag:yaml.org,2002:float", _ExactLoader.construct_yaml_float)
_ExactLoader.add_constructor("tag:yaml.org,2002:int", _ExactLoader.construct_yaml_int)


def _too_deep(source: str, line: int | None = None, kind: str = "YAML") -> InstanceError:
    return InstanceError(
        source, "", f"malformed {kind}: nested more than {MAX_NESTING} levels deep, "
        "or an alias refers to itself", line,
    )


def _json_instance(text: str, source: str) -> Any:
    """``text`` read as JSON (duplicate keys refused), or ``None`` if it is not JSON."""

    def pairs(items: list[tuple[str, Any]]) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for k, v in items:
            if k in out:
                raise InstanceError(source, k, "given twice")
            out[k] = v
        return out

    def integer(text: str) -> Any:
        return OversizedNumber(text) if len(text) > MAX_DIGITS else int(text)

    def decimal(text: str) -> Any:
        return OversizedNumber(text) if len(text) > MAX_DIGITS + 10 else Decimal(text)

    try:
        data = json.loads(
            text, object_pairs_hook=pairs, parse_float=decimal, parse_int=integer,
            parse_constant=float,
        )
    except json.JSONDecodeError:
        return None
    except RecursionError:
        raise _too_deep(source, kind="JSON") from None
    _check_depth(data, source)
    return data


def _check_depth(data: Any, source: str) -> None:
    stack = [(data, 0)]
    while stack:
        value, depth = stack.pop()
        if depth > MAX_NESTING:
            raise _too_deep(source, kind="JSON")
        if isinstance(value, dict):
            stack.extend((v, depth + 1) for v in value.values())
        elif isinstance(value, list):
            stack.extend((v, depth + 1) for v in value)


def _compose(text: str, source: str) -> tuple[Any, dict[str, int]]:
    """Parse YAML, remember the line of every field path, and construct the data exactly."""
    loader: _ExactLoader | None = None
    try:
        try:
            loader = _ExactLoader(text)  # its reader refuses control characters at once
            root = loader.get_single_node()
        except RecursionError:
            kind = "JSON" if source.lower().endswith(".json") else "YAML"
            raise _too_deep(source, kind=kind) from None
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
        if root is None:
            return None, {}
        lines = _field_lines(root, source)
        try:
            data = loader.construct_document(root)
        except RecursionError:  # pragma: no cover - the depth is checked above
            raise _too_deep(source) from None
        except yaml.YAMLError as exc:
            mark = getattr(exc, "problem_mark", None)
            problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
            line = mark.line + 1 if mark is not None else None
            raise InstanceError(source, "", f"malformed YAML: {problem}", line) from None
        return data, lines
    finally:
        if loader is not None:
            loader.dispose()


def _field_lines(root: yaml.Node, source: str) -> dict[str, int]:
    """The line of every field path (``objects[2].mass``); refuses duplicate keys and deep nesting.

    Iterative, and each node is walked once even when aliases share it (an
    alias bomb stays linear), so no input can exhaust the stack or the clock.
    An alias inside its own anchor (``&a [*a]``) is refused.
    """
    lines: dict[str, int] = {}
    visited: set[int] = set()
    stack: list[tuple[yaml.Node, str, tuple[int, ...]]] = [(root, "", ())]
    while stack:
        node, path, above = stack.pop()
        line = node.start_mark.line + 1
        if id(node) in above:
            raise InstanceError(source, path, "malformed YAML: an alias refers to itself", line)
        if len(above) > MAX_NESTING:
            raise _too_deep(source, line)
        lines.setdefault(path, line)
        if id(node) in visited:
            continue
        visited.add(id(node))
        inner = (*above, id(node))
        if isinstance(node, yaml.MappingNode):
            seen: dict[str, int] = {}
            children = []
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
                lines.setdefault(here, key.start_mark.line + 1)
                children.append((value, here, inner))
            stack.extend(reversed(children))
        elif isinstance(node, yaml.SequenceNode):
            stack.extend(
                (item, f"{path}[{i}]", inner) for i, item in reversed(list(enumerate(node.value)))
            )
    return lines


def read_instance_text(text: str, source: str) -> tuple[Any, dict[str, int]]:
    """The mapping an instance file's text holds, and the line of every field path.

    Raises
    ------
    InstanceError
        For malformed YAML or JSON, duplicate keys, or nesting deeper than
        :data:`~mocct_smt.limits.MAX_NESTING`.
    """
    return _compose(text, source)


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
    text = read_text(p, lambda rule: InstanceError(source, "", rule))
    data, lines = read_instance_text(text, source)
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
        inst = build_instance(data, source=source, lines=lines, name=p.stem)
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


def build_instance(
    data: Any, *, source: str = "<dict>", lines: Mapping[str, int] | None = None, name: str | None = None
) -> Instance:
    """Build and validate an instance from a file's mapping: :meth:`Instance.from_dict`."""
    return Instance.from_dict(data, source=source, lines=lines, name=name)

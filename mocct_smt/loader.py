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

Speed. PyYAML's pure-Python reader builds a node and two marks for every
scalar: a 1 000-site matrix (a million entries) took 30 s. So a row of a
matrix written on one line is lifted out of the text and read whole
(:func:`_lift_rows`: a :class:`~mocct_smt.build.NumberRow`, or a split and a
table look-up per entry), and the rest is read by
libyaml where PyYAML has it and the text has nothing libyaml reads otherwise
(tabs, unusual line breaks, characters PyYAML refuses). Whatever that fast
reading refuses, or finds not to be a matrix's rows, is read again, whole,
by the pure-Python reader: every refusal is its own, with its message and
line, as before.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable, Iterator, Mapping, Sized
from decimal import Decimal, InvalidOperation
from pathlib import Path
from typing import Any

import yaml

from .build import _YAML12_FLOAT, _YAML12_INT, NumberRow, OversizedNumber
from .errors import InstanceError
from .io import read_text
from .limits import MAX_DIGITS, MAX_NESTING
from .model import Combine, Instance, Mode

__all__ = ["OversizedNumber", "build_instance", "load_instance", "read_instance_text"]

# ---------------------------------------------------------------------- YAML


def _int_value(text: str) -> Any:
    """A YAML 1.2 integer's value, or ``None`` for text only an explicit ``!!int`` makes an integer."""
    if sum(ch.isalnum() for ch in text) > MAX_DIGITS:
        return OversizedNumber(text)
    if _YAML12_INT.match(text):
        base = {"0o": 8, "0x": 16}.get(text[:2], 10)
        return int(text[2:] if base != 10 else text, base)
    return None


def _float_value(text: str) -> Any:
    """A YAML 1.2 float's value as a :class:`~decimal.Decimal` of its text, or ``None`` (``.inf``, ``.nan``)."""
    if sum(ch.isdigit() for ch in text) > MAX_DIGITS:
        return OversizedNumber(text)
    try:
        return Decimal(text)
    except InvalidOperation:
        return None


class _ExactNumbers:
    """What both YAML loaders share: numbers read exactly, and the rows :func:`_lift_rows` read.

    ``lifted`` maps the empty flow sequence left where a row was lifted out of
    the text to the row's values, which its sequence gets when it is built.
    """

    lifted: dict[yaml.Node, list[Any] | NumberRow] = {}  # noqa: RUF012 - set per loader in _compose_with

    def construct_yaml_float(self, node: yaml.ScalarNode) -> Any:
        value = _float_value(str(node.value))
        if value is None:  # .inf, .nan (the builder refuses non-finite); an explicit !!float of other text
            return yaml.constructor.SafeConstructor.construct_yaml_float(self, node)  # type: ignore[arg-type]
        return value

    def construct_yaml_int(self, node: yaml.ScalarNode) -> Any:
        value = _int_value(str(node.value))
        if value is None:  # an explicit !!int of YAML 1.1 text
            return yaml.constructor.SafeConstructor.construct_yaml_int(self, node)  # type: ignore[arg-type]
        return value

    def construct_yaml_seq(self, node: yaml.SequenceNode) -> NumberRow | Iterator[list[Any]]:
        row = self.lifted.get(node)
        if isinstance(row, NumberRow):
            return row  # a value, not a generator: PyYAML takes either
        return self._sequence(node, row)

    def _sequence(self, node: yaml.SequenceNode, row: list[Any] | None) -> Iterator[list[Any]]:
        data: list[Any] = []
        yield data
        if row is not None:
            data.extend(row)
        else:
            data.extend(yaml.constructor.SafeConstructor.construct_sequence(self, node))  # type: ignore[arg-type]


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


_RESOLVERS = _yaml12_resolvers()


def _exact(base: type[Any]) -> type[yaml.SafeLoader]:
    """``base`` (PyYAML's safe loader, or libyaml's) reading numbers exactly and building lifted rows."""
    cls: Any = type(f"_Exact{base.__name__}", (_ExactNumbers, base), {})
    cls.yaml_implicit_resolvers = _RESOLVERS
    cls.add_constructor("tag:yaml.org,2002:float", _ExactNumbers.construct_yaml_float)
    cls.add_constructor("tag:yaml.org,2002:int", _ExactNumbers.construct_yaml_int)
    cls.add_constructor("tag:yaml.org,2002:seq", _ExactNumbers.construct_yaml_seq)
    return cls


#: The pure-Python reader: the reference, whose messages every refusal gives.
_ExactLoader = _exact(yaml.SafeLoader)
#: libyaml's reader (about ten times faster), where PyYAML was built with it.
_FastLoader = _exact(yaml.CSafeLoader) if getattr(yaml, "__with_libyaml__", False) else None
#: Text libyaml reads otherwise than PyYAML: tabs as separation (PyYAML refuses
#: some), line breaks other than \n and \r\n (lines could count otherwise), and
#: characters PyYAML's reader refuses (surrogates too, which libyaml cannot encode).
_NOT_FOR_LIBYAML = re.compile(r"[\t\x85\u2028\u2029]|\r(?!\n)|" + yaml.reader.Reader.NON_PRINTABLE.pattern)
#: The ASCII characters both read alike: printable ones, \n and \r (in \r\n).
_ALIKE_ASCII = bytes([10, 13, *range(32, 127)])


def _libyaml_reads_alike(text: str) -> bool:
    """Whether libyaml reads ``text`` as PyYAML does (no character of :data:`_NOT_FOR_LIBYAML`)."""
    if not text.isascii():
        return not _NOT_FOR_LIBYAML.search(text)
    # the usual file: a byte table is twenty times faster than the regular expression
    return not text.encode("ascii").translate(None, _ALIKE_ASCII) and text.count("\r") == text.count("\r\n")


#: A row of a distances matrix: a flow sequence of plain numbers (and nulls) on
#: one line, wherever it is (``- [0, 12]`` as ``mocct-smt import`` writes it,
#: ``[[0, 12], [12, 0]]`` as the SPEC's example, a JSON file's ``[0, 12],``).
_ROW = re.compile(r"\[([-+.,0-9eE ~nulNUL]+)\]")
#: The tags a lifted row's entries may have, and their values as the loader builds them.
_ROW_TAGS: dict[str, Callable[[str], Any]] = {
    "tag:yaml.org,2002:int": _int_value,
    "tag:yaml.org,2002:float": _float_value,
    "tag:yaml.org,2002:null": lambda _: None,
}


#: A row's text that is a :class:`~mocct_smt.build.NumberRow`: unsigned integers and
#: decimals without exponent (at most 30 + 29 digits: never an OversizedNumber) and nulls.
_NUMBER = r"(?:[0-9]{1,30}(?:\.[0-9]{0,29})?|\.[0-9]{1,29}|null|Null|NULL|~)"
_NUMBER_ROW = re.compile(rf" *{_NUMBER} *(?:, *{_NUMBER} *)*")


class _NotARow(Exception):
    """A token of a candidate row that is not a plain number or null."""


class _RowValues(dict[str, Any]):
    """Token -> the value the loader would build for it (its numbers repeat, so each is built once)."""

    def __missing__(self, entry: str) -> Any:
        token = entry.strip(" ")  # " 12" after ", ": a key of its own, the value of "12"
        if token != entry:
            value = self[token]
            self._keep(entry, value)
            return value
        if not token or " " in token:  # "[1, , 2]" and "[1 2]" are no rows of numbers
            raise _NotARow(token)
        tag = next(
            (tag for tag, rx in _RESOLVERS.get(token[0], []) + _RESOLVERS.get(None, []) if rx.match(token)),
            None,
        )
        build = _ROW_TAGS.get(tag or "")
        value = build(token) if build else None
        if build is None or (value is None and tag != "tag:yaml.org,2002:null"):
            raise _NotARow(token)
        self._keep(token, value)
        return value

    def _keep(self, key: str, value: Any) -> None:
        if len(self) < 100_000:  # a table of distinct decimals would only grow
            self[key] = value


def _lift_rows(text: str) -> tuple[str, dict[tuple[int, int], list[Any] | NumberRow]]:
    """``text`` with every row of numbers emptied (``[1, 2]`` becomes ``[]``), and the rows' values.

    The values are those the loader would build, keyed by the position (line
    and column, from 0) of the row's ``[``: a row is read with one split and a
    table look-up per entry, where YAML builds a node and a mark for each.
    :func:`_lifted_nodes` then checks that every emptied row is a node (a row
    of ``distances.matrix``, or coordinates); if one is not, the text is read whole.
    """
    if "\r" in text and text.count("\r") != text.count("\r\n"):
        return text, {}  # a lone \r breaks a line for YAML, not for this count of lines
    values = _RowValues()
    rows: dict[tuple[int, int], list[Any] | NumberRow] = {}
    pieces: list[str] = []
    done = line = counted = shift = 0
    for m in _ROW.finditer(text):
        row: list[Any] | NumberRow
        if _NUMBER_ROW.fullmatch(m[1]):
            row = NumberRow(text, m.start(1), m.end(1))  # read whole by the builder, not entry by entry here
        else:
            try:
                row = list(map(values.__getitem__, m[1].split(",")))
            except _NotARow:
                continue
        newlines = text.count("\n", counted, m.start())
        line, counted = line + newlines, m.start()
        shift = shift if not newlines else 0  # what rows lifted before this one on its line took out of it
        rows[line, m.start() - text.rfind("\n", 0, m.start()) - 1 - shift] = row  # its column in the lifted text
        shift += len(m[1])
        pieces.append(text[done : m.start(1)])
        done = m.end(1)
    if not rows:
        return text, {}
    pieces.append(text[done:])
    return "".join(pieces), rows


def _lifted_nodes(
    root: yaml.Node, rows: dict[tuple[int, int], list[Any] | NumberRow]
) -> dict[yaml.Node, list[Any] | NumberRow]:
    """The empty sequences where rows were lifted, each with its row's values.

    A row of ``distances.matrix`` keeps its :class:`~mocct_smt.build.NumberRow`;
    any other (coordinates ``[10, 20]``) gets the list of its values, as the
    YAML reader builds them. Every node is visited once (aliases share them).

    Raises
    ------
    _NotARow
        An emptied row is no node (it was inside a string or a comment, say):
        the text must be read whole.
    """
    matrix = _matrix_rows(root)
    found: dict[yaml.Node, list[Any] | NumberRow] = {}
    seen: set[int] = set()
    stack = [root]
    while stack:
        node = stack.pop()
        if id(node) in seen:
            row = found.get(node)
            if isinstance(row, NumberRow):  # an alias of a matrix row: a list, as where else it is used
                found[node] = row.values()
            continue
        seen.add(id(node))
        if isinstance(node, yaml.MappingNode):
            stack.extend(part for pair in node.value for part in pair)
        elif isinstance(node, yaml.SequenceNode):
            stack.extend(node.value)
            row = None if node.value else rows.get((node.start_mark.line, node.start_mark.column))
            if row is not None:
                found[node] = row.values() if isinstance(row, NumberRow) and id(node) not in matrix else row
    if len(found) != len(rows):
        raise _NotARow("a lifted row that is no node")
    return found


def _matrix_rows(root: yaml.Node) -> set[int]:
    """The ids of the nodes that are rows of ``distances.matrix``."""
    out: set[int] = set()
    for key, value in root.value if isinstance(root, yaml.MappingNode) else ():
        if not (isinstance(key, yaml.ScalarNode) and key.value == "distances" and isinstance(value, yaml.MappingNode)):
            continue
        for key2, matrix in value.value:
            if isinstance(key2, yaml.ScalarNode) and key2.value == "matrix" and isinstance(matrix, yaml.SequenceNode):
                out.update(id(item) for item in matrix.value)
    return out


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
            if value and depth >= MAX_NESTING:
                raise _too_deep(source, kind="JSON")
            # only the containers: a matrix's million numbers are one level deeper, and no more
            stack.extend((v, depth + 1) for v in value if type(v) is dict or type(v) is list)


def _compose(text: str, source: str) -> tuple[Any, dict[str, int]]:
    """Parse YAML, remember the line of every field path, and construct the data exactly.

    A valid file is read fast: its rows of numbers lifted out of the text
    (:func:`_lift_rows`), the rest by libyaml where PyYAML has it and reads the
    text alike. Anything that reading refuses is read again, whole, by
    PyYAML's pure-Python reader, so that every refusal is the reference's,
    with its message and line.
    """
    fast = _FastLoader if _FastLoader is not None and _libyaml_reads_alike(text) else None
    lifted, rows = _lift_rows(text)
    if fast is not None or rows:
        try:
            return _read(fast or _ExactLoader, lifted, rows, source)
        except (yaml.YAMLError, InstanceError, RecursionError, _NotARow, UnicodeError):
            pass  # the reference below says what is wrong, or reads the rows that are no matrix's
    return _reference(text, source)


def _read(
    cls: type[yaml.SafeLoader], text: str, rows: dict[tuple[int, int], list[Any] | NumberRow], source: str
) -> tuple[Any, dict[str, int]]:
    """``text`` read by ``cls``, the lifted ``rows`` put back; any refusal raised as it comes."""
    loader: Any = cls(text)
    try:
        root = loader.get_single_node()
        if root is None:
            if rows:
                raise _NotARow("rows in an empty document")
            return None, {}
        loader.lifted = _lifted_nodes(root, rows) if rows else {}
        lines = _field_lines(root, source, loader.lifted)
        return loader.construct_document(root), lines
    finally:
        loader.dispose()


def _reference(text: str, source: str) -> tuple[Any, dict[str, int]]:
    """``text`` read whole by PyYAML's pure-Python reader: every refusal as a one-line :class:`InstanceError`."""
    loader: Any = None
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


def _field_lines(
    root: yaml.Node, source: str, lifted: Mapping[yaml.Node, Sized] | None = None
) -> dict[str, int]:
    """The line of every field path (``objects[2].mass``); refuses duplicate keys and deep nesting.

    Iterative, and each node is walked once even when aliases share it (an
    alias bomb stays linear), so no input can exhaust the stack or the clock.
    An alias inside its own anchor (``&a [*a]``) is refused. The entries of a
    row lifted out of the text (``lifted``: :func:`_lift_rows`) have no nodes:
    they fall back to their row's line, which is the line of the row's key
    unless the row starts on a later line (``at:`` then ``[10, 20]`` below
    it); only there are the entries' lines written, as the whole reading
    gives them.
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
                row = lifted.get(value) if lifted else None
                if row is not None and value.start_mark.line != key.start_mark.line:
                    for i in range(len(row)):
                        lines.setdefault(f"{here}[{i}]", value.start_mark.line + 1)
                children.append((value, here, inner))
            stack.extend(reversed(children))
        elif isinstance(node, yaml.SequenceNode):
            stack.extend(
                (item, f"{path}[{i}]", inner) for i, item in reversed(list(enumerate(node.value)))
            )
    return lines


def read_instance_text(text: str, source: str) -> tuple[Any, dict[str, int]]:
    """The mapping an instance file's text holds, and the line of every field path.

    The entries of a row of ``distances.matrix`` written on one line
    (``- [0, 12, null]``) have no line of their own: they are on their row's
    line, which :meth:`~mocct_smt.build.InstanceBuilder.fail` falls back to.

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
    data = _plain_json(text)
    if data is not None:
        try:
            return _instance(data, {}, source, p.stem, mode, combine, horizon)
        except InstanceError:
            pass  # read again below, as YAML: the refusal with its line
    data, lines = read_instance_text(text, source)
    return _instance(data, lines, source, p.stem, mode, combine, horizon)


def _instance(
    data: Any,
    lines: Mapping[str, int],
    source: str,
    stem: str,
    mode: Mode | str | None,
    combine: Combine | str | None,
    horizon: int | str | None,
) -> Instance:
    """The instance of a file's ``data``, with the command line's overrides (:func:`load_instance`)."""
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
        inst = build_instance(data, source=source, lines=lines, name=stem)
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


class _NotPlain(Exception):
    """A JSON text that YAML might read otherwise (``NaN``, a key given twice)."""


def _plain_json(text: str) -> Any:
    """``text`` read by :func:`json.loads` (C, fast), if it is JSON that the YAML reader reads to the same data.

    That is JSON of printable ASCII without an escape (YAML's double-quoted
    strings and JSON's differ in their escapes), without ``NaN`` or
    ``Infinity`` (text to YAML) and without a key given twice, its numbers
    built as the YAML reader builds them. ``None`` otherwise: the caller
    reads the text as YAML. Parsed this way the data has no line numbers, so
    a file that breaks a rule is read again as YAML for its message.
    """
    plain = text.isascii() and not text.encode("ascii").translate(None, _ALIKE_ASCII + b"\t")
    if not (plain and text.lstrip().startswith("{")) or "\\" in text:
        return None

    def pairs(items: list[tuple[str, Any]]) -> dict[str, Any]:
        out = dict(items)
        if len(out) != len(items):
            raise _NotPlain("a key given twice")
        return out

    def constant(name: str) -> Any:
        raise _NotPlain(name)

    def integer(token: str) -> Any:
        return int(token) if len(token) <= MAX_DIGITS else _int_value(token)

    def decimal(token: str) -> Any:
        return Decimal(token) if len(token) <= MAX_DIGITS else _float_value(token)

    try:
        data = json.loads(text, object_pairs_hook=pairs, parse_float=decimal, parse_int=integer,
                          parse_constant=constant)
        _check_depth(data, "")
    except (ValueError, _NotPlain, RecursionError, InstanceError):
        return None
    return data


def build_instance(
    data: Any, *, source: str = "<dict>", lines: Mapping[str, int] | None = None, name: str | None = None
) -> Instance:
    """Build and validate an instance from a file's mapping: :meth:`Instance.from_dict`."""
    return Instance.from_dict(data, source=source, lines=lines, name=name)

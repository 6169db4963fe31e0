"""Typed engine options: one frozen dataclass per engine, read from a mapping.

The command line, the Python API (``solve(..., **options)``), ``auto`` (for
the engines it runs) and ``batch`` (a sweep's ``options``) all hand an engine
its options as a mapping of names to JSON-like values. Each engine declares
what it accepts as a subclass of :class:`Options`; :meth:`Options.parse` turns
the mapping into that class, so that an unknown name or a value of the wrong
kind is one clear :class:`~mocct_smt.errors.EngineOptionError` (a usage error,
exit code 2 on the command line) in every engine, before any work is done.

Values are taken as written (``True``, ``3``, ``0.5``, ``"sites"``) or as the
text a command line or a CSV cell gives (``"true"``, ``"3"``, ``"0.5"``).
"""

from __future__ import annotations

import dataclasses
import difflib
import enum
import math
import types
import typing
from collections.abc import Mapping
from typing import Any, ClassVar, TypeVar

from ..errors import EngineOptionError

__all__ = ["Options"]

OptionsT = TypeVar("OptionsT", bound="Options")

_NONE = type(None)


@dataclasses.dataclass(frozen=True)
class Options:
    """Base of every engine's options class.

    Subclasses are frozen dataclasses whose fields are the options, with
    their defaults. Field types may be ``bool``, ``int``, ``float``, ``str``,
    an :class:`enum.Enum` whose values are texts (read from a member or its
    value), ``tuple[str, ...]``, ``Any`` and ``X | None``; checks beyond the type
    (ranges, names) go in the subclass's :meth:`check`, which raises
    :class:`~mocct_smt.errors.EngineOptionError` through :meth:`fail`.
    """

    engine: ClassVar[str] = "?"

    @classmethod
    def names(cls) -> tuple[str, ...]:
        """The option names this engine accepts."""
        return tuple(f.name for f in dataclasses.fields(cls))

    @classmethod
    def parse(cls: type[OptionsT], values: Mapping[str, Any] | None = None) -> OptionsT:
        """The options in ``values``, checked and converted to their declared types.

        Raises
        ------
        EngineOptionError
            An option the engine does not have, or a value of the wrong kind.
        """
        values = dict(values or {})
        unknown = sorted(set(values) - set(cls.names()))
        if unknown:
            raise EngineOptionError(cls._unknown_message(unknown[0]))
        hints = typing.get_type_hints(cls)
        kwargs = {name: cls._convert(name, hints[name], value) for name, value in values.items()}
        options = cls(**kwargs)
        options.check()
        return options

    def check(self) -> None:
        """Checks beyond the types (ranges, names); the base has none."""

    def fail(self, name: str, rule: str, value: Any) -> typing.NoReturn:
        """Raise the one-line error for option ``name``: it ``rule``, not ``value``."""
        raise EngineOptionError(f"engine '{self.engine}': option {name} must be {rule}, not {value!r}")

    def changed(self) -> dict[str, Any]:
        """The options that differ from their defaults (what a report shows)."""
        default = type(self)()
        return {n: getattr(self, n) for n in self.names() if getattr(self, n) != getattr(default, n)}

    @classmethod
    def _unknown_message(cls, name: str) -> str:
        close = difflib.get_close_matches(name, cls.names(), n=1, cutoff=0.6)
        hint = f"; did you mean '{close[0]}'?" if close else ""
        known = ", ".join(sorted(cls.names())) or "none"
        return f"engine '{cls.engine}' has no option '{name}'{hint} (its options: {known})"

    @classmethod
    def _convert(cls, name: str, hint: Any, value: Any) -> Any:
        """``value`` as type ``hint``, or the usage error naming the option."""
        try:
            return _as(hint, value)
        except (TypeError, ValueError):
            raise EngineOptionError(
                f"engine '{cls.engine}': option {name} must be {_describe(hint)}, not {value!r}"
            ) from None


def _as(hint: Any, value: Any) -> Any:
    """Convert ``value`` to ``hint`` (raises TypeError/ValueError when it is not one)."""
    if hint is Any:
        return value
    args = typing.get_args(hint)
    if isinstance(hint, types.UnionType) or typing.get_origin(hint) is typing.Union:
        is_none = value is None or (isinstance(value, str) and value.lower() in ("none", "null"))
        if is_none and _NONE in args:
            return None
        errors: list[Exception] = []
        for arm in (a for a in args if a is not _NONE):
            try:
                return _as(arm, value)
            except (TypeError, ValueError) as exc:
                errors.append(exc)
        raise TypeError(str(errors))
    if typing.get_origin(hint) is tuple:
        items = value.split(",") if isinstance(value, str) else value
        if not isinstance(items, list | tuple):
            raise TypeError("not a list")
        return tuple(_as(args[0], v.strip() if isinstance(v, str) else v) for v in items)
    if isinstance(hint, type) and issubclass(hint, enum.Enum):
        return _enum(hint, value)
    return _SCALARS[hint](value)


def _enum(hint: type[enum.Enum], value: Any) -> enum.Enum:
    """The member of ``hint`` that ``value`` is or names (its value, any case)."""
    if isinstance(value, hint):
        return value
    if isinstance(value, str):
        for member in hint:
            if str(member.value).lower() == value.strip().lower():
                return member
    raise ValueError("not one of the choices")


def _bool(value: Any) -> bool:
    if isinstance(value, bool):
        return value
    if isinstance(value, str) and value.lower() in ("true", "false"):
        return value.lower() == "true"
    raise TypeError("not a boolean")


def _int(value: Any) -> int:
    if isinstance(value, bool):
        raise TypeError("a boolean is not a number")
    if isinstance(value, int):
        return value
    if isinstance(value, float) and value.is_integer():
        return int(value)
    if isinstance(value, str):
        return int(value.strip())
    raise TypeError("not a whole number")


def _float(value: Any) -> float:
    if isinstance(value, bool):
        raise TypeError("a boolean is not a number")
    if isinstance(value, int | float):
        number = float(value)
    elif isinstance(value, str):
        number = float(value.strip())
    else:
        raise TypeError("not a number")
    if math.isnan(number):
        raise ValueError("NaN")
    return number


def _str(value: Any) -> str:
    if not isinstance(value, str):
        raise TypeError("not a text")
    return value


_SCALARS: dict[Any, Any] = {bool: _bool, int: _int, float: _float, str: _str}


def _describe(hint: Any) -> str:
    """How a type reads in an error message."""
    names = {bool: "true or false", int: "a whole number", float: "a number", str: "a text"}
    if hint in names:
        return names[hint]
    if isinstance(hint, type) and issubclass(hint, enum.Enum):
        return "one of " + ", ".join(str(m.value) for m in hint)
    args = typing.get_args(hint)
    if typing.get_origin(hint) is tuple:
        return f"a list of {_describe(args[0]).removeprefix('a ')}s"
    if args:
        return " or ".join("none" if a is _NONE else _describe(a) for a in args)
    return str(hint)

"""Deterministic PDDL names for instance ids, with the map back.

PDDL names are case-insensitive and must start with a letter, while instance
ids are case-sensitive and may start with ``_``. Each name is therefore a kind
prefix, the element's index (which alone makes it unique) and a lower-cased,
sanitised copy of the id for readability: robot ``r1`` becomes ``r0-r1``,
site ``G_1`` becomes ``s4-g-1``. The same instance always gets the same names.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

__all__ = ["NameMap", "pddl_name"]

_BAD = re.compile(r"[^a-z0-9-]")


def pddl_name(prefix: str, index: int, ident: str) -> str:
    """The PDDL name of element ``index`` of a kind (``r``, ``s``, ``o``, ``l``).

    Parameters
    ----------
    prefix
        One lower-case letter naming the kind.
    index
        The element's index in the instance (makes the name unique).
    ident
        The instance id, kept (sanitised) for readability.

    Returns
    -------
    str
        A name of letters, digits and ``-`` starting with ``prefix``.
    """
    return f"{prefix}{index}-{_BAD.sub('-', ident.lower())}"


@dataclass
class NameMap:
    """Two-way map between PDDL names and instance elements.

    Attributes
    ----------
    to_pddl
        ``(kind, index)`` to PDDL name; kinds are ``robot``, ``site``,
        ``object``, ``level``.
    from_pddl
        PDDL name to ``(kind, index)``.
    """

    to_pddl: dict[tuple[str, int], str] = field(default_factory=dict)
    from_pddl: dict[str, tuple[str, int]] = field(default_factory=dict)

    def add(self, kind: str, index: int, name: str) -> str:
        """Record ``name`` for element ``index`` of ``kind``; returns ``name``."""
        if name in self.from_pddl:  # pragma: no cover - the index makes names unique
            raise ValueError(f"duplicate PDDL name {name}")
        self.to_pddl[(kind, index)] = name
        self.from_pddl[name] = (kind, index)
        return name

    def name(self, kind: str, index: int) -> str:
        """The PDDL name of element ``index`` of ``kind``."""
        return self.to_pddl[(kind, index)]

    def element(self, name: str) -> tuple[str, int]:
        """The ``(kind, index)`` of a PDDL name (case-insensitive, as PDDL is)."""
        return self.from_pddl[name.lower()]

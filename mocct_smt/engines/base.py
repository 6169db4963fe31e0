"""What every engine is called with."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

__all__ = ["EngineOptions"]


@dataclass(frozen=True)
class EngineOptions:
    """Options every engine accepts (each ignores what does not apply to it).

    Attributes
    ----------
    time_limit
        Wall-clock seconds; at the limit the best plan so far is returned.
    max_expanded
        For search engines, a limit on expanded states.
    memory_limit
        For search engines, a limit on the process's resident memory in MB
        (``None``: half the machine's RAM; ``math.inf``: none); at the limit
        the best plan so far is returned.
    extra
        Engine-specific options.
    """

    time_limit: float | None = None
    max_expanded: int | None = None
    extra: dict[str, Any] = field(default_factory=dict)
    memory_limit: float | None = None

"""Small instances of the cooperative shape for the tests of :mod:`mocct_smt.trips`."""

from __future__ import annotations

from mocct_smt import Instance
from mocct_smt.generate import cooperative_instance, generate_instance


def coop(n: int = 8, m: int = 2, seed: int = 0, combine: str = "max", **kw: object) -> Instance:
    """A cooperative instance (``generate --family cooperative``)."""
    return Instance.from_dict(cooperative_instance(n, m, seed, combine=combine, **kw))  # type: ignore[arg-type]


def fig5(n: int = 8, seed: int = 0) -> Instance:
    """The paper's Figure 5 setting (2 robots, mass 1, ``max``)."""
    return Instance.from_dict(generate_instance(n, 2, seed))


#: A mix of shapes: both combines, 2-4 robots, spread robots, two goals, heavy objects.
SHAPES = {
    "coop8-max": lambda: coop(8, 2, 0, "max"),
    "coop8-sum": lambda: coop(8, 2, 1, "sum"),
    "coop10-m3-sum": lambda: coop(10, 3, 2, "sum", clusters=2),
    "coop9-m4-spread-2goals": lambda: coop(9, 4, 3, "max", robots_at="spread", goals=2),
    "coop8-heavy": lambda: coop(8, 3, 4, "sum", heavy=0.5, radius=80.0),
    "fig5-7": lambda: fig5(7, 1),
}

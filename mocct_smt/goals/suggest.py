"""Did-you-mean suggestions for unknown names, by edit distance.

One rule for every unknown name (instance fields, site, robot, object and tag
names, in instance files and goals): suggest the known name at the smallest
Levenshtein distance when that distance is at most 2 and changes at most half
of the longer name's characters (``G2`` → ``G1``, ``o3`` → ``o1``, ``pnk`` →
``pink``; but ``box`` does not become ``o1``, nor ``x`` anything: a suggestion
that rewrites most of a name is noise), ties going to the name nearest when
case is ignored (``g1`` → ``G1``, not ``o1``), then to the longest shared prefix; otherwise the closest name by :mod:`difflib`'s similarity,
which catches longer names with more typos.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable

__all__ = ["closest_name", "edit_distance"]

#: Largest edit distance that always earns a suggestion.
MAX_EDITS = 2
#: Names longer than this are not compared character by character (hostile input).
_MAX_COMPARED = 200


def edit_distance(a: str, b: str) -> int:
    """Levenshtein distance: the fewest insertions, deletions and substitutions turning ``a`` into ``b``."""
    if len(a) < len(b):
        a, b = b, a
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, start=1):
        current = [i]
        for j, cb in enumerate(b, start=1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb)))
        previous = current
    return previous[-1]


def _common_prefix(a: str, b: str) -> int:
    n = 0
    for x, y in zip(a, b, strict=False):
        if x != y:
            break
        n += 1
    return n


def closest_name(name: str, candidates: Iterable[str]) -> str | None:
    """The known name ``name`` was most likely meant to be, or ``None``.

    Parameters
    ----------
    name
        The unknown name.
    candidates
        The known names, in the order ties are broken.
    """
    known = [c for c in candidates if c != name]
    if not known or len(name) > _MAX_COMPARED:
        return None
    best: tuple[int, int, int] | None = None
    choice: str | None = None
    for c in known:
        if abs(len(c) - len(name)) > MAX_EDITS:
            continue
        d = edit_distance(name, c)
        if d > MAX_EDITS or 2 * d > max(len(name), len(c)):
            continue
        # ties go to the name nearest ignoring case (g1 -> G1, not o1), then to
        # the one sharing the longest prefix (G2 -> G1, not o2)
        key = (d, edit_distance(name.casefold(), c.casefold()), -_common_prefix(name, c))
        if best is None or key < best:
            best, choice = key, c
    if choice is not None:
        return choice
    found = difflib.get_close_matches(name, known, n=1)
    return found[0] if found else None

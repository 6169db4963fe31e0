"""Set partitions, for the bounds that enumerate the groupings of a few bundles.

A neutral helper (no bound lives here): the search heuristic's delivery
groups (:mod:`mocct_smt.bounds.delivery`) and the encoding's own
(:mod:`mocct_smt.encode.groups`) both use it, and stay independent of each other.
"""

from __future__ import annotations

import itertools
from typing import TypeVar

__all__ = ["set_partitions"]

T = TypeVar("T")


def set_partitions(items: tuple[T, ...], k: int) -> list[list[tuple[T, ...]]]:
    """The partitions of ``items`` into ``k`` non-empty blocks, each block in the items' order.

    Parameters
    ----------
    items
        The items (few: the enumeration is over ``k ** len(items)`` labellings).
    k
        The number of blocks.

    Returns
    -------
    list
        Each partition once, its blocks ordered by their first item.
    """
    out: list[list[tuple[T, ...]]] = []
    for labels in itertools.product(range(k), repeat=len(items)):
        # canonical labelling: block i first appears before block i + 1
        firsts = [labels.index(i) if i in labels else -1 for i in range(k)]
        if -1 in firsts or firsts != sorted(firsts):
            continue
        out.append([tuple(x for x, lab in zip(items, labels, strict=True) if lab == i) for i in range(k)])
    return out

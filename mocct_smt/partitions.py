"""Set partitions, for the bounds that enumerate the groupings of a few bundles.

A neutral helper (no bound lives here): the search heuristic's delivery
groups (:mod:`mocct_smt.bounds.delivery`) and the encoding's own
(:mod:`mocct_smt.encode.groups`) both use it, and stay independent of each other.
"""

from __future__ import annotations

from typing import TypeVar

from more_itertools import set_partitions as _set_partitions

__all__ = ["set_partitions"]

T = TypeVar("T")


def set_partitions(items: tuple[T, ...], k: int) -> list[list[tuple[T, ...]]]:
    """The partitions of ``items`` into ``k`` non-empty blocks, each block in the items' order.

    ``more_itertools.set_partitions`` builds each partition once (the
    Stirling number ``S(n, k)`` of them), where enumerating the ``k ** n``
    labellings and keeping the canonical ones cost 10 to 5 000 times as much
    at four to seven items.

    Parameters
    ----------
    items
        The items (few: there are ``S(n, k)`` partitions).
    k
        The number of blocks.

    Returns
    -------
    list
        Each partition once, in ``more_itertools``'s order (the callers take
        a minimum over them and over every order of the blocks).
    """
    return [[tuple(block) for block in part] for part in _set_partitions(items, k)]

"""Tests of mocct_smt.partitions: every set partition into k blocks, once, against the labelling definition."""

from __future__ import annotations

import itertools

import pytest

from mocct_smt.partitions import set_partitions

#: Stirling numbers of the second kind S(n, k) (OEIS A008277), where k is neither 1 nor n
STIRLING = {
    (3, 2): 3, (4, 2): 7, (4, 3): 6, (5, 2): 15, (5, 3): 25, (5, 4): 10,
    (6, 3): 90, (6, 4): 65, (7, 3): 301, (7, 4): 350, (7, 5): 140,
}


def _by_labels(items: tuple[str, ...], k: int) -> set[frozenset[tuple[str, ...]]]:
    """The partitions as the k ** n labellings with every label used, each block in the items' order."""
    out = set()
    for labels in itertools.product(range(k), repeat=len(items)):
        if set(labels) == set(range(k)):
            out.add(frozenset(tuple(x for x, lab in zip(items, labels, strict=True) if lab == i) for i in range(k)))
    return out


@pytest.mark.parametrize("n", range(1, 8))
def test_every_partition_once_with_blocks_in_the_items_order(n: int) -> None:
    """Tests that set_partitions gives each partition of n items into k blocks exactly once (S(n, k) of them),
    with k non-empty blocks whose items keep their order, for every k."""
    items = tuple("abcdefg"[:n])
    for k in range(1, n + 1):
        got = set_partitions(items, k)
        assert all(len(p) == k and all(b and list(b) == sorted(b) for b in p) for p in got)
        as_sets = [frozenset(p) for p in got]
        assert len(set(as_sets)) == len(as_sets)  # no partition twice
        assert set(as_sets) == _by_labels(items, k)
        if (n, k) in STIRLING:
            assert len(got) == STIRLING[n, k]
    assert set_partitions(items, n + 1) == []

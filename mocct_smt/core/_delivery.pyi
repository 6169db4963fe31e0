from collections.abc import Callable, Collection, Mapping, Sequence

from ..steps import State

Leaves = tuple[tuple[int, int], ...]

class CPartition:
    def __init__(
        self,
        price: Callable[[Leaves], float],
        cmax: int,
        max_memo: int,
        check: Callable[[], None],
        n_sites: int = ...,
        n_obj: int = ...,
        total_mass: int = ...,
        share: CPartition | None = ...,
    ) -> None: ...
    def __call__(self, bundles: Leaves) -> float: ...

class CGroupPrice:
    def __init__(
        self,
        hubs: Sequence[int],
        w: Sequence[Sequence[float]],
        phi: Sequence[float],
        near: Mapping[int, Sequence[int]],
        c1: int,
        c2: int,
        a_s: float,
        a_p: float,
        perimeter: Callable[[Sequence[int]], float],
        check: Callable[[], None],
        partitions: Mapping[int, Mapping[int, Sequence[Sequence[tuple[int, ...]]]]],
        permutations: Mapping[int, Sequence[tuple[int, ...]]],
    ) -> None: ...
    def __call__(self, leaves: Leaves) -> float: ...

class CDeliveryBound:
    def __init__(
        self,
        n_obj: int,
        n_sites: int,
        masses: Sequence[int],
        allowed: Collection[int],
        ends: Collection[int],
        phi: Sequence[float],
        mean: float,
        by_mean: Callable[[Leaves], float],
        by_one: Callable[[Leaves], float] | None,
    ) -> None: ...
    def __call__(self, s: State) -> float: ...
    def objects_part(self, obj_site: tuple[int, ...]) -> tuple[float, float]: ...
    def delivery_form(self) -> tuple[tuple[float, ...], float]: ...

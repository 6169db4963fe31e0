from collections.abc import Callable, Iterable, Sequence

from ..steps import State

class CCountCost:
    def __init__(
        self,
        n_sites: int,
        n_obj: int,
        nn: int,
        ncol: int,
        n_v: int,
        dist: Sequence[Sequence[float]],
        cls: Sequence[int],
        to_named: Sequence[Sequence[float]],
        named_col: Sequence[int],
        leave: Sequence[float],
        matrices: Sequence[Sequence[int]],
        check: Callable[[], None],
    ) -> None: ...
    def cost(self, s: State, robots: Iterable[int], blocked_mask: int) -> float: ...

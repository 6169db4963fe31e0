from collections.abc import Callable, Sequence

from ..steps import State

class CheapTerms:
    def __init__(
        self,
        n_sites: int,
        n_obj: int,
        n_req: int,
        dist: Sequence[Sequence[float]],
        req: Sequence[tuple[int, frozenset[int]]],
        to_allowed: dict[int, tuple[float, ...]],
        leave: Sequence[float],
        masses: Sequence[int],
        max_cap: int,
        max_solo: int,
        two_robots: bool,
        combine_max: bool,
        use_req: bool,
        use_pair: bool,
        req_impossible: bool,
        k: float,
        goal_test: Callable[[tuple[int, ...]], bool],
    ) -> None: ...
    def __call__(self, s: State) -> tuple[float, bool]: ...

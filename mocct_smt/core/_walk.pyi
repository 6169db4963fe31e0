from collections.abc import Callable, Sequence

MAX_SITES: int

class CWalks:
    def __init__(
        self,
        n: int,
        dist: Sequence[Sequence[float]],
        to_end: Sequence[float] | None,
        combine_max: bool,
        check: Callable[[], None],
    ) -> None: ...
    def walks(self, mask: int, shared: int, pos: tuple[int, ...]) -> float: ...
    def trial(
        self,
        mask: int,
        shared: int,
        pos: tuple[int, ...],
        budget: int,
        until: float,
        clock: Callable[[], float],
        over: type[Exception],
    ) -> float: ...

from collections.abc import Sequence

from ..model import Instance
from ..steps import State
from .partial import PartialStep

class CStepDecomposition:
    state: State
    n: int
    n_groups: int
    def __init__(
        self,
        inst: Instance,
        state: State,
        classes: Sequence[int] | None = None,
        symmetry: bool = True,
    ) -> None: ...
    def root(self) -> PartialStep: ...
    def children(self, p: PartialStep, max_unit_cost: float = ...) -> list[PartialStep]: ...
    def complete(self, p: PartialStep) -> bool: ...

"""mocct-smt: planning Multi-Object Collection via Cooperative Towing.

The toolkit loads MOCCT instances (:func:`load_instance`), solves them with
exact, heuristic, SMT and PDDL engines (:func:`solve`), and checks every plan
with an independent validator (:func:`validate_plan`).
"""

from .api import solve
from .errors import InstanceError, MocctError, PlanError
from .loader import load_instance
from .model import Combine, Instance, Mode
from .plan import SolveResult, Status
from .validate import validate_plan, validate_steps

__all__ = [
    "Combine",
    "Instance",
    "InstanceError",
    "Mode",
    "MocctError",
    "PlanError",
    "SolveResult",
    "Status",
    "load_instance",
    "solve",
    "validate_plan",
    "validate_steps",
]

__version__ = "0.1.0"

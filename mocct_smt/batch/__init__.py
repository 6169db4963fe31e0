"""Sweeps: many instances times engines, each run isolated, on a Dask cluster.

``mocct-smt batch`` and the benchmark scripts in ``bench/`` share one
executor, :func:`execute`. It hands every :class:`Run` (one engine on one
instance) to a Dask cluster: a :class:`distributed.LocalCluster` of
single-threaded worker processes on this machine, or a running cluster given
by its scheduler's address (``dask scheduler`` / ``dask worker`` by hand, or
dask-jobqueue on Slurm/PBS). Results come back to the client as they finish.

On the worker, :func:`run_isolated` starts the run as a child process
(``python -m mocct_smt.batch``) in its own process group:

- the child limits its own address space (``RLIMIT_AS``) and CPU time
  (``RLIMIT_CPU``, a backstop), and asks the kernel to kill it if the worker
  dies (``PR_SET_PDEATHSIG``);
- the worker polls it, and kills its whole process group (planners the
  engine started included) a little after its time limit, or when the
  resident memory of the group passes the memory limit;
- a crash, a limit or a kill therefore ends one run, never the worker.

The worker validates every returned plan itself (:mod:`mocct_smt.validate`)
before it goes back: a plan that fails is a result with status ``invalid``.

:func:`batch` is the command: it expands the instance arguments, skips the
(instance, engine) pairs already in the results file (resume), writes each
finished row at once (one ``write`` of a whole line, then ``fsync``), and
with ``against`` adds the proven optimum and the gap to every row.
"""

from __future__ import annotations

from .cluster import dask_client, execute
from .command import BatchSummary, batch, expand_instances
from .results import RESULT_COLUMNS
from .runs import Run, RunResult, kill_deadline
from .worker import run_isolated

# the module's other names, as they were before it became a package
from .cluster import SCHEDULER_TIMEOUT_S  # noqa: F401  isort: skip
from .command import INSTANCE_SUFFIXES  # noqa: F401  isort: skip
from .results import AGAINST_COLUMNS, ResultsFile  # noqa: F401  isort: skip
from .runs import ADDRESS_SPACE_HEADROOM_MB, FAILED_STATUSES, MEMORY_KILL_FACTOR  # noqa: F401  isort: skip
from .worker import _checked  # noqa: F401  isort: skip

__all__ = [
    "RESULT_COLUMNS",
    "Run",
    "RunResult",
    "BatchSummary",
    "batch",
    "dask_client",
    "execute",
    "expand_instances",
    "kill_deadline",
    "run_isolated",
]

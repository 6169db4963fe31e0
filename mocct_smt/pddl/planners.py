"""The adapter to the planner packages (up-symk, up-fast-downward, up-enhsp):
their command lines, their exit codes, and running them in a process group.

Why not unified-planning's engine interface (``OneshotPlanner(name=...)``
with ``timeout`` and ``output_stream``): its ``run_command`` starts the
planner in a session of its own and kills that session's group at the
timeout, but a Ctrl-C (the :class:`KeyboardInterrupt` raised in its
``communicate``) leaves the planner's driver, translator and search running,
and ``SIGTERM``/``SIGHUP`` become Ctrl-C here (:mod:`mocct_smt.interrupt`).
The shared deadline of :func:`mocct_smt.api.solve` and "nothing of the
planner outlives the call" need the process group in our hands, so the
planner runs here, on the files of the export, in its own session, and the
whole group is killed when the call ends (finished, deadline or Ctrl-C).

What this module copies from the packages, and
``tests/pddl/test_planners.py`` compares with the installed ones (it fails
when a package moves its driver script or jar, changes the command line its
integration builds, or changes its exit-code table):

* where the driver is: ``up_symk/symk/fast-downward.py``,
  ``up_fast_downward/downward/fast-downward.py``, ``up_enhsp/ENHSP/enhsp.jar``;
* the command lines of the integrations' defaults (SymK's ``sym_bd(bound=infinity)``,
  Fast Downward's ``lama-first``, ENHSP's ``-h hadd -s gbfs``; and A* with
  h^max for ``fast-downward-opt``), without ``--log-level``;
* the exit codes as unified-planning statuses (:func:`up_status`), with the
  deliberate differences listed in :data:`STATUS_DIFFERENCES`.
"""

from __future__ import annotations

import contextlib
import importlib.util
import os
import signal
import subprocess
import sys
from pathlib import Path
from typing import Any

from ..deadline import Deadline
from ..errors import EngineUnavailableError

__all__ = [
    "PLANNERS",
    "STATUS_DIFFERENCES",
    "driver_path",
    "kill_group",
    "package_dir",
    "planner_command",
    "run_planner",
    "up_status",
]

#: engine suffix -> (numeric variant, optimal when solved)
PLANNERS: dict[str, tuple[bool, bool]] = {
    "symk-opt": (False, True),
    "fast-downward": (False, False),
    "fast-downward-opt": (False, True),
    "enhsp": (True, False),
}

#: Where each planner's driver is inside its package: (package, path parts).
DRIVERS: dict[str, tuple[str, tuple[str, ...]]] = {
    "symk-opt": ("up_symk", ("symk", "fast-downward.py")),
    "fast-downward": ("up_fast_downward", ("downward", "fast-downward.py")),
    "fast-downward-opt": ("up_fast_downward", ("downward", "fast-downward.py")),
    "enhsp": ("up_enhsp", ("ENHSP", "enhsp.jar")),
}

#: Where :func:`up_status` differs from the package's own table on purpose:
#: planner -> {(exit code, has plan): (ours, the package's)}.
#:
#: * SymK's integration has no out-of-memory or time-out codes; its driver is
#:   Fast Downward's, which uses 20-24 for them: ours names them (an
#:   ``unknown`` result) where the package says INTERNAL_ERROR (an error).
#: * Exit 1-3 with a plan (a plan, then out of memory or time) is a plan
#:   without the proof of optimality here; the optimal integrations call it
#:   optimal.
#: * An exit code that says "solved" with no plan file, and the codes the
#:   project does not expect (13: out of memory during search without a
#:   complete search, 34: unsupported), are an error with the planner's log
#:   here, where the integrations report "no plan" or "unsupported".
#: * ENHSP's integration calls "exit 0 without a plan" a proof of
#:   unsolvability, which greedy best-first search on a numeric task is not.
STATUS_DIFFERENCES: dict[str, dict[tuple[int, bool], tuple[str, str]]] = {
    "symk-opt": {
        **{(c, False): ("INTERNAL_ERROR", "UNSOLVABLE_PROVEN") for c in (0, 1, 2, 3)},
        **{(c, True): ("SOLVED_SATISFICING", "SOLVED_OPTIMALLY") for c in (1, 2, 3)},
        **{(c, p): ("MEMOUT", "INTERNAL_ERROR") for c in (20, 22, 24) for p in (False, True)},
        **{(c, p): ("TIMEOUT", "INTERNAL_ERROR") for c in (21, 23) for p in (False, True)},
    },
    "fast-downward": {
        **{(c, False): ("INTERNAL_ERROR", "UNSOLVABLE_INCOMPLETELY") for c in (0, 1, 2, 3)},
        **{(13, p): ("INTERNAL_ERROR", "UNSOLVABLE_INCOMPLETELY") for p in (False, True)},
        **{(34, p): ("INTERNAL_ERROR", "UNSUPPORTED_PROBLEM") for p in (False, True)},
    },
    "enhsp": {(0, False): ("UNSOLVABLE_INCOMPLETELY", "UNSOLVABLE_PROVEN")},
}
STATUS_DIFFERENCES["fast-downward-opt"] = {
    **STATUS_DIFFERENCES["fast-downward"],
    # the optimal integration reads a finished search without a plan as proven unsolvable
    **{(c, False): ("INTERNAL_ERROR", "UNSOLVABLE_PROVEN") for c in (0, 1, 2, 3)},
    **{(c, True): ("SOLVED_SATISFICING", "SOLVED_OPTIMALLY") for c in (1, 2, 3)},
}


def package_dir(name: str) -> Path:
    """Where an installed planner package lives.

    Found without importing it (importing a unified-planning integration
    loads unified-planning's engines).

    Raises
    ------
    EngineUnavailableError
        When the package is not installed.
    """
    spec = importlib.util.find_spec(name)
    if spec is None or not spec.submodule_search_locations:
        raise EngineUnavailableError(f"the planner package '{name}' is not installed (pip install {name.replace('_', '-')})")
    return Path(list(spec.submodule_search_locations)[0])


def driver_path(planner: str) -> Path:
    """The driver script (SymK, Fast Downward) or jar (ENHSP) of a planner.

    Raises
    ------
    EngineUnavailableError
        For an unknown planner, or one whose package is not installed.
    """
    if planner not in DRIVERS:
        raise EngineUnavailableError(
            f"unknown planner '{planner}' (choose from {', '.join('pddl:' + p for p in PLANNERS)})"
        )
    package, parts = DRIVERS[planner]
    return package_dir(package).joinpath(*parts)


def planner_command(planner: str, domain: str, problem: str, plan: str) -> list[str]:
    """The command line of a planner, as its unified-planning integration builds it.

    ``symk-opt``: SymK's ``sym_bd`` without a cost bound (UP's ``symk-opt`` default);
    ``fast-downward``: the ``lama-first`` alias (UP's default);
    ``fast-downward-opt``: A* with h^max (LM-cut, UP's default, does not
    support conditional effects); ``enhsp``: greedy best-first with h^add
    (UP's ``enhsp`` default).

    Parameters
    ----------
    planner
        A key of :data:`PLANNERS`.
    domain, problem, plan
        The files (relative to the planner's working directory).

    Returns
    -------
    list of str
    """
    driver = str(driver_path(planner))
    py = sys.executable
    if planner == "symk-opt":
        return [py, driver, "--plan-file", plan, domain, problem, "--search-options", "--search", "sym_bd(bound=infinity)"]
    if planner == "fast-downward":
        return [py, driver, "--plan-file", plan, "--alias", "lama-first", domain, problem]
    if planner == "fast-downward-opt":
        return [py, driver, "--plan-file", plan, domain, problem, "--search-options", "--search", "astar(hmax())"]
    return ["java", "-jar", driver, "-o", domain, "-f", problem, "-sp", plan, "-npm", "-h", "hadd", "-s", "gbfs"]


def up_status(planner: str, code: int | None, has_plan: bool, optimal: bool) -> str:
    """The unified-planning status of a finished run.

    Fast Downward's exit codes (https://www.fast-downward.org/ExitCodes) as
    its integration maps them, for SymK too, except where
    :data:`STATUS_DIFFERENCES` says; ``code`` None: killed at the deadline.
    """
    if code is None:
        return "TIMEOUT"
    if planner == "enhsp":
        if code != 0:
            return "INTERNAL_ERROR"
        return "SOLVED_SATISFICING" if has_plan else "UNSOLVABLE_INCOMPLETELY"
    if code in (0, 1, 2, 3) and has_plan:
        return "SOLVED_OPTIMALLY" if optimal and code == 0 else "SOLVED_SATISFICING"
    if code in (10, 11):
        return "UNSOLVABLE_PROVEN"
    if code == 12:
        return "UNSOLVABLE_INCOMPLETELY"
    if code in (20, 22, 24):
        return "MEMOUT"
    if code in (21, 23):
        return "TIMEOUT"
    return "INTERNAL_ERROR"


def kill_group(proc: subprocess.Popen[Any]) -> None:
    """Kill the planner's whole process group (driver, translator, search)."""
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(proc.pid, signal.SIGKILL)
    with contextlib.suppress(Exception):
        proc.wait(timeout=5)


#: Seconds between two looks at the deadline while a planner runs.
POLL_SECONDS = 0.1


def _wait(proc: subprocess.Popen[bytes], deadline: Deadline) -> int | None:
    """The planner's exit code, or ``None`` once the deadline says stop."""
    while True:
        left = deadline.remaining()
        try:
            return proc.wait(timeout=POLL_SECONDS if left is None else min(POLL_SECONDS, left))
        except subprocess.TimeoutExpired:
            if deadline.reason() is not None:
                return None


def run_planner(cmd: list[str], work: str, deadline: Deadline) -> tuple[int | None, str, str]:
    """Run a planner in its own session until it ends or the deadline.

    Parameters
    ----------
    cmd
        The command line (:func:`planner_command`).
    work
        The working directory (with the PDDL files; the plan is written there).
    deadline
        When to kill it: asked every :data:`POLL_SECONDS` (its time, a stop
        request, Ctrl-C outside the main thread).

    Returns
    -------
    tuple
        The exit code (``None`` when killed at the deadline), the log and the
        plan text (empty when there is none).
    """
    log_path = Path(work) / "planner.log"
    with open(log_path, "wb") as log:
        proc = subprocess.Popen(
            cmd, cwd=work, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
            start_new_session=True,
        )
        code: int | None
        try:
            code = _wait(proc, deadline)
        finally:
            # also on Ctrl-C: nothing of the planner outlives the call
            kill_group(proc)
    log_text = log_path.read_text(errors="replace")
    plan = ""
    for name in ("plan", "plan.1", "sas_plan"):
        f = Path(work) / name
        if f.exists():
            plan = f.read_text(errors="replace")
            break
    return code, log_text, plan

"""The report of a solve: the text ``mocct-smt solve`` prints and the plan file it writes (SPEC Sections 5 and 7).

:func:`format_result` is the human-readable report, :func:`plan_text` the
JSON plan file (``--json``, ``-o``). A solve whose instance did not load
within its time limit has no :class:`~mocct_smt.plan.SolveResult` (there is
no instance to give one of): :func:`unloaded_plan_text` and
:func:`unloaded_message` say so in the same two forms.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .errors import one_line
from .model import Instance
from .plan import SolveResult, plan_steps_to_ids, result_to_json
from .stats import Stats
from .steps import State, Step, apply_step, initial_state, step_cost

__all__ = ["flat_stats", "format_result", "plan_text", "unloaded_message", "unloaded_plan_text"]


def flat_stats(stats: Mapping[str, Any], prefix: str = "") -> list[str]:
    """Every statistic as ``name value``, nested ones as ``engines.astar.time_s 0.05``.

    Parameters
    ----------
    stats
        A result's statistics (or a nested mapping of them).
    prefix
        Put before each name (the path of a nested mapping).

    Returns
    -------
    list of str
        One entry per statistic, in the mapping's order; a list's items
        joined as ``name [a, b]``.
    """
    parts: list[str] = []
    for k, v in stats.items():
        name = f"{prefix}{k}"
        if isinstance(v, dict):
            parts += flat_stats(v, name + ".")
        elif isinstance(v, list | tuple):
            parts.append(f"{name} [{', '.join(map(str, v))}]")
        else:
            parts.append(f"{name} {v}")
    return parts


def format_result(inst: Instance, result: SolveResult, verbose: bool = False) -> str:
    """A human-readable plan: a header, then each step as a short table, then the statistics.

    Parameters
    ----------
    inst
        The instance solved.
    result
        Its result (from :func:`mocct_smt.solve`).
    verbose
        Add the lower bound of an optimal result and every statistic,
        nested ones (each engine of ``auto``) included, one per line; else
        the plain statistics (numbers and text) on one line.

    Returns
    -------
    str
        The report, without a final newline (``mocct-smt solve`` prints it).
    """
    lines = _header(inst, result, verbose)
    if result.steps:
        lines += _step_tables(inst, result.steps)
    return "\n".join(lines + _stats_lines(result.stats, verbose))


def _header(inst: Instance, result: SolveResult, verbose: bool) -> list[str]:
    """The status line (with the engine, and the prover of ``auto``) and the cost line."""
    proved_by = result.stats.proved_by
    engine = f"engine {result.engine}" + (f", proved by {proved_by}" if proved_by else "")
    lines = [f"{inst.name}: {result.status.value} ({engine})"]
    if result.status.value == "infeasible":
        lines[0] += f": no plan of at most {result.horizon} step(s) reaches the goal"
    if result.cost is not None:
        steps = len(result.steps) if result.steps is not None else 0
        head = f"cost {result.cost:.3f} in {steps} step(s), horizon {result.horizon}"
        if result.lower_bound is not None and (verbose or result.status.value != "optimal"):
            head += f", lower bound {result.lower_bound:.3f}"
        lines.append(head)
    elif result.lower_bound is not None:
        lines.append(f"no plan; lower bound {result.lower_bound:.3f}")
    return lines


def _step_tables(inst: Instance, steps: tuple[Step, ...]) -> list[str]:
    """Each step as ``step t (cost c)`` and a table of its units: robots, from, to, path lengths."""
    lines: list[str] = []
    state: State = initial_state(inst)
    for t, (step, ops) in enumerate(zip(steps, plan_steps_to_ids(inst, steps), strict=True), start=1):
        lines.append(f"step {t}  (cost {step_cost(inst, state, step):.3f})")
        rows = [("unit", "from", "to", "cost")] + [_unit_row(op) for op in ops]
        widths = [max(len(r[i]) for r in rows) for i in range(4)]
        for row in rows:
            lines.append("  " + "  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip())
        state = apply_step(state, step)
    return lines


def _unit_row(op: Mapping[str, Any]) -> tuple[str, str, str, str]:
    """One operation (in the plan file's form) as a row of the step's table."""
    flags = " dock" if op.get("dock") else (" split" if op.get("split") else "")
    lengths = " / ".join(f"{x:.3f}" for x in op["lengths"].values())
    return ("+".join(op["robots"]) + flags, ",".join(op["from"]), op["to"], lengths)


def _stats_lines(stats: Stats, verbose: bool) -> list[str]:
    """``stats:`` and every statistic one per line (``verbose``), else the plain ones on one line (none: no line)."""
    if verbose:
        return ["stats:"] + [f"  {part}" for part in flat_stats(stats)]
    parts = [f"{k} {v}" for k, v in stats.items() if isinstance(v, int | float | str)]
    return ["stats: " + ", ".join(parts)] if parts else []


def plan_text(inst: Instance, result: SolveResult) -> str:
    """The JSON plan file of ``result`` (SPEC Section 5), as ``solve --json`` prints it and ``-o`` writes it.

    Parameters
    ----------
    inst
        The instance solved.
    result
        Its result.

    Returns
    -------
    str
        :func:`~mocct_smt.plan.result_to_json`'s document, indented by one
        space, with a final newline.
    """
    return json.dumps(result_to_json(inst, result), indent=1) + "\n"


def unloaded_plan_text(instance_path: str | Path, engine: str, seconds: float) -> str:
    """The plan file of a solve whose instance did not load within its time limit: no plan (SPEC Section 5).

    Parameters
    ----------
    instance_path
        The instance file; its stem names the instance (which was not read).
    engine
        The engine asked for.
    seconds
        How long the run lasted.

    Returns
    -------
    str
        The document of an ``unknown`` result with ``stats.stopped: "time
        limit"`` and ``stats.phase: "loading the instance"``, as
        :func:`plan_text` writes it.
    """
    stats = Stats(time_s=round(seconds, 6), stopped="time limit", phase="loading the instance")
    doc = {"instance": Path(instance_path).stem, "engine": engine, "status": "unknown", "cost": None,
           "lower_bound": None, "horizon": None, "steps": None, "stats": dict(stats)}
    return json.dumps(doc, indent=1) + "\n"


def unloaded_message(instance_path: str | Path, engine: str, time_limit: float) -> str:
    """The report of a solve whose instance did not load within ``time_limit`` seconds (one line)."""
    name = one_line(Path(instance_path).stem)
    return (f"{name}: unknown (engine {engine}): the time limit of {time_limit:g} s ran out "
            f"while loading {one_line(str(instance_path))}; no plan")

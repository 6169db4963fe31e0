"""The ``batch`` command: the instance arguments, resume, one row per finished run, and the gaps to ``--against``."""

from __future__ import annotations

import contextlib
import functools
import glob
import json
import os
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..errors import InstanceError, OutputError, UsageError
from .cluster import dask_client, execute
from .results import (
    AGAINST_COLUMNS,
    RESULT_COLUMNS,
    ResultsFile,
    _as_float,
    _num,
    _plan_dir,
    _plan_name,
)
from .runs import FAILED_STATUSES, Run, RunResult

INSTANCE_SUFFIXES = (".yaml", ".yml", ".json")


def expand_instances(items: Sequence[str]) -> list[str]:
    """Instance files from files, directories (their ``*.yaml``, ``*.yml``, ``*.json``) and globs.

    Raises
    ------
    UsageError
        For a path that does not exist, a glob that matches nothing, or a
        directory without instance files.
    """
    out: list[str] = []

    def add_path(p: str) -> None:
        if os.path.isdir(p):
            found = sorted(
                os.path.join(p, f) for f in os.listdir(p)
                if f.lower().endswith(INSTANCE_SUFFIXES) and os.path.isfile(os.path.join(p, f))
            )
            if not found:
                raise UsageError(f"{p}: a directory without instance files (*.yaml, *.yml, *.json)")
            out.extend(found)
        else:
            out.append(p)

    for item in items:
        if glob.has_magic(item):
            matches = sorted(glob.glob(item, recursive=True))
            if not matches:
                raise UsageError(f"{item}: no file matches")
            for m in matches:
                add_path(m)
        elif os.path.exists(item):
            add_path(item)
        else:
            raise UsageError(f"{item}: no such file or directory")
    seen: set[str] = set()
    unique = []
    for p in out:
        key = os.path.normpath(p)
        if key not in seen:
            seen.add(key)
            unique.append(key)
    return unique


@dataclass
class BatchSummary:
    """What :func:`batch` did.

    Attributes
    ----------
    rows
        Every row of the results file, the resumed ones included, as written.
    ran, resumed
        Runs done now, and rows found from an earlier batch.
    exit_code
        0, or 1 if a row is ``invalid`` or ``error`` (or its cost is below
        the proven optimum of ``--against``, which proves a bug).
    """

    rows: list[dict[str, Any]]
    ran: int
    resumed: int
    exit_code: int

    def counts(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for r in self.rows:
            out[r["status"]] = out.get(r["status"], 0) + 1
        return out


def batch(
    instances: Sequence[str],
    engines: Sequence[str],
    output: str | Path,
    *,
    against: str | None = None,
    time_limit: float | None = None,
    memory_limit: float | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    resume: bool = True,
    progress: bool = True,
) -> BatchSummary:
    """Solve every instance with every engine; write one row per run to ``output``.

    Parameters
    ----------
    instances
        Files, directories (their ``*.yaml``, ``*.yml``, ``*.json``) or globs.
    engines
        Engine names.
    output
        ``RESULTS.csv`` or ``RESULTS.jsonl``; plans go to ``RESULTS.plans/``.
    against
        An engine that can prove optimality (its
        :class:`~mocct_smt.engines.Capabilities` say so); it runs on every instance
        too, and every row gets its proven optimum (where the reference
        proved one: ``pddl:symk-opt`` proves only under ``combine: sum``)
        and the gap.
    time_limit, memory_limit
        Per run (seconds, MB); see :class:`Run`.
    workers, scheduler
        Where the runs go; see :func:`execute`.
    resume
        Keep the rows already in ``output`` and run only the missing
        (instance, engine) pairs and those whose row is an ``error`` (the
        file may have been fixed; the old row is dropped); ``False`` starts
        the file over.
    progress
        A progress bar on stderr.

    Returns
    -------
    BatchSummary

    Raises
    ------
    UsageError
        Unknown engine, a non-proving ``against``, instances that do not
        exist, a results file of another kind.
    """
    out = Path(output)
    engines = _engine_list(engines, against)
    paths = expand_instances(instances)
    from ..io import check_output

    check_output(out, paths)  # the rules of every -o: not an input, a folder that exists, ...
    columns = RESULT_COLUMNS + (AGAINST_COLUMNS if against else ())
    results = ResultsFile(out, columns)
    previous = results.read() if resume else []
    # an error row (a file that could not be read, a crash) is run again: the file may have been fixed
    retried = [r for r in previous if r["status"] == "error"]
    previous = [r for r in previous if r["status"] != "error"]
    done = {(r["instance"], r["engine"]) for r in previous}
    sweep = _Sweep(out, results, against, time_limit, previous)
    todo, bad_rows = _runs(paths, engines, done, against, time_limit, memory_limit)

    # connect first: a scheduler that does not answer leaves the results as they were
    with dask_client(scheduler, workers, len(todo)) if todo else contextlib.nullcontext() as client:
        results.start(fresh=not resume, keep=previous if retried else None)
        try:
            for b in bad_rows:
                sweep.record(b["instance"], b["engine"], b["res"])
            if todo:
                what = f"{len(todo)} run(s)" + (f", {len(previous)} resumed" if previous else "")
                print(f"mocct-smt: batch: {what} -> {out}", file=sys.stderr)
                execute(todo, lambda run, res: sweep.record(run.source, run.engine, res), label="batch",
                        progress=progress, client=client)
        finally:
            results.close()
    rows = sweep.rows
    failed = any(r["status"] in FAILED_STATUSES or "below the proven optimum" in str(r.get("message", ""))
                 for r in rows)
    return BatchSummary(rows=rows, ran=len(todo) + len(bad_rows), resumed=len(previous), exit_code=int(failed))


def _engine_list(engines: Sequence[str], against: str | None) -> list[str]:
    """The engines, each once, ``against`` added: a usage error for an unknown or non-proving one."""
    from ..engines import ENGINE_SPECS, engine_spec, get_engine

    engines = list(dict.fromkeys(e.strip() for e in engines if e.strip()))
    if not engines:
        raise UsageError("--engine: give at least one engine")
    if against is not None:
        get_engine(against)
        if not engine_spec(against).capabilities.proves_optimality:
            proving = ", ".join(n for n, spec in ENGINE_SPECS.items() if spec.capabilities.proves_optimality)
            raise UsageError(
                f"--against {against}: not an engine that proves optimality; use an optimal engine ({proving})"
            )
        if against not in engines:
            engines.append(against)
    for e in engines:
        get_engine(e)  # an unknown engine is a usage error before anything runs
    return engines


def _runs(
    paths: Sequence[str],
    engines: Sequence[str],
    done: set[tuple[str, str]],
    against: str | None,
    time_limit: float | None,
    memory_limit: float | None,
) -> tuple[list[Run], list[dict[str, Any]]]:
    """The runs still to do, and an error row for each (instance, engine) whose file cannot be read."""
    from ..io import read_text

    todo: list[Run] = []
    bad_rows: list[dict[str, Any]] = []
    for p in paths:
        pending = [e for e in engines if (p, e) not in done]
        if not pending:
            continue
        try:
            text = read_text(p, functools.partial(InstanceError, p, ""))
        except InstanceError as exc:
            bad_rows += [{"engine": e, "instance": p, "res": RunResult("error", reason="instance", message=str(exc))}
                         for e in pending]
            continue
        for e in pending:
            todo.append(Run(key=f"{p}\0{e}", engine=e, source=p, text=text, time_limit=time_limit,
                            memory_limit=memory_limit, priority=1 if e == against else 0))
    return todo, bad_rows


class _Sweep:
    """The rows of one batch as they come: plans written, gaps to ``against`` added, rows held for their optimum."""

    def __init__(
        self,
        out: Path,
        results: ResultsFile,
        against: str | None,
        time_limit: float | None,
        previous: list[dict[str, Any]],
    ) -> None:
        self.results = results
        self.against = against
        self.time_limit = time_limit
        self.plan_dir = _plan_dir(out)
        self.rows: list[dict[str, Any]] = list(previous)
        # the proven optimum of each instance, from the reference rows
        self.optimum: dict[str, float | None] = {}
        if against:
            for r in previous:
                if r["engine"] == against:
                    self.optimum[r["instance"]] = _as_float(r["cost"]) if r["status"] == "optimal" else None
        self.held: dict[str, list[dict[str, Any]]] = {}  # rows waiting for their instance's optimum

    def row_of(self, instance: str, engine: str, res: RunResult) -> dict[str, Any]:
        """The row of one run, its plan written to the plans folder."""
        plan_rel = ""
        plan_dir = self.plan_dir
        if res.plan is not None:
            from ..io import write_atomic

            name = _plan_name(instance, engine)
            try:
                plan_dir.mkdir(exist_ok=True)  # the batch's own folder, beside the results
            except OSError as exc:
                raise OutputError(f"{plan_dir}: cannot make the plans folder ({exc.strerror})") from None
            write_atomic(plan_dir / name, json.dumps(res.plan, indent=1) + "\n")
            plan_rel = os.path.join(plan_dir.name, name)
        return {
            "instance": instance,
            "engine": engine,
            "status": res.status,
            "cost": _num(res.cost),
            "lower_bound": _num(res.lower_bound),
            "time_s": res.time_s,
            "peak_memory_mb": res.peak_memory_mb,
            "time_limit_s": self.time_limit,
            "memory_limit_mb": res.memory_limit_mb,
            "plan": plan_rel,
            "message": res.message,
            "stats": res.stats,
            "finished": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        }

    def with_gap(self, row: dict[str, Any]) -> dict[str, Any]:
        """The row with its instance's optimum and its gap (and a note if it is below the optimum)."""
        opt = self.optimum.get(row["instance"])
        cost = _as_float(row["cost"])
        row["optimum"] = _num(opt)
        row["gap_percent"] = None
        if opt is not None and cost is not None:
            if opt > 0:
                row["gap_percent"] = round(100.0 * (cost - opt) / opt, 6)
            elif cost == opt:
                row["gap_percent"] = 0.0
            if cost < opt - 1e-6 * max(1.0, opt):
                note = f"cost below the proven optimum of {self.against} (a bug in one of the two engines)"
                row["message"] = f"{row['message']}; {note}" if row["message"] else note
        return row

    def emit(self, row: dict[str, Any]) -> None:
        """Write the row to the results file and keep it."""
        self.results.append(row)
        self.rows.append(row)

    def record(self, instance: str, engine: str, res: RunResult) -> None:
        """One finished run: its row written now, or held until its instance's optimum is known."""
        against = self.against
        row = self.row_of(instance, engine, res)
        if not against:
            self.emit(row)
            return
        if engine == against:
            self.optimum[instance] = res.cost if res.status == "optimal" else None
            self.emit(self.with_gap(row))
            for r in self.held.pop(instance, []):
                self.emit(self.with_gap(r))
        elif instance in self.optimum:
            self.emit(self.with_gap(row))
        else:
            self.held.setdefault(instance, []).append(row)

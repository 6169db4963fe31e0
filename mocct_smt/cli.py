"""The ``mocct-smt`` command line (SPEC Section 7).

A thin layer: argparse parses, library functions do the work (the solve's
report is :mod:`mocct_smt.report`, the plan check :mod:`mocct_smt.verify`),
and this module prints what they return. Every
:class:`~mocct_smt.errors.MocctError` becomes one line on stderr with exit
code 1 (2 for usage errors). Exit codes: 0 a plan (or a valid plan), 1 invalid
input or plan, 2 usage, 3 proven infeasible, 4 no plan within the limits.
"""

from __future__ import annotations

import argparse
import atexit
import contextlib
import json
import os
import sys
import time
from collections.abc import Callable, Sequence
from typing import Any, NoReturn

from .errors import (
    EngineUnavailableError,
    InstanceError,
    MocctError,
    OutputError,
    PlanError,
    UsageError,
    one_line,
)
from .io import check_output, write_atomic
from .limits import MAX_LENGTH, MAX_MASS, MAX_OBJECTS, MAX_ROBOTS

EXIT_OK, EXIT_INVALID, EXIT_USAGE, EXIT_INFEASIBLE, EXIT_NO_PLAN = 0, 1, 2, 3, 4


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> Any:
        """Every usage error argparse finds, as one line naming the option, exit 2 (no usage block:
        ``mocct-smt COMMAND --help`` prints it)."""
        print(f"mocct-smt: error: {one_line(message)}", file=sys.stderr)
        raise SystemExit(EXIT_USAGE)


def _engine_option(flag: str, name: str, *, reference: bool = False) -> None:
    """Check an engine named by ``flag`` before any input is read: a usage error naming the option.

    ``reference``: the engine measures a gap (``--against``), so it must be
    one whose capabilities guarantee a proof of optimality.
    """
    from .engines import ENGINE_SPECS, engine_spec

    try:
        spec = engine_spec(name)
    except EngineUnavailableError as exc:
        raise EngineUnavailableError(f"{flag}: {exc}") from None
    if reference and not spec.capabilities.proves_optimality:
        proving = ", ".join(sorted(n for n, s in ENGINE_SPECS.items() if s.capabilities.proves_optimality))
        # lns reports 'optimal' where its astar run proves it (tiny instances), but is not guaranteed to
        what = (
            "may report an optimum, but is not guaranteed to prove one"
            if spec.capabilities.reports_optimal
            else "never proves an optimum"
        )
        raise UsageError(
            f"{flag} {name}: '{name}' {what}, so it cannot measure a gap; use an engine that always "
            f"proves its optimum ({proving})"
        )


def _whole(value: str, least: int, expected: str) -> int:
    try:
        k = int(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be {expected}, got {value!r}") from None
    if k < least:
        raise argparse.ArgumentTypeError(f"must be {expected}, got {value!r}")
    return k


def _horizon(value: str) -> int | str:
    return value if value == "auto" else _whole(value, 1, "'auto' or a positive integer")


def _nonnegative_int(value: str) -> int:
    return _whole(value, 0, "a whole number >= 0")


def _number(value: str, *, positive: bool, what: str = "number") -> float:
    import math

    try:
        x = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a {what}, got {value!r}") from None
    if not math.isfinite(x) or x < 0 or (positive and x == 0):
        raise argparse.ArgumentTypeError(f"must be a finite {what} {'> 0' if positive else '>= 0'}, got {value!r}")
    return x


def _count(top: int) -> Callable[[str], int]:
    """An argparse type: a whole number from 1 to ``top`` (generate's sizes, mocct_smt.limits)."""

    def parse(value: str) -> int:
        k = _whole(value, 1, f"a whole number from 1 to {top}")
        if k > top:
            raise argparse.ArgumentTypeError(f"must be a whole number from 1 to {top}, got {value!r}")
        return k

    return parse


def _bounded_number(top: float, *, positive: bool) -> Callable[[str], float]:
    """An argparse type: a finite number up to ``top`` (generate's lengths and capacities)."""

    def parse(value: str) -> float:
        x = _number(value, positive=positive)
        if x > top:
            raise argparse.ArgumentTypeError(f"must be at most {top:.0e}, got {value!r}")
        return x

    return parse


def _positive_number(value: str) -> float:
    return _number(value, positive=True)


def _fraction(value: str) -> float:
    """A share in [0, 1] (generate's ``--heavy``, ``--light``)."""
    x = _number(value, positive=False)
    if x > 1:
        raise argparse.ArgumentTypeError(f"must be a fraction between 0 and 1, got {value!r}")
    return x


def _gap(value: str) -> float:
    """``--gap``: a fraction in [0, 1]."""
    x = _number(value, positive=False)
    if x > 1:
        raise argparse.ArgumentTypeError(f"must be a fraction between 0 and 1, got {value!r}")
    return x


def _seed(value: str) -> int:
    """``--seed``: a whole number >= 0."""
    try:
        n = int(value, 10)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a whole number >= 0, got {value!r}") from None
    if n < 0 or n >= 2**63:
        raise argparse.ArgumentTypeError(f"must be a whole number >= 0 (below 2**63), got {value!r}")
    return n


def _initial_plan(inst: Any, path: str) -> Any:
    """The ``--initial`` plan in index form, validated against the instance (an invalid one is an input error)."""
    from .plan import load_plan, ops_from_ids
    from .validate import validate_plan

    plan = load_plan(path)
    try:
        validate_plan(inst, plan)
    except PlanError as exc:
        raise PlanError(f"{path}: --initial: {exc}") from None
    return ops_from_ids(inst, plan.steps)


def _nonnegative_number(value: str) -> float:
    return _number(value, positive=False)


def _positive_float(value: str) -> float:
    """Seconds (``--time-limit``)."""
    return _number(value, positive=True, what="number of seconds")


def _output_path(value: str) -> str:
    """``-o``: a path; the empty one is a usage error (it would name the current folder's nothing)."""
    if value == "":
        raise argparse.ArgumentTypeError("must name a file, got ''")
    return value


def _load(args: argparse.Namespace) -> Any:
    from .loader import load_instance

    return load_instance(
        args.instance,
        mode=getattr(args, "mode", None),
        combine=getattr(args, "combine", None),
        horizon=getattr(args, "horizon", None),
    )


# ---------------------------------------------------------------------- solve


def version() -> str:
    """The installed distribution's version, else the package's own (a source tree on ``PYTHONPATH``)."""
    from importlib.metadata import PackageNotFoundError
    from importlib.metadata import version as installed

    try:
        return installed("mocct-smt")
    except PackageNotFoundError:
        from . import __version__

        return __version__


#: Seconds kept back from ``--time-limit`` for what follows the solve (validation, the report, -o).
REPORT_SECONDS = 0.1


def _process_start() -> float | None:
    """When this process started (epoch seconds), or ``None`` without a process table (then the limit counts from the solve)."""
    try:
        import psutil

        return float(psutil.Process().create_time())
    except Exception:  # no process table
        return None


def _lived(started: float | None) -> float:
    """Seconds since ``started`` (0 for ``None``: the limit counts from the solve's call)."""
    return 0.0 if started is None else max(0.0, time.time() - started)


def _run_deadline(limit: float | None, started: float | None) -> Any:
    """The deadline of the whole run: ``--time-limit`` bounds it (SPEC Section 7), counted from ``started``
    (the process's start, for the command itself), so start-up, imports and loading the instance are part of it."""
    from .deadline import Deadline

    return Deadline.after(None if limit is None else limit - _lived(started))


def _left_of_limit(run: Any, started: float | None) -> float | None:
    """The engines' share of the run's deadline: what is left of it, less a little for the report
    (when the run is the whole process: a caller of ``main(argv)`` prints the report in its own time)."""
    left = run.remaining()
    return None if left is None else max(0.01, left - (REPORT_SECONDS if started is not None else 0.0))


def _load_within(args: argparse.Namespace, run: Any) -> tuple[Any, Any]:
    """The instance and the ``--initial`` plan, read within the run's deadline.

    Loading is part of the time limit: a file whose parse or distance
    closure does not finish in time is stopped where it is
    (:func:`mocct_smt.deadline.preempting`), and raises
    :class:`~mocct_smt.errors.DeadlineReached`.
    """
    from .deadline import active, preempting

    with active(run), preempting(run):
        inst = _load(args)
        initial = _initial_plan(inst, args.initial) if args.initial is not None else None
    return inst, initial


def _not_loaded(args: argparse.Namespace, took: float) -> int:
    """The honest end of a solve whose instance did not load within ``--time-limit``: no plan, exit 4.

    The result is the plan document of a solve without a plan
    (:func:`~mocct_smt.report.unloaded_plan_text`), given as a solve gives
    it: ``--json``, ``-o``, else a line on stdout.
    """
    from .report import unloaded_message, unloaded_plan_text

    text = unloaded_plan_text(args.instance, args.engine, took)
    if args.output:
        write_atomic(args.output, text, [args.instance])
    if args.json:
        sys.stdout.write(text)
    elif not args.quiet:
        print(unloaded_message(args.instance, args.engine, args.time_limit))
    return EXIT_NO_PLAN


def cmd_solve(args: argparse.Namespace) -> int:
    from .api import solve
    from .report import format_result, plan_text

    if args.quiet and args.progress:
        raise UsageError("--quiet and --progress do not go together (--quiet hides the progress)")
    _engine_option("--engine", args.engine)
    if args.output:
        inputs = [args.instance, *([args.initial] if args.initial else [])]
        check_output(args.output, inputs)  # before the solve, not after it
    from .errors import DeadlineReached

    # the command itself (main() without argv): its start-up counts against the limit too
    started = _process_start() if args.whole_process else None
    run = _run_deadline(args.time_limit, started)
    try:
        inst, initial = _load_within(args, run)
    except DeadlineReached:
        return _not_loaded(args, (args.time_limit or 0.0) - (run.remaining() or 0.0))
    extra: dict[str, Any] = {"seed": args.seed, "gap": args.gap}
    if initial is not None:
        extra["initial"] = initial
    limits = {"time_limit": _left_of_limit(run, started), "memory_limit": args.memory_limit}
    if args.progress or (sys.stderr.isatty() and not args.quiet):
        from .progress import ProgressDisplay

        with ProgressDisplay() as display:
            result = solve(inst, args.engine, **limits, progress=display.update, **extra)
    else:
        result = solve(inst, args.engine, **limits, **extra)
    text = plan_text(inst, result)
    if args.output:
        write_atomic(args.output, text, [args.instance])
    # --quiet hides the report, not what was asked for by name: --json's document, -o's file
    if args.json:
        sys.stdout.write(text)
    elif not args.quiet:
        print(format_result(inst, result, verbose=args.verbose))
    code: int = result.status.exit_code
    return code


# ---------------------------------------------------------------------- verify


def cmd_verify(args: argparse.Namespace) -> int:
    from .verify import verify_plan

    if args.output:
        check_output(args.output, [args.instance, args.plan])
    if args.against:
        # an unknown or non-proving engine is a usage error before anything is read or written
        _engine_option("--against", args.against, reference=True)
    inst = _load(args)
    if args.against:
        from .engines import get_engine

        get_engine(args.against)  # an engine that cannot run here: said before the plan is read
    found = verify_plan(inst, args.plan, numeric=args.numeric,
                        warn=lambda m: print(f"mocct-smt: warning: {m}", file=sys.stderr))
    if not found.valid:
        if args.json:
            sys.stdout.write(json.dumps(found.to_json()) + "\n")
        print(f"mocct-smt: {one_line(args.plan)}: invalid plan: {one_line(found.error or '')}", file=sys.stderr)
        return EXIT_INVALID
    if args.output:
        write_atomic(args.output, json.dumps(found.plan_document(), indent=2) + "\n", [args.instance, args.plan])
    if args.against:
        found = found.compared(args.against, time_limit=args.time_limit)
    if args.json:
        sys.stdout.write(json.dumps(found.to_json()) + "\n")
    else:
        print(found.text())
    return EXIT_OK


# ---------------------------------------------------------------------- generate


_GENERATE_FLAGS = (
    "--family", "--side", "--goals", "--goal-at", "--solo-capacity", "--pair-capacity",
    "--tail-length", "--mode", "--combine", "--goal", "--tags",
    "--clusters", "--cluster-radius", "--heavy", "--light", "--robots-at",
)
#: The options of each family only (the others are shared).
_PAPER_ONLY = ("--goal-at", "--solo-capacity", "--pair-capacity", "--mode", "--goal", "--tags")
_COOPERATIVE_ONLY = ("--clusters", "--cluster-radius", "--heavy", "--light", "--robots-at")
#: The arena's side by family, when --side is not given.
_SIDE = {"paper": 300.0, "cooperative": 600.0}


def _generate_argv(args: argparse.Namespace) -> list[str]:
    """The options of ``generate`` that reproduce this instance (defaults left out)."""
    import shlex

    defaults = build_parser().parse_args(["generate", "--objects", "1"])
    out = ["--objects", str(args.objects), "--robots", str(args.robots), "--seed", str(args.seed)]
    for flag in _GENERATE_FLAGS:
        dest = flag[2:].replace("-", "_")
        value = getattr(args, dest)
        if value != getattr(defaults, dest):
            # repr: the shortest text that parses back to the same float
            out += [flag, shlex.quote(repr(value) if isinstance(value, float) else str(value))]
    return out


def _family_options(args: argparse.Namespace) -> None:
    """Refuse the options of the other family (a usage error naming the first one given)."""
    defaults = build_parser().parse_args(["generate", "--objects", "1"])
    other = _COOPERATIVE_ONLY if args.family == "paper" else _PAPER_ONLY
    for flag in other:
        dest = flag[2:].replace("-", "_")
        if getattr(args, dest) != getattr(defaults, dest):
            wanted = "cooperative" if args.family == "paper" else "paper"
            raise UsageError(f"{flag} applies to --family {wanted} only")


def _generated(args: argparse.Namespace, side: float) -> dict[str, Any]:
    """The instance mapping of ``generate``'s options."""
    from .generate import cooperative_instance, generate_instance

    if args.family == "cooperative":
        return cooperative_instance(
            args.objects,
            args.robots,
            args.seed,
            side=side,
            clusters=args.clusters,
            radius=args.cluster_radius,
            tail_length=args.tail_length,
            heavy=args.heavy,
            light=args.light,
            robots_at=args.robots_at,
            goals=args.goals,
            combine=args.combine,
        )
    tags = [t.strip() for t in args.tags.split(",") if t.strip()] if args.tags else None
    return generate_instance(
        args.objects,
        args.robots,
        args.seed,
        side=side,
        goals=args.goals,
        goal_at=args.goal_at,
        solo_capacity=args.solo_capacity,
        pair_capacity=args.pair_capacity,
        tail_length=args.tail_length,
        mode=args.mode,
        combine=args.combine,
        goal=args.goal,
        tags=tags,
    )


def cmd_generate(args: argparse.Namespace) -> int:
    from .generate import instance_to_yaml
    from .model import Instance

    if args.output:
        check_output(args.output)
    _family_options(args)
    side = args.side if args.side is not None else _SIDE[args.family]
    data = _generated(args, side)
    # validate before writing anything: what breaks a rule here came from the options
    try:
        Instance.from_dict(data, source="generate")
    except InstanceError as exc:
        raise UsageError(f"{_generate_options(args, exc.field)}: {exc.message}") from None
    setting = "paper Section 6.1 setting" if args.family == "paper" else "cooperative lab setting"
    text = instance_to_yaml(
        data,
        comment="mocct-smt generate " + " ".join(_generate_argv(args)) + f" ({setting}: {side:g} x {side:g} arena)",
    )
    if args.output:
        write_atomic(args.output, text)
        print(f"wrote {args.output} ({args.objects} object(s), {args.robots} robot(s))", file=sys.stderr)
    else:
        sys.stdout.write(text)
    return EXIT_OK


#: The options of ``generate`` that give each top-level field of the instance it builds.
_GENERATE_FIELDS = {
    "goal": ("--goal", "--tags"),
    "tags": ("--tags",),
    "pairs": ("--mode", "--robots"),
    "mode": ("--mode",),
    "robots": ("--robots", "--tail-length", "--solo-capacity"),
    "objects": ("--objects",),
    "goals": ("--goals", "--goal-at"),
    "capacity": ("--solo-capacity", "--pair-capacity"),
    "tail_length": ("--tail-length",),
    "combine": ("--combine",),
}


def _generate_options(args: argparse.Namespace, field: str) -> str:
    """The options (with their values) of ``generate`` behind the instance's ``field``, as ``--mode pair-only --robots 1``."""
    import shlex

    top = field.split(".")[0].split("[")[0]
    flags = _GENERATE_FIELDS.get(top, ("--objects", "--robots"))
    given = [(f, getattr(args, f[2:].replace("-", "_"))) for f in flags]
    return one_line(" ".join(f"{f} {shlex.quote(str(value))}" for f, value in given if value is not None))


# ---------------------------------------------------------------------- import


def cmd_import(args: argparse.Namespace) -> int:
    from .routing_io import import_routing

    if args.output:
        check_output(args.output, [args.file])
    text = import_routing(args.file, warn=lambda m: print(f"mocct-smt: warning: {one_line(m)}", file=sys.stderr))
    if args.output:
        write_atomic(args.output, text, [args.file])
        print(f"wrote {args.output}", file=sys.stderr)
    else:
        sys.stdout.write(text)
    return EXIT_OK


# ---------------------------------------------------------------------- export-pddl


def cmd_export_pddl(args: argparse.Namespace) -> int:
    from pathlib import Path

    from .pddl import export_pddl

    # DIR itself is made if missing, never its parents; neither file may be an input
    out = Path(args.output)
    if out.exists() and not out.is_dir():
        check_output(out, [args.instance])  # the instance named as -o: a usage error (exit 2), as everywhere
        raise OutputError(f"{args.output}: is not a directory (export-pddl writes DIR/domain.pddl and DIR/problem.pddl)")
    if not out.exists() and not out.absolute().parent.is_dir():
        raise OutputError(
            f"{args.output}: the folder {out.absolute().parent} does not exist; mocct-smt does not create folders"
        )
    if out.exists():
        for name in ("domain.pddl", "problem.pddl"):
            check_output(out / name, [args.instance])
    inst = _load(args)
    domain, problem = export_pddl(
        inst, args.output, numeric=args.numeric, ground=args.ground,
        warn=lambda m: print(f"mocct-smt: warning: {m}", file=sys.stderr),
    )
    print(f"wrote {domain} and {problem}", file=sys.stderr)
    return EXIT_OK


# ---------------------------------------------------------------------- export-smt


def cmd_export_smt(args: argparse.Namespace) -> int:
    from .encode.smtlib import export_smtlib, scaled_bound

    check_output(args.output, [args.instance])
    inst = _load(args)
    bound = args.bound_scaled if args.bound_scaled is not None else (
        None if args.bound is None else scaled_bound(args.bound)
    )
    write_atomic(args.output, export_smtlib(inst, inst.horizon, bound, bounds=args.bounds, hints=args.hints), [args.instance])
    print(f"wrote {args.output} (horizon {inst.horizon})", file=sys.stderr)
    return EXIT_OK


# ---------------------------------------------------------------------- plot


def cmd_plot(args: argparse.Namespace) -> int:
    from .plot import plot_file

    check_output(args.output, [args.instance] + ([args.plan] if args.plan else []))
    info = plot_file(
        args.instance, args.plan, args.output, mode=args.mode, combine=args.combine, horizon=args.horizon
    )
    what = f"{info.panels} step panel(s), cost {info.cost:.3f}" if info.cost is not None else "the instance"
    print(f"wrote {info.path} ({info.width_px}x{info.height_px} px, {what})", file=sys.stderr)
    return EXIT_OK


# ---------------------------------------------------------------------- batch


def cmd_batch(args: argparse.Namespace) -> int:
    import os

    from .batch import batch

    for name in args.engine.split(","):
        if name.strip():
            _engine_option("--engine", name.strip())
    if args.against:
        _engine_option("--against", args.against, reference=True)
    check_output(args.output, [p for p in args.instances if os.path.isfile(p)])
    # a job scheduler stops a job with SIGTERM (Slurm's scancel), a closed terminal with SIGHUP:
    # main()'s guard makes both end like Ctrl-C, closing the Dask cluster and keeping every finished row
    try:
        summary = batch(
            args.instances,
            args.engine.split(","),
            args.output,
            against=args.against,
            time_limit=args.time_limit,
            memory_limit=args.memory_limit,
            workers=args.workers,
            scheduler=args.scheduler,
            resume=args.resume,
        )
    except KeyboardInterrupt:
        print(f"mocct-smt: interrupted; the finished rows are in {args.output}: run again to resume",
              file=sys.stderr)
        return EXIT_NO_PLAN
    counts = ", ".join(f"{n} {s}" for s, n in sorted(summary.counts().items()))
    resumed = f" ({summary.resumed} from before)" if summary.resumed else ""
    print(f"mocct-smt: batch: {len(summary.rows)} row(s){resumed}: {counts or 'none'}; wrote {args.output}",
          file=sys.stderr)
    return summary.exit_code


def add_batch_parser(sub: Any) -> None:
    b = sub.add_parser("batch", help="solve many instances with several engines, on a Dask cluster")
    b.add_argument("instances", nargs="+", metavar="INSTANCES", help="files, directories or globs")
    b.add_argument("--engine", required=True, metavar="E[,E2...]", help="comma-separated engines")
    b.add_argument("--against", metavar="ENGINE", help="an optimal engine: add its proven optimum and the gap")
    b.add_argument("--time-limit", type=_positive_float, metavar="SECONDS", help="per run")
    b.add_argument("--memory-limit", type=_positive_number, metavar="MB",
                   help="per run (default: half the worker's share of memory)")
    where = b.add_mutually_exclusive_group()
    where.add_argument("--workers", type=lambda v: _whole(v, 1, "a whole number >= 1"), metavar="N",
                       help="processes of the local Dask cluster (default: the cores)")
    where.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler, tcp://HOST:PORT")
    b.add_argument("--resume", action=argparse.BooleanOptionalAction, default=True,
                   help="keep the finished rows of RESULTS and run the rest, error rows again (default)")
    b.add_argument("-o", "--output", type=_output_path, required=True, metavar="RESULTS.csv|.jsonl")
    b.set_defaults(func=cmd_batch)


# ---------------------------------------------------------------------- parser


def build_parser(whole_process: bool = False) -> argparse.ArgumentParser:
    """The command line's parser: one subcommand each (SPEC Section 7).

    ``whole_process``: the run is the command itself, so ``solve
    --time-limit`` counts from the process's start; else from the solve's call.
    """
    p = _Parser(prog="mocct-smt", description="Plan multi-object collection by cooperative towing.")
    p.add_argument("--version", action="version", version=f"mocct-smt {version()}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    _add_solve_parser(sub, whole_process)
    _add_verify_parser(sub)
    _add_generate_parser(sub)
    _add_import_parser(sub)
    _add_export_smt_parser(sub)
    _add_export_pddl_parser(sub)
    _add_plot_parser(sub)
    add_batch_parser(sub)
    return p


def _add_overrides(sp: argparse.ArgumentParser) -> None:
    """The options that override the instance's horizon, combine and mode."""
    sp.add_argument("--horizon", type=_horizon, help="auto (number of objects) or N steps")
    sp.add_argument("--combine", choices=["max", "sum"], help="override the instance's combine")
    sp.add_argument("--mode", choices=["both", "single-only", "pair-only"], help="override the instance's mode")


def _add_solve_parser(sub: Any, whole_process: bool) -> None:
    """``solve``: an instance, its engine, limits and reports (``whole_process``: its limit counts from the process's start)."""
    s = sub.add_parser("solve", help="solve an instance")
    s.add_argument("instance")
    s.add_argument("--engine", default="auto", help="auto|smt|astar|exact|basic|ons|lns|pddl:PLANNER (default auto)")
    _add_overrides(s)
    s.add_argument("--time-limit", type=_positive_float, metavar="SECONDS")
    s.add_argument(
        "--memory-limit",
        type=_positive_number,
        metavar="MB",
        help="search engines stop with their best plan at this resident memory (default: half the RAM)",
    )
    s.add_argument(
        "--gap", type=_gap, metavar="FRACTION", help="stop once (cost - lower bound) / cost is at most this (status feasible)"
    )
    s.add_argument("--seed", type=_seed, metavar="N", help="seed of the engines that randomise (lns, auto)")
    s.add_argument(
        "--initial", metavar="PLAN.json", help="start from this plan (validated first); no engine returns worse"
    )
    s.add_argument("--json", action="store_true", help="print the plan as one JSON document")
    s.add_argument(
        "--progress", action="store_true", help="show the incumbent, lower bound and gap on stderr (default on a terminal)"
    )
    s.add_argument("-o", "--output", type=_output_path, metavar="PLAN.json", help="write the plan here")
    talk = s.add_mutually_exclusive_group()
    talk.add_argument(
        "-q", "--quiet", action="store_true",
        help="print nothing but errors: no report, no progress (--json and -o still give the plan)",
    )
    talk.add_argument(
        "-v", "--verbose", action="store_true",
        help="report every statistic (each engine of auto too) and the lower bound of an optimal plan",
    )
    s.set_defaults(func=cmd_solve, whole_process=whole_process)


def _add_verify_parser(sub: Any) -> None:
    """``verify``: a plan checked and its cost recomputed."""
    v = sub.add_parser("verify", help="check a plan and recompute its cost")
    v.add_argument("instance")
    v.add_argument("plan")
    v.add_argument("--json", action="store_true")
    v.add_argument("--against", metavar="ENGINE", help="also solve with an optimal engine and report the gap")
    v.add_argument("--time-limit", type=_positive_float, metavar="SECONDS")
    v.add_argument(
        "--numeric", action="store_true", help="PLAN is a planner's plan for the --numeric PDDL export"
    )
    v.add_argument("-o", "--output", type=_output_path, metavar="PLAN.json", help="write the checked plan in the JSON plan format")
    _add_overrides(v)
    v.set_defaults(func=cmd_verify)


def _add_generate_parser(sub: Any) -> None:
    """``generate``: a random instance (paper Section 6.1, or the cooperative lab family)."""
    g = sub.add_parser("generate", help="a random instance (paper Section 6.1, or --family cooperative)")
    # sizes within mocct_smt.limits: larger ones cannot be built, or their path lengths overflow
    g.add_argument("--objects", type=_count(MAX_OBJECTS), required=True, metavar="N")
    g.add_argument("--robots", type=_count(MAX_ROBOTS), default=2, metavar="M")
    g.add_argument("--seed", type=_nonnegative_int, default=0)
    g.add_argument(
        "--family", choices=["paper", "cooperative"], default="paper",
        help="paper: Section 6.1 (objects of mass 1 at random); cooperative: clusters, heavy objects only pairs tow",
    )
    g.add_argument(
        "--side", type=_bounded_number(MAX_LENGTH, positive=True), default=None,
        help="arena side in cm (default 300, cooperative 600)",
    )
    g.add_argument("--goals", type=_count(MAX_OBJECTS), default=1)
    g.add_argument("--goal-at", choices=["center", "random"], default="center")
    g.add_argument("--solo-capacity", type=_bounded_number(MAX_MASS, positive=False), default=1)
    g.add_argument("--pair-capacity", type=_bounded_number(MAX_MASS, positive=False), default=3)
    g.add_argument("--tail-length", type=_bounded_number(MAX_LENGTH, positive=False), default=100)
    g.add_argument("--mode", choices=["both", "single-only", "pair-only"], default="both")
    g.add_argument("--combine", choices=["max", "sum"], default="max")
    g.add_argument("--goal", help="goal formula (default F1)")
    g.add_argument("--tags", help="comma-separated tags to draw from, e.g. pink,yellow")
    g.add_argument("--clusters", type=_count(MAX_OBJECTS), default=None, metavar="K",
                   help="cooperative: cluster centres (default objects // 5)")
    g.add_argument("--cluster-radius", type=_bounded_number(MAX_LENGTH, positive=False), default=45.0,
                   metavar="R", help="cooperative: objects within R of their centre (default 45; tails are 100)")
    g.add_argument("--heavy", type=_fraction, default=0.2,
                   help="cooperative: share of objects of mass 2, which only a pair tows (default 0.2)")
    g.add_argument("--light", type=_fraction, default=0.1, help="cooperative: share of objects of mass 0.5 (default 0.1)")
    g.add_argument("--robots-at", choices=["goal", "spread"], default="goal",
                   help="cooperative: robots start at G1, or at random points of the arena")
    g.add_argument("-o", "--output", type=_output_path, metavar="FILE")
    g.set_defaults(func=cmd_generate)


def _add_import_parser(sub: Any) -> None:
    """``import``: a CVRPLIB/TSPLIB file as an instance."""
    im = sub.add_parser("import", help="a CVRPLIB/TSPLIB file as an instance (the paper's reduction of routing)")
    im.add_argument("file", metavar="FILE.vrp|FILE.tsp")
    im.add_argument("-o", "--output", type=_output_path, metavar="INSTANCE.yaml", help="default: stdout")
    im.set_defaults(func=cmd_import)


def _add_export_smt_parser(sub: Any) -> None:
    """``export-smt``: the SMT encoding as SMT-LIB 2."""
    xs = sub.add_parser("export-smt", help="write the SMT encoding as SMT-LIB 2")
    xs.add_argument("instance")
    xs.add_argument("-o", "--output", type=_output_path, metavar="FILE.smt2", required=True)
    xb = xs.add_mutually_exclusive_group()
    xb.add_argument(
        "--bound", type=_nonnegative_number, metavar="COST", help="ask for a plan costing at most COST"
    )
    xb.add_argument(
        "--bound-scaled", type=_nonnegative_int, metavar="K", help="the same bound in the encoding's integer units"
    )
    xs.add_argument(
        "--bounds", choices=("static", "none"), default="static",
        help="state the encoding's implied lower bounds on the costs in the file (default static), or none",
    )
    xs.add_argument(
        "--hints", choices=("cvc5", "z3"),
        help="set this solver's own search options at the top of the file (cvc5: justification decisions; "
        "z3: its SAT-based core, sat.smt); "
        "default: none, a file for every solver",
    )
    _add_overrides(xs)
    xs.set_defaults(func=cmd_export_smt)


def _add_export_pddl_parser(sub: Any) -> None:
    """``export-pddl``: the PDDL domain and problem."""
    xp = sub.add_parser("export-pddl", help="write DIR/domain.pddl and DIR/problem.pddl")
    xp.add_argument("instance")
    xp.add_argument("-o", "--output", type=_output_path, metavar="DIR", required=True, help="directory for the two files")
    xp.add_argument("--numeric", action="store_true", help="numeric-fluent variant (for ENHSP)")
    xp.add_argument(
        "--ground", action="store_true",
        help="the ground export (one domain per instance) instead of the lifted one (domains/pddl/mocct/)",
    )
    _add_overrides(xp)
    xp.set_defaults(func=cmd_export_pddl)


def _add_plot_parser(sub: Any) -> None:
    """``plot``: a figure of an instance or a plan."""
    pl = sub.add_parser("plot", help="draw an instance, or a plan as one panel per step")
    pl.add_argument("instance")
    pl.add_argument("plan", nargs="?", metavar="PLAN.json", help="a plan to draw (checked by the validator)")
    pl.add_argument("-o", "--output", type=_output_path, metavar="FIGURE.png", required=True)
    _add_overrides(pl)
    pl.set_defaults(func=cmd_plot)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit code.

    Without ``argv`` this is the command itself (``sys.argv``), and the
    process's start-up counts against ``solve --time-limit``; a caller of
    ``main(argv)`` in a longer-lived process (a test, a notebook) gets the
    whole limit for the solve.
    """
    from .interrupt import sigint_guard

    # the first Ctrl-C (SIGTERM, SIGHUP) stops the engine like the time limit; a second one ends the process
    with sigint_guard(hard_exit=True, terminate=True):
        return _run(argv, whole_process=argv is None)


def console() -> NoReturn:
    """The command itself (``mocct-smt``, ``python -m mocct_smt``): :func:`main`, then the process ends at once.

    Ending it so skips the interpreter's teardown, which frees every object
    left (exact's unit rows at 1 000 sites: a second past ``--time-limit``,
    after the report is out). The output is flushed and the ``atexit``
    handlers run first; the threads left are daemons (a helper's watch).
    """
    code = main()
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(OSError, ValueError):  # a closed pipe: nothing more to say
            stream.flush()
    os._exit(code)


def _run(argv: Sequence[str] | None, whole_process: bool) -> int:
    parser = build_parser(whole_process)
    args = parser.parse_args(argv)
    try:
        code: int = args.func(args)
        return code
    except (EngineUnavailableError, UsageError) as exc:
        print(f"mocct-smt: {one_line(exc)}", file=sys.stderr)
        return EXIT_USAGE
    except MocctError as exc:  # invalid instance, goal or plan
        print(f"mocct-smt: {one_line(exc)}", file=sys.stderr)
        if isinstance(exc, InstanceError) and exc.detail:
            print(exc.detail, file=sys.stderr)
        return EXIT_INVALID
    except KeyboardInterrupt:
        print("mocct-smt: interrupted", file=sys.stderr)
        return EXIT_NO_PLAN
    except BrokenPipeError:
        return EXIT_OK


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())

"""The PDDL benchmark set of ``domains/pddl/benchmarks/``: problems of growing
size for the lifted domains, each with its optimum proven by ``astar``.

``python -m mocct_smt.pddl.benchmarks domains/pddl/benchmarks`` writes, for
every entry of :data:`BENCHMARKS`, ``NAME.yaml`` (the instance),
``NAME.pddl`` (the lifted problem; classical, or numeric for ``combine: max``
entries) and the two domain files, and the README's table with the optima.
``tests/pddl/test_benchmarks.py`` checks that the files are current and
(``--runslow``) recomputes every optimum.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from ..generate import generate_instance
from ..loader import load_instance
from .lifted import build_lifted, shared_domain_text

__all__ = ["BENCHMARKS", "Benchmark", "instance_data", "write_benchmarks"]

PAPER = Path(__file__).resolve().parents[2] / "domains" / "paper"


@dataclass(frozen=True)
class Benchmark:
    """One problem of the set: its name, how it is made, and its variant."""

    name: str
    source: str
    make: Callable[[], dict[str, Any]]

    @property
    def numeric(self) -> bool:
        return self.make().get("combine") == "max"


def _f5(n: int, seed: int = 0, **kw: Any) -> Callable[[], dict[str, Any]]:
    def make() -> dict[str, Any]:
        data = generate_instance(n, 2, seed, combine=kw.get("combine", "sum"), mode=kw.get("mode", "both"))
        data["name"] = f"f5-n{n}-s{seed}" + (f"-{kw['mode']}" if "mode" in kw else "")
        if kw.get("docked"):
            data["pairs"] = [["r1", "r2"]]
        if kw.get("hetero"):
            data["robots"][0]["tail_length"] = 60
            data["robots"][1]["solo_capacity"] = 2
        return data

    return make


def _paper(stem: str, combine: str) -> Callable[[], dict[str, Any]]:
    def make() -> dict[str, Any]:
        data = yaml.safe_load((PAPER / f"{stem}.yaml").read_text())
        data["combine"] = combine
        data["name"] = f"{stem}-{combine}"
        return data

    return make


def _gen(n: int, seed: int, **kw: Any) -> str:
    extra = "".join(f" --{k} {v}" for k, v in kw.items() if k in ("mode", "combine"))
    return f"mocct-smt generate --objects {n} --robots 2 --seed {seed}" + (extra or " --combine sum")


BENCHMARKS: list[Benchmark] = [
    *(Benchmark(f"p{n - 1:02d}-f5-n{n}", _gen(n, 0, combine="sum"), _f5(n)) for n in range(2, 7)),
    Benchmark("p06-f5-n6-s1", _gen(6, 1, combine="sum"), _f5(6, 1)),
    Benchmark("p07-f5-n6-s2", _gen(6, 2, combine="sum"), _f5(6, 2)),
    Benchmark("p08-f5-n4-s1", _gen(4, 1, combine="sum"), _f5(4, 1)),
    Benchmark("p09-f5-n5-s1", _gen(5, 1, combine="sum"), _f5(5, 1)),
    Benchmark("p10-single-n4", _gen(4, 0, mode="single-only", combine="sum"), _f5(4, 0, mode="single-only")),
    Benchmark("p11-single-n6", _gen(6, 0, mode="single-only", combine="sum"), _f5(6, 0, mode="single-only")),
    Benchmark("p12-pair-n4", _gen(4, 0, mode="pair-only", combine="sum"), _f5(4, 0, mode="pair-only")),
    Benchmark("p13-pair-n6", _gen(6, 0, mode="pair-only", combine="sum"), _f5(6, 0, mode="pair-only")),
    Benchmark("p14-docked-n4", _gen(4, 2, combine="sum") + ", pairs: [[r1, r2]]", _f5(4, 2, docked=True)),
    Benchmark(
        "p15-hetero-n4", _gen(4, 3, combine="sum") + ", r1 tail 60, r2 solo capacity 2", _f5(4, 3, hetero=True)
    ),
    Benchmark("p16-max-n3", _gen(3, 0, combine="max"), _f5(3, 0, combine="max")),
    Benchmark("p17-max-n4", _gen(4, 0, combine="max"), _f5(4, 0, combine="max")),
    Benchmark("p18-fig1-sum", "domains/paper/fig1.yaml, combine: sum", _paper("fig1", "sum")),
    Benchmark("p19-s2-sum", "domains/paper/s2.yaml, combine: sum", _paper("s2", "sum")),
    Benchmark("p20-physical-pair-sum", "domains/paper/physical-pair-only.yaml, combine: sum",
              _paper("physical-pair-only", "sum")),
    Benchmark("p21-physical-single-max", "domains/paper/physical-single-only.yaml (combine: max)",
              _paper("physical-single-only", "max")),
    Benchmark("p22-f5-n7", _gen(7, 0, combine="sum"), _f5(7)),
    Benchmark("p23-f5-n8", _gen(8, 0, combine="sum"), _f5(8)),
]


def instance_data(b: Benchmark) -> dict[str, Any]:
    """The instance of a benchmark as the mapping written to ``NAME.yaml``."""
    return b.make()


def write_benchmarks(out: Path, optima: dict[str, str] | None = None, time_limit: float = 300.0) -> dict[str, str]:
    """Write the set into ``out``; returns each problem's optimum as printed in the README.

    ``optima`` given: reuse them instead of solving (``astar`` proves each one otherwise).
    """
    from ..api import solve

    out.mkdir(parents=True, exist_ok=True)
    (out / "domain.pddl").write_text(shared_domain_text(False))
    (out / "domain-numeric.pddl").write_text(shared_domain_text(True))
    rows = []
    found: dict[str, str] = {}
    for b in BENCHMARKS:
        data = instance_data(b)
        (out / f"{b.name}.yaml").write_text(f"# {b.source}\n" + yaml.safe_dump(data, sort_keys=False))
        inst = load_instance(out / f"{b.name}.yaml")
        task = build_lifted(inst, numeric=b.numeric)
        (out / f"{b.name}.pddl").write_text(task.problem)
        if optima is not None and b.name in optima:
            opt = optima[b.name]
        else:
            res = solve(inst, "astar", time_limit=time_limit)
            opt = f"{res.cost:.3f}" if res.status.value == "optimal" and res.cost is not None else res.status.value
        found[b.name] = opt
        rows.append(
            f"| {b.name} | `{b.source}` | {'numeric' if b.numeric else 'classical'} | {inst.mode.value} | "
            f"{inst.combine.value} | {inst.n_objects} | {inst.n_robots} | {inst.horizon} | "
            f"{task.scale} | {opt} |"
        )
    (out / "README.md").write_text(_README.format(rows="\n".join(rows)))
    return found


_README = """\
# MOCCT benchmark problems for PDDL planners

Problems of growing size for the lifted MOCCT domains (`domain.pddl`, classical:
`:typing :negative-preconditions :equality :conditional-effects :action-costs`;
`domain-numeric.pddl` for `combine: max`, which it optimises). Each `NAME.pddl`
is the problem of `NAME.yaml`; a planner's plan maps back to steps, and is
checked, with

    mocct-smt verify NAME.yaml sas_plan            # add --numeric for the numeric ones

The optimum is the step-model optimum proven by this project's `astar` (path
lengths in cm, before the problem's integer cost scale: a plan's PDDL cost is
the optimum times `scale`, up to rounding). `python -m mocct_smt.pddl.benchmarks
domains/pddl/benchmarks` rewrites the set; `tests/pddl/test_benchmarks.py`
checks the files and (`--runslow`) recomputes the optima.

| problem | made by | variant | mode | combine | objects | robots | horizon | scale | optimum |
|---|---|---|---|---|---|---|---|---|---|
{rows}
"""


def read_optima(readme: Path) -> dict[str, str]:
    """The optimum column of the README's table."""
    out: dict[str, str] = {}
    for line in readme.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 10 and cells[0].startswith("p") and cells[0][1:3].isdigit():
            out[cells[0]] = cells[9]
    return out


def _main(argv: list[str]) -> int:
    argv = [a for a in argv if a != "--keep"] + (["--keep"] if "--keep" in argv else [])
    out = Path(argv[0]) if argv and argv[0] != "--keep" else PAPER.parent / "pddl" / "benchmarks"
    # --keep: reuse the README's proven optima (astar solves only the new problems)
    known = read_optima(out / "README.md") if "--keep" in argv and (out / "README.md").exists() else None
    if known is not None:
        known = {k: v for k, v in known.items() if _is_number(v)}
    for name, opt in write_benchmarks(out, known).items():
        print(name, opt, flush=True)
    return 0


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


if __name__ == "__main__":
    raise SystemExit(_main(sys.argv[1:]))

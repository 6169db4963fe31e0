"""Rebuild encodings/corpus: SMT-LIB exports of shipped scenarios with known answers.

For each scenario the ``smt`` engine proves the optimum (scaled units ``K``);
two files are written: ``<name>.opt.smt2`` (cost <= K: ``sat``) and
``<name>.below.smt2`` (cost <= K - 1: ``unsat``, the optimality proof), and for
infeasible scenarios one ``<name>.none.smt2`` (any cost: ``unsat``).
``expected.json`` records the answers and the optimum. Every file states the
encoding's static bounds (``export-smt``'s default ``--bounds static``;
``encodings/README.md``): implied constraints, the answers are those of the
encoding alone.

    .venv/bin/python encodings/build_corpus.py [--time-limit 60] [--only NAME ...]
    .venv/bin/python encodings/build_corpus.py --reexport   # the same questions, written again (no solving)

``--reexport`` writes every file of ``expected.json`` again from its instance,
horizon and bound, without solving: for a change of how the export writes
its questions (the answers stay the recorded ones).
"""

from __future__ import annotations

import argparse
import gzip
import json
from pathlib import Path

from mocct_smt import load_instance, solve
from mocct_smt.encode.smtlib import export_smtlib
from mocct_smt.plan import Status

ROOT = Path(__file__).resolve().parents[1]
OUT = Path(__file__).resolve().parent / "corpus"
#: files longer than this are written gzipped (``NAME.smt2.gz``; recheck.py reads both)
GZIP_ABOVE = 500_000


def _write(name: str, text: str) -> str:
    """Write ``name`` (gzipped past :data:`GZIP_ABOVE`, reproducibly), remove its other form; the name written."""
    plain, packed = OUT / name, OUT / f"{name}.gz"
    if len(text) > GZIP_ABOVE:
        packed.write_bytes(gzip.compress(text.encode(), compresslevel=9, mtime=0))
        plain.unlink(missing_ok=True)
        return packed.name
    plain.write_text(text)
    packed.unlink(missing_ok=True)
    return plain.name
SCENARIOS = [
    "domains/tiny/one-solo.yaml",
    "domains/tiny/two-solos-max.yaml",
    "domains/tiny/two-solos-sum.yaml",
    "domains/tiny/two-goals.yaml",
    "domains/tiny/heavy-pair.yaml",
    "domains/tiny/pink-only.yaml",
    "domains/tiny/skim-line.yaml",
    "domains/paper/fig1.yaml",
    "tests/data/spec_examples/ex02-merge-then-tow.yaml",
    "tests/data/spec_examples/ex03-dock-cost.yaml",
    "tests/data/spec_examples/ex07-infeasible.yaml",
    "tests/data/spec_examples/ex11-split.yaml",
    # larger: Figure 5 at n = 6 (mocct-smt generate --objects 6 --robots 2 --seed S) and the
    # paper's physical scenarios (seven objects; kept only when smt proves K within the limit)
    "domains/figure5/fig5-n6-s0.yaml",
    "domains/figure5/fig5-n6-s1.yaml",
    "domains/figure5/fig5-n6-s2.yaml",
    "domains/paper/physical-single-only.yaml",
    "domains/paper/physical-pair-only.yaml",
    "domains/paper/physical-both.yaml",
]


def reexport() -> None:
    """Write every file of ``expected.json`` again: its instance, horizon and scaled bound, the export of today."""
    expected = json.loads((OUT / "expected.json").read_text())
    written: dict[str, dict[str, object]] = {}
    for name, entry in sorted(expected.items()):
        inst = load_instance(ROOT / str(entry["instance"]))
        bound = entry["bound_scaled"]
        text = export_smtlib(inst, int(str(entry["horizon"])), None if bound is None else int(str(bound)),
                             bounds=str(entry["bounds"]))
        now = _write(name.removesuffix(".gz"), text)  # gzipped or not by its new size
        written[now] = entry
        print(f"{now}: {len(text)} bytes")
    (OUT / "expected.json").write_text(json.dumps(written, indent=1, sort_keys=True) + "\n")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--only", nargs="+", help="rebuild these scenarios (file stems) and keep the others' entries")
    ap.add_argument("--reexport", action="store_true", help="write the recorded questions again, without solving")
    args = ap.parse_args()
    OUT.mkdir(exist_ok=True)
    if args.reexport:
        reexport()
        return
    expected: dict[str, dict[str, object]] = {}
    if args.only:
        expected = json.loads((OUT / "expected.json").read_text())
    for rel in SCENARIOS:
        if args.only and Path(rel).stem not in args.only:
            continue
        inst = load_instance(ROOT / rel)
        res = solve(inst, "smt", time_limit=args.time_limit, close_gap=False)  # z3 proves K itself
        name = Path(rel).stem
        if res.status is Status.OPTIMAL:
            k = int(res.stats["scaled_cost"])
            for tag, bound, answer in (("opt", k, "sat"), ("below", k - 1, "unsat")):
                for old in (f"{name}.{tag}.smt2", f"{name}.{tag}.smt2.gz"):
                    expected.pop(old, None)
                written = _write(f"{name}.{tag}.smt2", export_smtlib(inst, inst.horizon, bound))
                expected[written] = {
                    "answer": answer, "instance": rel, "horizon": inst.horizon,
                    "bound_scaled": bound, "optimum": res.cost, "bounds": "static",
                }
        elif res.status is Status.INFEASIBLE:
            written = _write(f"{name}.none.smt2", export_smtlib(inst, inst.horizon))
            expected[written] = {
                "answer": "unsat", "instance": rel, "horizon": inst.horizon, "bound_scaled": None,
                "bounds": "static",
            }
        else:
            print(f"skipped {rel}: {res.status.value} within {args.time_limit:g} s")
            continue
        print(f"{rel}: {res.status.value} {res.cost}")
    (OUT / "expected.json").write_text(json.dumps(expected, indent=1, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()

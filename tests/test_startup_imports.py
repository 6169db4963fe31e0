"""What a solve imports: no heavy library it does not use (issue 33, Imports).

networkx, scipy and the solvers cost 0.3–0.5 s of CPU each per process,
which every timed run of a batch pays; they are imported where they are
used. A solve of a small file with coordinates by ``astar`` uses none.
"""

from __future__ import annotations

import json
import subprocess
import sys

from .conftest import DOMAINS

HEAVY = ("networkx", "scipy", "numpy", "z3", "pysmt", "pyvrp", "matplotlib", "vrplib", "unified_planning")

_PROBE = """
import json, sys
from mocct_smt.cli import main
code = main(["solve", sys.argv[1], "--engine", "astar", "--quiet"])
print(json.dumps([code, sorted(m for m in sys.argv[2:] if m in sys.modules)]))
"""


def test_an_astar_solve_imports_no_heavy_library() -> None:
    """Tests that `mocct-smt solve domains/paper/fig1.yaml --engine astar` ends with none of networkx, scipy, numpy and
    the solvers' modules imported."""
    out = subprocess.run(
        [sys.executable, "-c", _PROBE, str(DOMAINS / "paper" / "fig1.yaml"), *HEAVY],
        capture_output=True, text=True, timeout=120, check=True,
    ).stdout
    code, imported = json.loads(out.splitlines()[-1])
    assert code == 0
    assert imported == []

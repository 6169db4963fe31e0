"""Write the cooperative benchmark family: ``.venv/bin/python domains/cooperative/make.py``.

Every file is what ``mocct-smt generate`` writes for the options in
:data:`FAMILY` (its first line quotes the command); running this script
again rewrites them byte for byte (``tests/test_generate_cooperative.py``
checks that they are current).

* ``coop-*``: the lab family of issue 32 (``--family cooperative``):
  ``objects // 5`` cluster centres in a 600 × 600 arena, objects within 45
  of their centre (inside the tails' reach of 100), 20 % of mass 2 (only a
  pair tows them: C1 = 1, C2 = 3), 10 % of mass 0.5, robots at the central
  goal G1, every object to G1; n = 15, 25, 40 with 2, 3, 4 robots, under
  ``max`` and ``sum``.
* ``coop-*-spread-*``, ``coop-*-heavy-*``: the family's other settings
  (robots spread over the arena and two goal sites; more heavy objects in
  fewer, wider clusters).
* ``fig5-*``: the paper's Figure 5 setting (Section 6.1: 300 × 300 arena,
  objects of mass 1 at random, 2 robots at the centre, F1, ``max``) at 15–30
  objects (issue 34, item 9).
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent

#: file stem -> the options of ``mocct-smt generate``.
FAMILY: dict[str, list[str]] = {
    **{
        f"coop-n{n}-m{m}-{combine}": [
            "--family", "cooperative", "--objects", str(n), "--robots", str(m), "--seed", "0", "--combine", combine,
        ]
        for n, m in ((15, 2), (25, 3), (40, 4))
        for combine in ("max", "sum")
    },
    "coop-n20-m3-spread-g2-sum": [
        "--family", "cooperative", "--objects", "20", "--robots", "3", "--seed", "1", "--combine", "sum",
        "--robots-at", "spread", "--goals", "2",
    ],
    "coop-n30-m4-heavy-max": [
        "--family", "cooperative", "--objects", "30", "--robots", "4", "--seed", "2", "--heavy", "0.4",
        "--clusters", "4", "--cluster-radius", "80",
    ],
    **{f"fig5-n{n}-s3": ["--objects", str(n), "--robots", "2", "--seed", "3"] for n in (15, 20, 25, 30)},
}

#: The instances of the benchmark (bench/cooperative.py): the lab family and Figure 5's setting.
BENCH = tuple(stem for stem in FAMILY if "spread" not in stem and "heavy" not in stem)


def main() -> int:
    """Write every file of :data:`FAMILY` beside this script."""
    from mocct_smt.cli import main as cli

    for stem, options in FAMILY.items():
        code = cli(["generate", *options, "-o", str(HERE / f"{stem}.yaml")])
        if code != 0:
            return code
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Every benchmark of the project: ``make bench`` runs this file.

Each benchmark is a module of bench/ with a ``main(argv)``; extra command-line
arguments are passed to each (``make bench BENCH_ARGS="--fresh"``).
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import paper  # noqa: E402


def main(argv: list[str]) -> int:
    return paper.main(argv)


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

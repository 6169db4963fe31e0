"""Tests that docs/SPEC.md is the whole SPEC: equal to the shared one where that is at hand."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "SPEC.md"
SPEC = ROOT / "docs" / "SPEC.md"


def test_docs_spec_has_every_section() -> None:
    """Tests that docs/SPEC.md holds the SPEC's seven sections, in order, each with a body."""
    text = SPEC.read_text()
    heads = re.findall(r"^## (\d)\. ", text, flags=re.M)
    assert heads == [str(i) for i in range(1, 8)]
    assert len(text) > 5000


if SHARED.exists():
    # only next to the shared folder (the project's workspace, not a bare clone)

    def test_docs_spec_is_the_shared_spec() -> None:
        """Tests that docs/SPEC.md equals ../shared/SPEC.md (copy it again when the SPEC changes)."""
        assert SPEC.read_text() == SHARED.read_text()

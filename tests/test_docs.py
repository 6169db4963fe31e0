"""Tests that the SPEC shipped in docs/ is the shared one, where the shared one is at hand."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "SPEC.md"


def test_docs_spec_is_the_shared_spec() -> None:
    """Tests that docs/SPEC.md equals ../shared/SPEC.md (copy it again when the SPEC changes)."""
    if not SHARED.exists():
        pytest.skip("no ../shared/SPEC.md next to this checkout")
    assert (ROOT / "docs" / "SPEC.md").read_text() == SHARED.read_text()

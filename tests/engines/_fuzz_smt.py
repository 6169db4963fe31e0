"""Moved to :mod:`mocct_smt.generate` (``fuzz_data``, ``fuzz_instance``); this path keeps working for one release."""

from __future__ import annotations

from mocct_smt.generate import fuzz_data, fuzz_instance

__all__ = ["fuzz_data", "fuzz_instance"]

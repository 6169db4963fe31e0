"""Moved to :mod:`mocct_smt.bounds.delivery`; this path keeps working for one release."""

from __future__ import annotations

from ..bounds.delivery import MAX_EXACT, MAX_HUBS, MAX_MEMO, delivery_bound

__all__ = ["MAX_EXACT", "MAX_HUBS", "MAX_MEMO", "delivery_bound"]

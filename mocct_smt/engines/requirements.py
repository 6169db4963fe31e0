"""Moved to :mod:`mocct_smt.bounds.requirements`; this path keeps working for one release."""

from __future__ import annotations

from ..bounds.requirements import SiteRequirements, euclidean, only_at_atoms, site_requirements

__all__ = ["SiteRequirements", "euclidean", "only_at_atoms", "site_requirements"]

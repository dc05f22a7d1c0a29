"""Certified global transmission indices over W_rho (Section 5.2): enclosures of mu_min and mu_max.

mu_min is the minimum over W_rho of the smallest velocity transmission factor, mu_max the maximum of
the largest (as `orthoglide_sym.indices.global_indices` defines them); both come from `extremes` on the
unit joint box [rho_min / L, rho_max / L]^3 (the indices do not depend on L). When W_rho holds a
parallel singularity mu_max is unbounded, proved by a joint vector of W_rho's box beyond the region
R_L of eq. (4).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from ..errors import InputError
from ..indices import check_joint_limits, global_indices
from ..validate import exact, integer, show
from .extremes import MAX_BOXES_LIMIT, CertifiedExtreme, certified_extreme

WIDTH = Fraction(5, 10**9)  # enclosures of at most this width (outward rounding to 15 decimals adds 2e-15)
# boxes per extreme: enough for joint boxes from rho_min = 0.05 L up; a W_rho holding a parallel singularity whose mu_min lies on
# it (the joint-coordinate enclosures are first order only there) spends it and gets a wider enclosure, reported as such
MAX_BOXES = 12_000


@dataclass
class CertifiedIndices:
    """Certified mu_min and mu_max over W_rho for the joint limits [rho_min, rho_max] and link length L."""

    rho_min: float
    rho_max: float
    L: float
    mu_min: CertifiedExtreme
    mu_max: CertifiedExtreme

    @property
    def singular(self) -> bool:
        """Is mu_max proved unbounded (W_rho holds a parallel singularity, shown by `mu_max.witness`)?"""
        return self.mu_max.witness is not None

    @property
    def complete(self) -> bool:
        return self.mu_min.complete and self.mu_max.complete

    def as_dict(self) -> dict[str, Any]:
        """{"mu_min": {"lower", "upper"}, "mu_max": {"lower", "upper"}}: decimal strings rounded outward (upper None if unbounded)."""
        return {"mu_min": self.mu_min.interval(), "mu_max": self.mu_max.interval()}


def certify_indices(rho_min: Any, rho_max: Any, L: Any = 1.0, *, width: Any = WIDTH, max_boxes: Any = MAX_BOXES) -> CertifiedIndices:
    """Enclosures of mu_min and mu_max over W_rho (module docstring), each of width at most `width` unless the
    budget of `max_boxes` boxes per extreme runs out (then `complete` is False and the enclosure is wider).

    The arguments are checked as by `orthoglide_sym.indices.global_indices`; the joint limits are taken at their
    exact values, divided by L.
    """
    lo, hi, length = check_joint_limits(rho_min, rho_max, L)
    w = exact("width", width)
    if w <= 0:
        raise InputError(f"width must be positive, got {show(w)}")
    boxes = integer("max_boxes", max_boxes, 1, MAX_BOXES_LIMIT)
    unit_lo, unit_hi = Fraction(lo) / Fraction(length), Fraction(hi) / Fraction(length)
    fast = global_indices(lo, hi, length)  # the sampling search's extremes: hints where to look first
    low_hints = [[v / length for v in fast.where_min]]
    high_hints = [] if fast.where_max is None else [[v / length for v in fast.where_max]]
    low = certified_extreme("transmission", "min", "joint", unit_lo, unit_hi, None, w, boxes, low_hints)
    high = certified_extreme("transmission", "max", "joint", unit_lo, unit_hi, None, w, boxes, high_hints)
    return CertifiedIndices(lo, hi, length, low, high)

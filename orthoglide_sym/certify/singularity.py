"""Singularity-freeness of a joint box W_rho (with an optional software limit) by branch and bound."""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from ..errors import InputError
from ..validate import exact, show
from .balls import ball, square

SINGULARITY_DEPTH = 18  # bisections of the joint box (longest side first) before a box is left undecided


@dataclass
class SingularityReport:
    """Branch and bound over the joint box (cut by rho_x + rho_y + rho_z <= rho_sum_max): is G < 1 throughout?

    G = (sum rho_i^2 - 4)(sum rho_i^-2) is the left side of the region R_L of eq. (4) (L = 1): the
    workspace has an assembly with det J^-1 != 0 exactly where G < 1 (claim eq4-region).
    """

    label: str
    rho_min: Fraction
    rho_max: Fraction
    rho_sum_max: Fraction | None
    certified: int = 0  # boxes with sup G < 1
    outside: int = 0  # boxes beyond the software limit
    undecided: int = 0
    singular_point: list[str] | None = None  # a joint vector of the set with G > 1, proved
    processed: int = 0

    @property
    def regular(self) -> bool:
        return self.singular_point is None and self.undecided == 0

    def as_dict(self) -> dict[str, Any]:
        return {
            "label": self.label,
            "rho_min": str(self.rho_min),
            "rho_max": str(self.rho_max),
            "rho_sum_max": None if self.rho_sum_max is None else str(self.rho_sum_max),
            "max_depth": SINGULARITY_DEPTH,
            "boxes_processed": self.processed,
            "certified": self.certified,
            "outside": self.outside,
            "undecided": self.undecided,
            "singular_point": self.singular_point,
            "regular": self.regular,
        }


def _assembly_excess(box: tuple[tuple[Fraction, Fraction], ...]) -> Any:
    """G - 1 over the box, as a ball."""
    u = [square(ball(lo, hi)) for lo, hi in box]
    return (u[0] + u[1] + u[2] - 4) * (1 / u[0] + 1 / u[1] + 1 / u[2]) - 1


def _witness(box: tuple[tuple[Fraction, Fraction], ...], rho_sum_max: Fraction | None) -> tuple[Fraction, ...] | None:
    """The box's largest corner, slid along (-1, -1, -1) onto the software limit if beyond it (None if that leaves the box).

    G grows with every joint value near the flat singularity, so this is where a singular point shows first.
    """
    corner = tuple(hi for _, hi in box)
    if rho_sum_max is None or sum(corner) <= rho_sum_max:
        return corner
    shift = (sum(corner) - rho_sum_max) / 3
    point = tuple(v - shift for v in corner)
    return point if all(lo <= v for (lo, _), v in zip(box, point)) else None


def certify_singularity_free(label: str, rho_min: Fraction, rho_max: Fraction, rho_sum_max: Fraction | None = None) -> SingularityReport:
    """Prove G < 1 on [rho_min, rho_max]^3 (with the optional sum limit), or exhibit a point of it with G > 1.

    0 < rho_min < rho_max <= 2 (unit joint limits, eq. 2); rho_sum_max, when given, is positive.
    """
    if not isinstance(label, str):
        raise InputError(f"label must be a string, got {type(label).__name__}")
    rho_min, rho_max = exact("rho_min", rho_min), exact("rho_max", rho_max)
    if not 0 < rho_min < rho_max <= 2:
        raise InputError(f"rho_min and rho_max must satisfy 0 < rho_min < rho_max <= 2 (eq. 2, L = 1), got [{show(rho_min)}, {show(rho_max)}]")
    if rho_sum_max is not None:
        rho_sum_max = exact("rho_sum_max", rho_sum_max)
        if rho_sum_max <= 0:
            raise InputError(f"rho_sum_max must be positive, got {show(rho_sum_max)}")
    report = SingularityReport(label, rho_min, rho_max, rho_sum_max)
    stack: list[tuple[tuple[tuple[Fraction, Fraction], ...], int]] = [(((rho_min, rho_max),) * 3, 0)]
    while stack:
        box, depth = stack.pop()
        report.processed += 1
        if rho_sum_max is not None and sum(lo for lo, _ in box) > rho_sum_max:
            report.outside += 1
            continue
        excess = _assembly_excess(box)
        if excess < 0:
            report.certified += 1
            continue
        witness = _witness(box, rho_sum_max)
        if witness is not None and _assembly_excess(tuple((v, v) for v in witness)) > 0:
            report.singular_point = [str(v) for v in witness]  # a point of the set beyond R_L: proved singular
            return report
        if depth >= SINGULARITY_DEPTH:
            report.undecided += 1
            continue
        k = max(range(3), key=lambda i: box[i][1] - box[i][0])
        lo, hi = box[k]
        mid = (lo + hi) / 2
        for half in ((lo, mid), (mid, hi)):
            stack.append((box[:k] + (half,) + box[k + 1 :], depth + 1))
    return report


def prototype_singularity() -> list[SingularityReport]:
    """Each strategy's W_rho of the prototype (Section 6: mu = 1/2, unit joint limits), and strategy 1's with
    its software limit rho_x + rho_y + rho_z <= 3 rho(Q+). Rational end points just outside the floats, so the
    certified set contains the design's."""
    from ..design import criterion, unit_limits  # local: design imports the runtime's numerics, not needed above

    spec = criterion(mu=0.5)
    reports = []
    for strategy in (1, 2, 3):
        lo, hi, _, _, sum_max = unit_limits(strategy, spec)
        outward = Fraction(1, 10**12)
        rlo, rhi = Fraction(lo) - outward, Fraction(hi) + outward
        reports.append(certify_singularity_free(f"strategy {strategy}", rlo, rhi))
        if sum_max is not None:
            reports.append(certify_singularity_free(f"strategy {strategy}, software limit", rlo, rhi, Fraction(sum_max) + outward))
    return reports

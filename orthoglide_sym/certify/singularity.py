"""Singularity-freeness of a joint box W_rho (with an optional software limit) by branch and bound.

Over the joint box [rho_min, rho_max]^3, cut by rho_x + rho_y + rho_z <= rho_sum_max if given, mode
m = -1 of eq. (4), L = 1:

* parallel singularity: the assembly margin (B^2 - 4AC)/B^2 of eq. (4) (generated `assembly_margin`,
  = 1 - G with G = (sum rho^2 - 4)(sum rho^-2), the region R_L) is proved > 0 on every box of a cover
  (Taylor models), or a joint vector of the set with margin < 0 is exhibited: the margin is 4 at
  rho = (1, 1, 1), so it vanishes between the two, at a singular point of W_rho;
* serial singularity: the axial parts p_i - rho_i of the bars (generated `axial_parts_from_joints`, zero
  when a bar is orthogonal to its axis) are proved < 0 on every box of the same cover.

The set is regular when both hold everywhere. The witness of a singular set lies in the set itself
(inside the box and within the software limit), never on an enlarged box.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from ..errors import InputError
from ..validate import exact, show
from . import matrices as mx
from .balls import precision
from .boxes import ISOTROPIC_JOINTS, Box, Cut, Domain, cube
from .intervals import Interval, intervals
from .taylor import Taylor, Undefined, variables

SINGULARITY_DEPTH = 18  # bisections of the joint box (longest side first) before a box is left undecided
PREC = 128


@dataclass
class SingularityReport:
    """Branch and bound over the joint box (cut by rho_x + rho_y + rho_z <= rho_sum_max): is W_rho regular?"""

    label: str
    rho_min: Fraction
    rho_max: Fraction
    rho_sum_max: Fraction | None
    certified: int = 0  # boxes with margin > 0 and axial parts < 0 proved
    outside: int = 0  # boxes off the set's fundamental region (beyond the software limit, or off rho_x <= rho_y <= rho_z)
    undecided: int = 0
    singular_point: list[str] | None = None  # a joint vector of the set with margin < 0, proved
    processed: int = 0

    @property
    def regular(self) -> bool:
        return self.singular_point is None and self.undecided == 0

    def outcome(self) -> str:
        """'regular', 'singular' or 'undecided'."""
        return "regular" if self.regular else "singular" if self.singular_point else "undecided"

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
            "checks": "assembly margin > 0 (parallel) and axial parts p_i - rho_i < 0 (serial)",
        }


def _regular_box(box: Box) -> bool:
    """Margin > 0 and every axial part < 0 over the whole box: interval arithmetic (sharp on wide boxes), then Taylor
    models (sharp on small ones)."""
    g = mx.generated()
    for rho in (intervals(box.bounds), variables(box.centre(), box.half_widths())):
        try:
            margin = g.assembly_margin(*rho)
            if not _positive(margin):
                continue
            parts = g.axial_parts_from_joints(*rho, mx.root_of_margin(margin))
            if all(_positive(-p) for p in parts):
                return True
        except (Undefined, ZeroDivisionError, ValueError):
            continue
    return False


def _positive(x: Any) -> bool:
    """Is the Interval, Taylor model or ball certainly > 0 (over the whole box)?"""
    if isinstance(x, Interval):
        return x.positive()
    return bool((x.enclosure() if isinstance(x, Taylor) else x) > 0)


def _witness(box: Box, cut: Cut | None) -> tuple[Fraction, ...] | None:
    """The box's largest corner, slid along (-1, -1, -1) onto the software limit if beyond it (None if that leaves the box).

    The margin falls with every joint value near the flat singularity, so this is where a singular point shows first.
    """
    corner = tuple(hi for _, hi in box.bounds)
    if cut is None or cut.value(corner) <= cut.limit:
        return corner
    shift = (cut.value(corner) - cut.limit) / len(corner)
    point = tuple(v - shift for v in corner)
    return point if box.contains(point) else None


def certify_singularity_free(label: str, rho_min: Any, rho_max: Any, rho_sum_max: Any = None) -> SingularityReport:
    """Prove the joint box [rho_min, rho_max]^3 (with the optional sum limit) free of parallel and serial
    singularities, or exhibit a joint vector of the set beyond the region R_L (module docstring).

    0 < rho_min < rho_max <= 2 (unit joint limits, eq. 2); rho_sum_max, when given, is at least 3
    (so that the set holds rho = (1, 1, 1)). Floats are taken at their exact values.
    """
    if not isinstance(label, str):
        raise InputError(f"label must be a string, got {type(label).__name__}")
    rho_min, rho_max = exact("rho_min", rho_min), exact("rho_max", rho_max)
    if not 0 < rho_min < rho_max <= 2:
        raise InputError(f"rho_min and rho_max must satisfy 0 < rho_min < rho_max <= 2 (eq. 2, L = 1), got [{show(rho_min)}, {show(rho_max)}]")
    cut = None
    if rho_sum_max is not None:
        limit = exact("rho_sum_max", rho_sum_max)
        if limit < sum(ISOTROPIC_JOINTS):
            raise InputError(f"rho_sum_max must be at least 3 (rho = (1, 1, 1) in the set), got {show(limit)}")
        cut = Cut((0, 1, 2), limit)
    report = SingularityReport(label, rho_min, rho_max, None if cut is None else cut.limit)
    domain = Domain(cube(rho_min, rho_max), cut, symmetric=(0, 1, 2))
    with precision(PREC):
        stack: list[tuple[Box, int]] = [(domain.box, 0)]
        while stack:
            box, depth = stack.pop()
            report.processed += 1
            if not domain.meets(box):
                report.outside += 1
                continue
            box = domain.contract(box)
            if _regular_box(box):
                report.certified += 1
                continue
            witness = _witness(box, cut)
            if witness is not None and mx.assembly_margin_at(witness) < 0:
                report.singular_point = [str(v) for v in witness]  # a point of the set beyond R_L: proved singular
                return report
            if depth >= SINGULARITY_DEPTH:
                report.undecided += 1
                continue
            k = max(range(len(box.bounds)), key=box.width)
            stack.extend((half, depth + 1) for half in box.split(k))
    return report


def prototype_singularity() -> list[SingularityReport]:
    """Each strategy's W_rho of the prototype (Section 6: mu = 1/2, unit joint limits), and strategy 1's with
    its software limit rho_x + rho_y + rho_z <= 3 rho(Q+): the design's binary64 values, exactly."""
    from ..design import criterion, unit_limits  # local: design imports the runtime's numerics, not needed above

    spec = criterion(mu=0.5)
    reports = []
    for strategy in (1, 2, 3):
        lo, hi, _, _, sum_max = unit_limits(strategy, spec)
        reports.append(certify_singularity_free(f"strategy {strategy}", lo, hi))
        if sum_max is not None:
            reports.append(certify_singularity_free(f"strategy {strategy}, software limit", lo, hi, sum_max))
    return reports


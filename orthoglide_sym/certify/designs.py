"""Certificates of the designs of Table 3 (Section 6): the printed design, proved on its whole cube and joint space.

What is proved is the design exactly as `orthoglide design --json` prints it: its binary64 values taken as
exact rationals (JSON round-trips them), the cube [p_min, p_max]^3 and the joint box [rho_min, rho_max]^3
(with the software limit rho_x + rho_y + rho_z <= rho_sum_max, when given) of a manipulator with link length
L, divided by L. For each strategy:

* cube: certified enclosures of the smallest and largest transmission factor over W_p (and of the
  manipulability's minimum or the condition number's maximum when those are the specification);
* joint_space: the same over W_rho, unbounded above when W_rho holds a parallel singularity, and
  `regular`: W_rho free of parallel and serial singularities, proved (`singularity`);
* exceeds_by: where a bound is not proved strictly, the most by which the set can exceed it (for the cube
  and each joint space), rounded up; a design whose cube vertex sits on its bound exceeds it by at most
  the effect of rounding its values to binary64, 1e-15 or so;
* slack: the most any bound of the specification may be exceeded on the cube (0 when all hold strictly);
* holds: the requested bounds hold on the whole cube up to that slack, and the slack is at most
  ROUNDING_SLACK relative to the bound: far above the effect of binary64 rounding, far below the
  tolerance of the design search (`orthoglide_sym.design.SPEC_TOLERANCE`), so a design that overshoots
  its bound by more than rounding does not hold, and says by how much; `strict`: the bounds hold with
  no slack at all.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from ..design import Design, StrategyDesign
from ..errors import InputError
from . import matrices as mx
from .balls import decimal, scientific_up
from .extremes import PLACES, WIDTH, CertifiedExtreme, certified_extreme
from .singularity import SingularityReport, certify_singularity_free

DESIGN_BOXES = 50_000  # box budget per extreme
DECIDE_WIDTH = Fraction(1, 10**15)  # an extreme whose enclosure holds its bound is narrowed to this width
ROUNDING_SLACK = Fraction(1, 10**12)  # relative to the bound: the excess allowed for a design rounded to binary64


@dataclass
class SpaceCertificate:
    """Certified extremes over one set (the cube, the joint space, or the joint space under its software limit)."""

    extremes: dict[str, CertifiedExtreme]  # "mu_min", "mu_max", and "manipulability_min" or "condition_max" for those specifications
    exceeds_by: dict[str, Fraction | None]  # bound -> the most the set may exceed it by (None: unbounded), where not proved
    singularity: SingularityReport | None = None  # joint spaces only

    def as_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {name: e.interval() for name, e in self.extremes.items()}
        if self.exceeds_by:
            out["exceeds_by"] = {k: "unbounded" if v is None else scientific_up(v) for k, v in self.exceeds_by.items()}
        if self.singularity is not None:
            out["regular"] = self.singularity.regular
            if self.singularity.singular_point is not None:
                out["singular_point"] = self.singularity.singular_point
            elif not self.singularity.regular:
                out["undecided_boxes"] = self.singularity.undecided
        return out


@dataclass
class StrategyCertificate:
    strategy: int
    L: Fraction
    cube: SpaceCertificate
    joint_space: SpaceCertificate
    limited: SpaceCertificate | None
    rho_sum_max: Fraction | None
    bounds: dict[str, Fraction]  # the specification's bounds on the cube: name ("mu_min", ...) -> value

    @property
    def strict(self) -> bool:
        """The requested bounds hold on the whole cube, with no slack."""
        return not self.cube.exceeds_by

    @property
    def slack(self) -> Fraction | None:
        """The most any requested bound may be exceeded on the cube (0 when strict, None when unbounded)."""
        excess = list(self.cube.exceeds_by.values())
        return None if None in excess else max((e for e in excess if e is not None), default=Fraction(0))

    @property
    def holds(self) -> bool:
        """The requested bounds hold on the whole cube up to `slack`, at most ROUNDING_SLACK relative to each bound."""
        return all(e is not None and e <= ROUNDING_SLACK * abs(self.bounds[k]) for k, e in self.cube.exceeds_by.items())

    def as_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"cube": self.cube.as_dict(), "joint_space": self.joint_space.as_dict()}
        if self.limited is not None:
            out["joint_space_limited"] = {"rho_sum_max": decimal(self.rho_sum_max * self.L, True, PLACES), **self.limited.as_dict()}  # type: ignore[operator]
        slack = self.slack
        out["slack"] = "unbounded" if slack is None else scientific_up(slack)
        out["strict"] = self.strict
        out["holds"] = self.holds
        out["proved"] = STATEMENT
        return out


STATEMENT = (
    "proved for the design exactly as printed by --json (its binary64 values as exact rationals): transmission factors over "
    "the cube W_p and the joint space W_rho (mode m = -1), enclosures rounded outward, excesses over the bounds rounded up; "
    "holds = the requested bounds hold on the whole cube up to slack, which is at most 1e-12 relative to the bound (binary64 "
    "rounding of the design); strict = they hold with no slack"
)


def _extremes(spec: Any, coordinates: str, lo: Fraction, hi: Fraction, cut: Fraction | None) -> dict[str, CertifiedExtreme]:
    out = {
        "mu_min": certified_extreme("transmission", "min", coordinates, lo, hi, cut, WIDTH, DESIGN_BOXES),
        "mu_max": certified_extreme("transmission", "max", coordinates, lo, hi, cut, WIDTH, DESIGN_BOXES),
    }
    if spec.index == "manipulability":
        out["manipulability_min"] = certified_extreme("manipulability", "min", coordinates, lo, hi, cut, WIDTH, DESIGN_BOXES)
    elif spec.index == "condition":
        out["condition_max"] = certified_extreme("condition", "max", coordinates, lo, hi, cut, WIDTH, DESIGN_BOXES)
    return out


def _bounds(spec: Any) -> dict[str, Fraction]:
    """The specification's bounds by the name of the extreme they bound."""
    if spec.index == "transmission":
        return {"mu_min": Fraction(spec.low), "mu_max": Fraction(spec.high)}
    if spec.index == "manipulability":
        return {"manipulability_min": Fraction(spec.low)}
    return {"condition_max": Fraction(spec.high)}


def _violations(spec: Any, extremes: dict[str, CertifiedExtreme]) -> dict[str, Fraction | None]:
    """Bound name -> how far the enclosure reaches beyond it (only where the bound is not proved; None: unbounded)."""
    out: dict[str, Fraction | None] = {}
    for name, bound in _bounds(spec).items():
        e = extremes[name]
        if name.endswith("_min") and e.lower < bound:
            out[name] = bound - e.lower
        elif name.endswith("_max") and (e.upper is None or e.upper > bound):
            out[name] = None if e.upper is None else e.upper - bound
    return out


def certify_strategy(spec: Any, s: StrategyDesign) -> StrategyCertificate:
    """The certificate of one strategy's design (module docstring)."""
    L = Fraction(s.L)
    p_lo, p_hi = Fraction(s.p_min) / L, Fraction(s.p_max) / L
    r_lo, r_hi = Fraction(s.rho_min) / L, Fraction(s.rho_max) / L
    if not (p_lo <= 0 <= p_hi and mx.inside_cylinders(p_lo, p_hi) and 0 < r_lo <= 1 <= r_hi <= 2):
        raise InputError(f"strategy {s.strategy}: the design's cube or joint box is outside the range the certificates cover")
    cube = _space(spec, "cartesian", p_lo, p_hi, None, None)
    joint = _space(spec, "joint", r_lo, r_hi, None, f"strategy {s.strategy}")
    limited, cut = None, None
    if s.rho_sum_max is not None:
        cut = Fraction(s.rho_sum_max) / L
        limited = _space(spec, "joint", r_lo, r_hi, cut, f"strategy {s.strategy}, software limit")
    return StrategyCertificate(s.strategy, L, cube, joint, limited, cut, _bounds(spec))


def _space(spec: Any, coordinates: str, lo: Fraction, hi: Fraction, cut: Fraction | None, label: str | None) -> SpaceCertificate:
    extremes = _extremes(spec, coordinates, lo, hi, cut)
    for name in _violations(spec, extremes):  # a bound not proved but near the enclosure: narrow it, to decide or say by how much
        e, bound = extremes[name], _bounds(spec)[name]
        if e.upper is not None and e.width is not None and e.width > DECIDE_WIDTH and e.lower - e.width <= bound <= e.upper + e.width:
            extremes[name] = certified_extreme(e.index, e.pick, coordinates, lo, hi, cut, DECIDE_WIDTH, DESIGN_BOXES)
    singularity = None if label is None else certify_singularity_free(label, lo, hi, cut)
    return SpaceCertificate(extremes, _violations(spec, extremes), singularity)


def certify_design(design: Any) -> list[StrategyCertificate]:
    """One certificate per strategy of the design (an `orthoglide_sym.design.Design`)."""
    if not isinstance(design, Design):
        raise InputError(f"design must be an orthoglide_sym.design.Design, got {type(design).__name__}")
    return [certify_strategy(design.spec, s) for s in design.strategies]

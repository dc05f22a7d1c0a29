"""Certified global extremes of a dexterity index over the joint box W_rho or the Cartesian cube W_p.

The indices, as in `orthoglide_sym.extremes` (unit link length L = 1):

* "transmission", pick "min": the smallest velocity transmission factor over the set, the minimum
  of lambda_max(M)^(-1/2), M = J^-1 J^-T; pick "max": the largest, the maximum of lambda_max(N)^(1/2),
  N = J^T J (Section 4.3). Both are maxima of a largest eigenvalue, which the branch and bound of
  `optimise` bounds to second order.
* "manipulability": w = det J^-1 (eq. 6; positive on the sets considered, eq. 8).
* "condition": cond = sigma_max / sigma_min = (lambda_max(M) lambda_max(N))^(1/2) (eq. 13).

The joint box [lo, hi]^3 is mapped by the direct kinematics (4), mode m = -1, optionally cut by
rho_x + rho_y + rho_z <= rho_sum_max; it is searched in the coordinates u = 1/rho (exact boxes,
tighter enclosures near small rho) unless it is cut. The cube is [lo, hi]^3 in Cartesian
coordinates, mapped by the inverse kinematics (3), branch s = +1. Both are symmetric under the
permutations of the axes, so only the region x <= y <= z is covered. On the Q-axis the spectrum
comes from the closed forms (1 + 2chi, 1 - chi, 1 - chi) of eq. (7).

When the joint set reaches beyond the region R_L of eq. (4) the largest factor and the condition
number are unbounded and the manipulability's minimum is 0, proved by a point of the set with
assembly margin < 0 (`singularity`): the margin is 4 > 0 at rho = (1, 1, 1), so it vanishes on the
segment between, at a parallel singularity of W_rho (det J^-1 = 0). The other extremes are then
bounded over the assemblable part of the boxes straddling the boundary of R_L.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from ..errors import InputError
from ..validate import exact, integer, one_of, show
from . import matrices as mx
from .balls import bounds, decimal, exact_ball, load_flint, precision
from .boxes import DIMENSION, ISOTROPIC_JOINTS, Box, Cut, Domain, cube, grid
from .optimise import PREC, Chart, Problem
from .optimise import extreme as search
from .singularity import certify_singularity_free

INDICES = ("transmission", "manipulability", "condition")
COORDINATES = ("joint", "cartesian")
WIDTH = Fraction(1, 10**9)  # the default width of the enclosures of the index
PLACES = 15  # decimals of the outward-rounded strings
MAX_BOXES, MAX_BOXES_LIMIT = 100_000, 10**7


@dataclass
class CertifiedExtreme:
    """A certified enclosure [lower, upper] of the global min or max of an index over W_rho or W_p (L = 1).

    `upper` is None when the index is proved unbounded above (then `witness` is a joint vector of the set
    beyond the region R_L, and no search ran; the same witness proves a manipulability minimum of 0). `where` is an exact
    point (physical coordinates) at which the index lies in the enclosure, `box` the hull of the boxes that may hold the extreme (everywhere else the
    index is proved worse), `attained_at_vertex` that the extreme is attained exactly at `where`.
    `complete` is False when the box budget ran out before the width was reached (the enclosure is rigorous,
    only wider).
    """

    index: str
    pick: str
    coordinates: str
    lo: Fraction
    hi: Fraction
    rho_sum_max: Fraction | None
    lower: Fraction
    upper: Fraction | None
    where: tuple[Fraction, ...] | None = None
    box: Box | None = None
    candidates: int = 0
    attained_at_vertex: bool = False
    complete: bool = True
    witness: tuple[Fraction, ...] | None = None
    boxes: int = 0
    reduced: int = 0
    seconds: float = 0.0

    @property
    def width(self) -> Fraction | None:
        return None if self.upper is None else self.upper - self.lower

    def interval(self, places: int = PLACES) -> dict[str, str | None]:
        """{"lower", "upper"} as decimal strings rounded outward ("upper" None when unbounded)."""
        return {"lower": decimal(self.lower, False, places), "upper": None if self.upper is None else decimal(self.upper, True, places)}

    def contains(self, value: float, slack: float = 0.0) -> bool:
        """Does the enclosure, widened by `slack`, hold the float value?"""
        v = Fraction(value)
        return self.lower - Fraction(slack) <= v and (self.upper is None or v <= self.upper + Fraction(slack))

    def as_dict(self, places: int = PLACES) -> dict[str, Any]:
        return {
            **self.interval(places),
            "where": None if self.where is None else [str(v) for v in self.where],
            "box": None if self.box is None else self.box.as_strings(),
            "candidates": self.candidates,
            "attained_at_vertex": self.attained_at_vertex,
            "complete": self.complete,
            "unbounded_witness": None if self.witness is None else [str(v) for v in self.witness],
            "boxes": self.boxes,
        }


def extreme(
    index: Any,
    pick: Any,
    lo: Any,
    hi: Any,
    coordinates: Any = "joint",
    rho_sum_max: Any = None,
    *,
    width: Any = WIDTH,
    max_boxes: Any = MAX_BOXES,
) -> CertifiedExtreme:
    """The certified global min (pick="min") or max ("max") of `index` over the joint box [lo, hi]^3, cut by
    rho_x + rho_y + rho_z <= rho_sum_max if given, or over the cube [lo, hi]^3 ("cartesian"): an enclosure of
    width at most `width` unless `max_boxes` boxes did not suffice (module docstring). L = 1.

    Joint boxes need 0 < lo <= 1 <= hi <= 2 (eq. 2; W_rho holds the isotropic point) and rho_sum_max >= 3;
    cubes need lo <= 0 <= hi inside the cylinders C_L of eq. (3). Floats are taken at their exact values.
    """
    index = one_of("index", index, INDICES)
    pick = one_of("pick", pick, ("min", "max"))
    coordinates = one_of("coordinates", coordinates, COORDINATES)
    lo, hi = exact("lo", lo), exact("hi", hi)
    cut = None if rho_sum_max is None else exact("rho_sum_max", rho_sum_max)
    width = exact("width", width)
    if width <= 0:
        raise InputError(f"width must be positive, got {show(width)}")
    max_boxes = integer("max_boxes", max_boxes, 1, MAX_BOXES_LIMIT)
    if not lo < hi:
        raise InputError(f"lo must be smaller than hi, got [{_text(lo)}, {_text(hi)}]")
    if coordinates == "joint":
        if not 0 < lo <= 1 <= hi <= 2:
            raise InputError(f"lo and hi of a joint box must satisfy 0 < lo <= 1 <= hi <= 2 (eq. 2, L = 1), got [{_text(lo)}, {_text(hi)}]")
        if cut is not None and cut < sum(ISOTROPIC_JOINTS):
            raise InputError(f"rho_sum_max must be at least 3 (rho = (1, 1, 1) is in W_rho), got {_text(cut)}")
    else:
        if cut is not None:
            raise InputError("rho_sum_max applies to joint boxes only (coordinates='joint')")
        if not lo <= 0 <= hi:
            raise InputError(f"lo and hi of a cube must satisfy lo <= 0 <= hi (the isotropic point p = 0 in it), got [{_text(lo)}, {_text(hi)}]")
        if not mx.inside_cylinders(lo, hi):
            raise InputError(f"lo and hi: the cube [{_text(lo)}, {_text(hi)}]^3 must lie inside the cylinders C_L of eq. (3)")
    return certified_extreme(index, pick, coordinates, lo, hi, cut, width, max_boxes)


def _text(x: Fraction) -> str:
    """A short decimal of x for messages (floats overflow past 1e308)."""
    try:
        return f"{float(x):g}"
    except OverflowError:
        return f"{'-' if x < 0 else ''}1e308 or more in magnitude"


def certified_extreme(
    index: str, pick: str, coordinates: str, lo: Fraction, hi: Fraction, cut: Fraction | None, width: Fraction, max_boxes: int,
    hints: Sequence[Sequence[float]] = (),
) -> CertifiedExtreme:
    """`extreme` on arguments already checked; `hints`: points (L = 1) where a sampling search found the extreme, evaluated
    first to speed the search up (the enclosure does not depend on them)."""
    if coordinates == "joint" and (index, pick) in (("transmission", "max"), ("condition", "max"), ("manipulability", "min")):
        singular = certify_singularity_free("W_rho", lo, hi, cut)
        if singular.singular_point is not None:  # det J^-1 = 0 at a point of W_rho: unbounded above, or a minimum of 0
            witness = tuple(Fraction(v) for v in singular.singular_point)
            if index == "manipulability":
                return CertifiedExtreme(index, pick, coordinates, lo, hi, cut, Fraction(0), Fraction(0), witness=witness)
            return CertifiedExtreme(index, pick, coordinates, lo, hi, cut, Fraction(1), None, witness=witness)
    with precision(PREC):
        problem = _problem(index, pick, coordinates, lo, hi, cut, tuple(tuple(Fraction(v) for v in h) for h in hints))
        maximise = pick == "max" if index != "transmission" else True
        transform = _transform(index, pick)
        half = exact_ball(width) / 2

        def goal(attained: Any, bound: Any) -> bool:
            a, b = transform(*((attained, bound) if maximise else (-bound, -attained)))
            return bool(b - a <= half)

        found = search(problem, maximise, goal, max_boxes)
        low, high = transform(found.lower, found.upper)
        lower = bounds(low)[0]
        upper = bounds(high)[1] if high.is_finite() else None
        if index == "condition":
            lower = max(lower, Fraction(1))  # cond >= 1 by definition
        return CertifiedExtreme(
            index, pick, coordinates, lo, hi, cut, lower, upper, found.where, found.box(), len(found.candidates),
            found.attained_at_vertex, found.complete, None, found.boxes, found.reduced, found.seconds,
        )


def _transform(index: str, pick: str) -> Any:
    """(q_lower, q_upper) -> (index_lower, index_upper), balls, for q the product of the factors' lambda_max."""
    flint = load_flint()

    def f(ql: Any, qu: Any) -> tuple[Any, Any]:
        low, high = flint.arb(ql.lower()), flint.arb(qu.upper())
        low = low if low > 0 else flint.arb(0)
        if index == "transmission" and pick == "min":  # mu = lambda_max(M)^(-1/2), decreasing in q
            top = flint.arb(low.rsqrt().upper()) if low > 0 else flint.arb("inf")
            return flint.arb(high.rsqrt().lower()), top
        if index in ("transmission", "condition"):  # sqrt(q)
            return flint.arb(low.sqrt().lower()), flint.arb(high.sqrt().upper()) if high.is_finite() else high
        return low, high

    return f


# --------------------------------------------------------------------------- problems


def _factor_kinds(index: str, pick: str) -> tuple[str, ...]:
    """The matrix whose lambda_max is sought: M, N, K = M (x) N (lambda_max = cond^2), or w = [[det J^-1]]."""
    if index == "transmission":
        return ("M",) if pick == "min" else ("N",)
    return ("w",) if index == "manipulability" else ("K",)


FUNCTIONS: dict[str, dict[str, mx.MatrixFunction]] = {
    "cartesian": {"M": mx.gram_cartesian, "N": mx.inverse_cartesian, "w": mx.manipulability_cartesian, "K": mx.condition_cartesian},
    "joint": {"M": mx.gram_joint, "N": mx.inverse_joint, "w": mx.manipulability_joint, "K": mx.condition_joint},
    "reciprocal": {
        "M": mx.gram_joint_reciprocal,
        "N": mx.inverse_joint_reciprocal,
        "w": mx.manipulability_joint_reciprocal,
        "K": mx.condition_joint_reciprocal,
    },
}


def _problem(
    index: str, pick: str, coordinates: str, lo: Fraction, hi: Fraction, cut: Fraction | None, hints: tuple[tuple[Fraction, ...], ...] = ()
) -> Problem:
    kinds = _factor_kinds(index, pick)
    if coordinates == "cartesian":
        chart, box, table = Chart(), cube(lo, hi), "cartesian"
        cuts = _uniform_cuts(lo, hi, [Fraction(0)])
        domain = Domain(box, symmetric=(0, 1, 2))
    elif cut is None:
        chart, box, table = Chart("reciprocal"), cube(1 / hi, 1 / lo), "reciprocal"
        cuts = _geometric_cuts(1 / hi, 1 / lo, [Fraction(1)])
        domain = Domain(box, symmetric=(0, 1, 2))
    else:
        chart, box, table = Chart(), cube(lo, hi), "joint"
        cuts = _geometric_cuts(lo, hi, [Fraction(1)])
        domain = Domain(box, Cut((0, 1, 2), cut), symmetric=(0, 1, 2))
    functions = tuple(FUNCTIONS[table][k] for k in kinds)

    def closed_form(x: tuple[Fraction, ...]) -> tuple[Any, ...] | None:
        return _on_axis(x, kinds, coordinates)

    def fallback(i: int, b: Box) -> Sequence[Sequence[Any]] | None:
        return mx.clipped_joint(kinds[i], b, reciprocal=table == "reciprocal")

    initial = tuple(b for b in grid(box, [cuts] * DIMENSION) if domain.meets(b))
    floor = Fraction(1) if kinds == ("K",) else None  # cond >= 1
    anchor = tuple(Fraction(0) for _ in range(DIMENSION)) if coordinates == "cartesian" else ISOTROPIC_JOINTS  # u = 1/rho = 1 there too
    return Problem(
        domain, functions, chart, initial, closed_form, fallback=fallback if coordinates == "joint" else None, floor=floor, anchor=anchor,
        hints=hints,
    )


def _on_axis(x: tuple[Fraction, ...], kinds: tuple[str, ...], coordinates: str) -> tuple[Any, ...] | None:
    """lambda_max of each factor at a Q-axis point from the closed-form singular values of eq. (7), else None."""
    if not x[0] == x[1] == x[2]:
        return None
    g = mx.generated()
    ball = exact_ball(x[0])
    values = g.qaxis_singular_values_from_rho(ball) if coordinates == "joint" else g.qaxis_singular_values_from_point(ball)
    largest, smallest = values[0].max(values[1]), values[0].min(values[1])
    table = {"M": largest * largest, "N": 1 / (smallest * smallest), "w": values[0] * values[1] * values[2]}
    table["K"] = table["M"] * table["N"]
    return tuple(table[k] for k in kinds)


def _geometric_cuts(lo: Fraction, hi: Fraction, extra: Sequence[Fraction]) -> list[Fraction]:
    """Interior cuts of [lo, hi], 0 < lo: about two per doubling and at least three, plus `extra`; rationals."""
    n = max(4, math.ceil(2 * math.log2(float(hi / lo))))
    ratio = float(hi / lo) ** (1 / n)
    cuts = [Fraction(float(lo) * ratio**k).limit_denominator(2**20) for k in range(1, n)]
    return sorted({c for c in [*cuts, *extra] if lo < c < hi})


def _uniform_cuts(lo: Fraction, hi: Fraction, extra: Sequence[Fraction]) -> list[Fraction]:
    return sorted({c for c in [lo + (hi - lo) * Fraction(k, 4) for k in range(1, 4)] + list(extra) if lo < c < hi})

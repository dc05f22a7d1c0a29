"""Proposition 2: the largest cube inside W_rho(Q+, Q-) has the vertices Q*+ and Q-, by branch and bound.

W_rho is the set of points p (inside the cylinders p_j^2 + p_k^2 <= 1) whose joint values (3), branch
s = +1, lie in [rho_min, rho_max] = [rho(Q-), rho(Q+)] of (38). Over a cube [l, l + s]^3 (faces parallel to
the coordinate planes, as the paper argues) rho_i = p_i + sqrt(1 - p_j^2 - p_k^2) is largest at p_i = l_i + s
with p_j^2 + p_k^2 smallest (d_j^2 + d_k^2, d_j the distance from 0 to [l_j, l_j + s]) and smallest at p_i = l_i
with p_j^2 + p_k^2 largest (D_j^2 + D_k^2, D_j = max(|l_j|, |l_j + s|)), so the cube lies in W_rho iff

    rho_i(l_i + s, d_j, d_k) <= rho_max,  rho_i(l_i, D_j, D_k) >= rho_min,  D_j^2 + D_k^2 <= 1   (i = x, y, z).

Let p_min = p(Q-) < 0, p* = p(Q*+) = rho_max - 1 > 0, s* = p* - p_min, and suppose |p_min| > p*.

* Lemma. If every [l_j, l_j + s*] holds 0 (then d = 0), the first inequality gives l_i + s* <= p*, so
  l_i <= p_min < 0 and D_j = |l_j| >= |p_min| >= p*; the second gives l_i >= rho_min - sqrt(1 - 2 p_min^2) = p_min.
  So l = (p_min, p_min, p_min): the only such cube is C* = [p_min, p*]^3, and it lies in W_rho (with equality at
  Q- and at (p*, 0, 0)).
* Every other corner l in [-1, 1]^3 (a cube in the cylinders has its coordinates in [-1, 1]) violates one of
  the inequalities for s = s*: shown on boxes of (mu, l) by ball arithmetic.

A cube of edge s >= s* inside W_rho holds cubes of edge s* inside W_rho at every corner position it allows;
each must be C*, so s = s* and the cube is C*: the largest cube is C*, with vertices Q- and Q*+ (on the
Q-axis, p_min < p* < p(Q+)). The inequalities are invariant under permutations of the axes (claim
certificate-symmetry), so the boxes cover l_x <= l_y <= l_z.

Tests: lemma (the box lies where every interval holds 0, and |p_min| > p* > 0 > p_min, 2 p_min^2 < 1,
p* < p(Q+) on its mu interval), above-i, below-i (some joint i certainly beyond rho_max or below rho_min;
w_i^2 = 1 - p_j^2 - p_k^2 is clipped at 0, below which the cube leaves the cylinder of leg i), outside-i (the
cube certainly leaves the cylinder of leg i).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from fractions import Fraction
from types import ModuleType
from typing import Any

from ..validate import callback, integer
from .balls import ball, exact_ball, load_flint, precision
from .boxes import Box
from .definite import PREC
from .leaves import CertificateError, Search, box_from_json, branch_and_bound, describe, uncovered
from .matrices import generated as enclosures
from .taylor import Taylor, variables
from .transmission import DOMAIN, FAILURES, HALF, _range

MAX_DEPTH = 90  # the corners' box is [-1, 1]^3 and the cubes shrink like 1 - mu
MAX_DEPTH_LIMIT = 300
MU_WEIGHT = 2  # a mu width counts twice its share of the distance to 0 or 1 when the split is chosen (fewest leaves)
STATEMENT = (
    "among the cubes with faces parallel to the coordinate planes inside W_rho(Q+, Q-), the largest is [p(Q-), rho(Q+) - 1]^3, "
    "with vertices Q- and Q*+ (p(Q*+) = rho(Q+) - 1, between Q- and Q+), and it is the only one of its size"
)
AXES = "xyz"
TESTS = {
    "lemma": "every interval [l_j, l_j + s*] holds 0, and |p_min| > p* > 0 > p_min, 2 p_min^2 < 1, p* < p(Q+): only C* fits",
    **{f"above-{a}": f"rho_{a} > rho_max at a point of the cube, or the cube lies outside the cylinder of leg {a}" for a in AXES},
    **{f"below-{a}": f"rho_{a} < rho_min at a point of the cube, or the cube leaves the cylinder of leg {a}" for a in AXES},
    **{f"outside-{a}": f"the cube leaves the cylinder of leg {a}: p_j^2 + p_k^2 > 1 at its farthest point" for a in AXES},
}
SYMMETRY = "permutations of the axes (claim certificate-symmetry): the leaves cover l_x <= l_y <= l_z"
CORNERS = (Fraction(-1), Fraction(1))


def _generated() -> ModuleType:
    load_flint()
    return importlib.import_module("orthoglide_sym.generated.propositions")


def branch(mu: tuple[Fraction, Fraction]) -> str | None:
    """The cube of Proposition 1 whose vertices define W_rho: prop1_lower (mu <= 1/2) or prop1_upper (mu >= 1/2)."""
    lo, hi = mu
    return "prop1_lower" if hi <= HALF else "prop1_upper" if lo >= HALF else None


def _limits(name: str, mu: Any) -> tuple[Any, Any, Any, Any, Any]:
    """(rho_min, rho_max, p_min, p*, p(Q+)) at mu (a ball, or a Taylor model in mu): W_rho's limits as the joint values
    rho_x(p(Q-), 1 - 2 p(Q-)^2) of Q- and 1 + p(Q*+) of (p(Q*+), 0, 0) (claim certificate-largest-cube)."""
    p_min, p_plus = getattr(enclosures(), f"{name}_cube")(mu)
    p_star = enclosures().corollary_q_cube(mu)[1]
    rho_min = _generated().joint_value(p_min, enclosures().axial_squares_from_point(p_min, p_min, p_min)[0])
    return rho_min, 1 + p_star, p_min, p_star, p_plus


def _distance(lo: Any, s: Any) -> Any:
    """The distance from 0 to [l, l + s] over the ball l."""
    return load_flint().arb(0).max(lo.max(-(lo + s)))


def _farthest(lo: Any, s: Any) -> Any:
    return abs(lo).max(abs(lo + s))


def _infeasible(name: str, box: Box) -> str | None:
    """The name of a constraint the cube [l, l + s*]^3 violates for every (mu, l) of the box, or None."""
    gen, axial = _generated(), enclosures().axial_squares_from_point
    rho_min, rho_max, p_min, p_star, _ = _limits(name, ball(*box.bounds[0]))
    s = p_star - p_min
    corner = [ball(lo, hi) for lo, hi in box.bounds[1:]]
    near = axial(*(_distance(c, s) for c in corner))  # w_i^2 = 1 - p_j^2 - p_k^2, largest over the cube
    far = axial(*(_farthest(c, s) for c in corner))  # and smallest
    zero = load_flint().arb(0)
    for i in range(3):
        if far[i] < 0:
            return f"outside-{AXES[i]}"
        # rho_i increases with w_i^2: its value at the end of the range of w_i^2 bounds it (w_i^2 clipped at 0,
        # below which the cube leaves the cylinder of leg i, outside W_rho either way)
        if gen.joint_value(corner[i] + s, near[i].lower().max(zero)) > rho_max:
            return f"above-{AXES[i]}"
        if gen.joint_value(corner[i], far[i].upper().max(zero)) < rho_min:
            return f"below-{AXES[i]}"
    return None


def _range_of(x: Any) -> Any:
    return x.enclosure() if isinstance(x, Taylor) else x


def _lemma(name: str, box: Box) -> bool:
    """The box lies where every interval holds 0, and the lemma's conditions hold on its mu interval (Taylor models in mu)."""
    (mu,) = variables(box.centre()[:1], box.half_widths()[:1])
    _, _, p_min, p_star, p_plus = _limits(name, mu)
    s = _range_of(p_star - p_min)
    inside = all(exact_ball(hi) <= 0 for _, hi in box.bounds[1:]) and all(exact_ball(lo) + s >= 0 for lo, _ in box.bounds[1:])
    conditions = (-p_min, p_star, -p_min - p_star, enclosures().axial_squares_from_point(p_min, p_min, p_min)[0], p_plus - p_star)
    return inside and all(_range_of(c) > 0 for c in conditions)


def run_test(name: str, box: Box, test: str) -> bool:
    try:
        if test == "lemma":
            return _lemma(name, box)
        return _infeasible(name, box) == test
    except FAILURES:
        return False


def _close(box: Box) -> tuple[str | None, list[float]]:
    name = branch(box.bounds[0])
    if name is None:
        raise AssertionError("a cell across mu = 1/2")
    if run_test(name, box, "lemma"):
        return "lemma", []
    try:
        test = _infeasible(name, box)
    except FAILURES:
        test = None
    if test is not None:
        return test, []
    lo, hi = box.bounds[0]
    scale = min(lo, 1 - hi)  # mu moves the cube by about its own distance to 0 or 1
    return None, [MU_WEIGHT * float((hi - lo) / scale)] + [float(b - a) / float(1 - hi) for a, b in box.bounds[1:]]


def _sorted(box: Box) -> bool:
    """Does the box meet the interior of l_x <= l_y <= l_z?"""
    (x0, x1), (y0, y1), (z0, z1) = box.bounds[1:]
    return x0 < y1 and y0 < z1 and x0 < z1


def cells(mu_range: tuple[Fraction, Fraction]) -> list[tuple[Fraction, Fraction]]:
    """The mu range cut at 1/2, where W_rho's lower limit changes formula."""
    lo, hi = mu_range
    ordered = sorted({lo, hi} | ({HALF} if lo < HALF < hi else set()))
    return list(zip(ordered, ordered[1:]))


def certify_largest_cube(
    mu_range: tuple[Fraction, Fraction] = DOMAIN,
    *,
    max_depth: int = MAX_DEPTH,
    progress: Callable[[float, float, str], None] | None = None,
) -> Search:
    """Branch and bound over (mu, l): Proposition 2 for mu in mu_range."""
    lo, hi = _range(mu_range)
    max_depth = integer("max_depth", max_depth, 0, MAX_DEPTH_LIMIT)
    progress = callback("progress", progress)
    with precision(PREC):
        roots = [Box(((a, b), CORNERS, CORNERS, CORNERS)) for a, b in cells((lo, hi))]
        return branch_and_bound(roots, _close, _sorted, max_depth, lambda box: None, progress)


def record(mu_range: tuple[Fraction, Fraction], max_depth: int, search: Search) -> dict[str, Any]:
    return {
        "statement": STATEMENT,
        "mu_range": [str(v) for v in mu_range],
        "box": "mu, then the corner l of the cube [l, l + s*]^3, s* = rho(Q+) - 1 - p(Q-), l in [-1, 1]^3",
        "symmetry": SYMMETRY,
        "tests": TESTS,
        "max_depth": max_depth,
        "boxes_processed": search.processed,
        "depth": search.deepest,
        "certified": len(search.leaves),
        "by_test": search.tally(),
        "undecided": [b.as_strings() for b in search.undecided],
        "refuted": search.refuted,
        "holds": not search.undecided and not search.refuted,
        "leaves": [b.as_strings() for b, _ in search.leaves],
        "closed_by": [t for _, t in search.leaves],
    }


def check(section: dict[str, Any]) -> str | None:
    """Re-verify a recorded certificate of Proposition 2 without searching (see transmission.check); the lemma leaves'
    mu intervals must cover the domain too (C* inside W_rho for every mu)."""
    try:
        lo, hi = (Fraction(v) for v in section["mu_range"])
        leaves, tests = section["leaves"], section["closed_by"]
    except (KeyError, TypeError, ValueError) as exc:
        raise CertificateError(f"prop2: missing or malformed mu_range, leaves or closed_by ({exc})") from None
    if not isinstance(leaves, list) or not isinstance(tests, list) or len(leaves) != len(tests):
        raise CertificateError("prop2: leaves and closed_by must be lists of the same length")
    with precision(PREC):
        boxes, lemma_mu = [], []
        for i, (data, test) in enumerate(zip(leaves, tests)):
            box = box_from_json(data, 4, f"prop2 leaf {i}")
            if test not in TESTS:
                raise CertificateError(f"prop2 leaf {i}: unknown test {test!r} (expected one of {', '.join(TESTS)})")
            name = branch(box.bounds[0])
            if name is None:
                return f"prop2 leaf {i} {describe(box)}: its mu interval crosses 1/2"
            if not run_test(name, box, test):
                return f"prop2 leaf {i} {describe(box)}: test {test} fails"
            boxes.append(box)
            if test == "lemma":
                lemma_mu.append(Box(box.bounds[:1]))
        missing = uncovered(boxes, Box(((lo, hi), CORNERS, CORNERS, CORNERS)), _sorted)
        if missing is not None:
            return f"prop2: no leaf covers {describe(missing)}"
        gap = uncovered(lemma_mu, Box(((lo, hi),)), lambda b: True)
        return None if gap is None else f"prop2: the lemma (C* inside W_rho) is not shown for mu in {describe(gap)}"

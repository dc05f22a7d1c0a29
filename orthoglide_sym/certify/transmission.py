"""Proposition 1 and the Corollary: the transmission factors stay in [mu, 1/mu] over a cube, by branch and bound.

The cube is [p_min, p_max]^3 = eps [a, b]^3, eps = 1 - mu: for Proposition 1 the vertices Q-, Q+ of the Q-axis
technique (16); for the Corollary Q- at the lower joint limit of (36b) and Q*+ with p(Q*+) = rho(Q+) - 1.
A point is pi = a + t (b - a), t in [0, 1]^3, and the bounds hold there iff the two generated matrices
`lower_matrix` (K - mu^2 W^2, the factors <= 1/mu) and `upper_matrix` (W^2 - mu^2 K, the factors
>= mu) are positive semidefinite (claim certificate-congruence; both divided by eps, claim
certificate-scaling). Boxes of (mu, t) are closed, for each matrix, by one of these tests:

* corner: the second-order Taylor-model bound of `definite.taylor_definite`: A(c + d) = A(c) + sum G_k d_k + E(d);
  lambda_min of the affine part is concave in d, so its minimum is at one of the 16 corners of the box, and
  A(c) + sum G_k d_k - ||E||_F I > 0 at every corner (Sylvester's criterion on the ball matrix) proves A > 0.
* schur1, schur2: the same on the Schur complement S = K - C^T N^-1 C in the symmetric basis
  (1,1,1)/sqrt3, (1,-1,0)/sqrt2, (1,1,-2)/sqrt6 (congruence: A >= 0 iff N > 0 and S >= 0), K the diagonal
  direction (schur1) or the plane across it (schur2). Near the vertices one eigenvalue (Q+; Q- for mu > 1/2)
  or two (Q- for mu < 1/2) are small, and S, free of the large block N, has a tight model.
* vertex1, vertex2: for a box that holds a vertex v (t = 0: Q-, t = 1: Q+ or Q*+), where the bound is attained
  and no strict test can succeed: S(mu, t) = S(mu, v) + sum_i (t_i - v_i) G_i with G_i in the range of
  dS/dt_i over the box (Taylor models of the derivatives); S(mu, v) >= 0 is the proposition's hypothesis
  (the bounds hold at the vertices: for Proposition 1 by construction, claim eq16-range), and G_i >= 0
  (Q-) or <= 0 (Q+) for every i proves S >= 0 on the box.

The cube, M and the bounds are invariant under permutations of the axes (claim certificate-symmetry), so
the boxes cover t_x <= t_y <= t_z. The mu range is cut at dyadic points (geometric towards 0 and 1), at
mu = 1/2 where chi2 changes branch (Proposition 1), and around mu* (Corollary): there the lower joint limit
max(Q- bound, R- bound) of (36b) is taken as the Q- or R- bound where their difference has a certified
sign, and as the hull of both on the thin cell that encloses mu*.
"""

from __future__ import annotations

import importlib
import math
from collections.abc import Callable, Sequence
from fractions import Fraction
from types import ModuleType
from typing import Any

import numpy as np

from ..errors import InputError
from ..validate import callback, exact, integer, one_of, show
from .balls import ball, bounds, exact_ball, load_flint, precision
from .boxes import Box
from .definite import PREC, taylor_definite
from .gradient import Gradient
from .leaves import CertificateError, Search, box_from_json, branch_and_bound, describe, uncovered
from .logic import Outcome
from .matrices import generated as enclosures
from .matrices import gram_cartesian, taylor_model
from .spectra import largest_lower, largest_upper, smallest_lower, smallest_upper
from .taylor import Taylor, variables

KINDS = ("prop1", "corollary")
SIDES = ("lower", "upper")
DOMAIN = (Fraction(1, 1000), Fraction(999999, 1000000))
"""The certified range of mu (all three propositions): the stated domain of the recorded certificates."""
MAX_DEPTH = 40  # bisections below a cell before a box is left undecided
MAX_DEPTH_LIMIT = 200
HALF = Fraction(1, 2)
STATEMENT = {
    "prop1": "the transmission factors lie in [mu, 1/mu] throughout the cube with vertices Q+, Q- of the Q-axis technique",
    "corollary": "the transmission factors lie in [mu, 1/mu] throughout the cube with vertices Q*+, Q-, p(Q*+) = rho(Q+) - 1",
}
TESTS = {
    "corner": "second-order Taylor model of the matrix; affine part minus |rest| I positive definite at the 16 corners",
    "schur1": "the same on the Schur complement of the plane block, for the diagonal direction (1,1,1)",
    "schur2": "the same on the Schur complement of the diagonal entry, for the plane across (1,1,1)",
    "vertex1": "expansion from the vertex the box holds: dS/dt of the diagonal-direction Schur complement has the sign that makes S grow",
    "vertex2": "expansion from the vertex the box holds: dS/dt of the plane Schur complement, 2x2, semidefinite with the sign that makes S grow",
}
BRANCHES = {
    "prop1": "chi2 of (16) is 1 - mu on the leaves within mu <= 1/2 and (1/mu - 1)/2 on those within mu >= 1/2; no leaf crosses 1/2",
    "corollary": (
        "rho_min = max(Q- bound, R- bound) of (36b) is, on each leaf, the Q- bound where Q- bound - R- bound is certified positive on "
        "its mu interval, the R- bound where certified negative, and the hull of both elsewhere: no assumption on where or how often "
        "the difference changes sign (check re-derives the branch of every leaf)"
    ),
}
SYMMETRY = "permutations of the axes (claim certificate-symmetry): the leaves cover t_x <= t_y <= t_z"
AXES = 3
MU_WEIGHT = 4.0  # when a model fails: a box's mu side counts this many times its width in the choice of the side to bisect
VECTOR_DENOMINATOR = 1 << 20  # the counterexample's direction x, rounded to rationals of this denominator
FAILURES = (ArithmeticError, ValueError)  # Undefined, ZeroDivisionError, a series denominator holding 0: the test fails


def _generated() -> ModuleType:
    load_flint()
    return importlib.import_module("orthoglide_sym.generated.propositions")


# --------------------------------------------------------------------------- the mu cells and branches


def _sign_on(f: Callable[[Any], Any], lo: Fraction, hi: Fraction, depth: int = 8) -> int:
    """+1 or -1 if f has that sign throughout [lo, hi] (certified), 0 if not shown: on each piece of a bisection
    (at most `depth` deep) by its range, or by a certified monotonic f and the sign at the end nearer its zero, at 256 bits."""
    with precision(256):
        try:
            return _sign_by_pieces(f, lo, hi, depth)
        except FAILURES:
            return 0


def _sign_by_pieces(f: Callable[[Any], Any], lo: Fraction, hi: Fraction, depth: int) -> int:
    flint = load_flint()
    x = ball(lo, hi)
    value = f(x)
    if value > 0:
        return 1
    if value < 0:
        return -1
    slope = f(flint.arb_series([x, 1], prec=2)).coeffs()[1]
    if slope > 0 or slope < 0:
        first, last = f(exact_ball(lo)), f(exact_ball(hi))
        rising = bool(slope > 0)
        if (first if rising else last) > 0:
            return 1
        if (last if rising else first) < 0:
            return -1
    if depth == 0:
        return 0
    mid = (lo + hi) / 2
    left = _sign_by_pieces(f, lo, mid, depth - 1)
    return left if left != 0 and _sign_by_pieces(f, mid, hi, depth - 1) == left else 0


def branch(kind: str, mu: tuple[Fraction, Fraction]) -> str | None:
    """The cube of `kind` on the mu interval (a key of derivations.enclosures.strategy_cubes, or "sliver"), or None
    where no formula holds throughout (Proposition 1 across 1/2).

    prop1: prop1_lower (chi2 = 1 - mu) or prop1_upper (chi2 = (1/mu - 1)/2). corollary: corollary_q or corollary_r where
    Q- bound - R- bound (mu_star_equation) has a certified sign, else sliver (the hull of both lower ends).
    """
    lo, hi = mu
    if kind == "prop1":
        return "prop1_lower" if hi <= HALF else "prop1_upper" if lo >= HALF else None
    sign = _sign_on(enclosures().mu_star_equation, lo, hi)
    return "corollary_q" if sign > 0 else "corollary_r" if sign < 0 else "sliver"


STAR_SCALE = 1 << 60  # the thin cell around mu*: its certified enclosure widened to multiples of 2^-60
STAR_BRACKET = (Fraction(1, 2), Fraction(9, 16))  # dyadic cuts around mu*: the long end points of its cell stay in between


def cells(kind: str, mu_range: tuple[Fraction, Fraction]) -> list[tuple[Fraction, Fraction]]:
    """The mu range cut where the cube's formula changes: at 1/2 (Proposition 1), around mu* (Corollary)."""
    lo, hi = mu_range
    cuts = {lo, hi}
    if kind == "prop1":
        cuts.add(HALF)
    else:
        from .constants import enclose_constants

        star = enclose_constants()["mu_star"]
        low, high = Fraction(star.lower), Fraction(star.upper)
        cuts |= {Fraction(math.floor(low * STAR_SCALE), STAR_SCALE), Fraction(math.ceil(high * STAR_SCALE), STAR_SCALE), *STAR_BRACKET}
    ordered = sorted(c for c in cuts if lo <= c <= hi)
    return list(zip(ordered, ordered[1:]))


# --------------------------------------------------------------------------- the matrices on a box


def _cube_ends(name: str, mu: Any, mu_interval: tuple[Fraction, Fraction]) -> tuple[Any, Any]:
    gen = _generated()
    if name == "sliver":  # the thin cell around mu*: the lower end is the hull of its two formulas, a constant ball
        x = ball(*mu_interval)
        a = gen.corollary_q_scaled_cube(x)[0].union(gen.corollary_r_scaled_cube(x)[0])
        return a, gen.corollary_q_scaled_cube(mu)[1]
    ends: tuple[Any, Any] = getattr(gen, f"{name}_scaled_cube")(mu)
    return ends


def _matrix(name: str, side: str, box: Box, inputs: Sequence[Any]) -> list[Any]:
    """The entries (row by row) of the side's matrix for the inputs (mu, tx, ty, tz): balls, Taylor models or gradients."""
    a, b = _cube_ends(name, inputs[0], box.bounds[0])
    rows = getattr(_generated(), f"{side}_matrix")(inputs[0], a, b, *inputs[1:])
    return [e for row in rows for e in row]


def _rows(entries: Sequence[Any]) -> tuple[tuple[Any, ...], ...]:
    k = math.isqrt(len(entries))
    return tuple(tuple(entries[i * k : (i + 1) * k]) for i in range(k))


def _basis() -> list[list[Any]]:
    """Rows: the symmetric orthonormal basis (1,1,1)/sqrt3, (1,-1,0)/sqrt2, (1,1,-2)/sqrt6, as balls."""
    flint = load_flint()
    r3, r2, r6 = 1 / flint.arb(3).sqrt(), 1 / flint.arb(2).sqrt(), 1 / flint.arb(6).sqrt()
    return [[r3, r3, r3], [r2, -r2, flint.arb(0)], [r6, r6, -2 * r6]]


def _congruent(entries: Sequence[Any]) -> list[list[Any]]:
    """V A V^T for the symmetric basis V."""
    v = _basis()
    a = [entries[0:3], entries[3:6], entries[6:9]]
    av = [[a[k][0] * v[j][0] + a[k][1] * v[j][1] + a[k][2] * v[j][2] for j in range(3)] for k in range(3)]
    return [[v[i][0] * av[0][j] + v[i][1] * av[1][j] + v[i][2] * av[2][j] for j in range(3)] for i in range(3)]


def _schur(entries: Sequence[Any], k: int) -> tuple[list[Any], list[Any]]:
    """(S row by row, quantities whose positivity makes N > 0) for the critical block of dimension k (1: the
    diagonal direction, 2: the plane across it) in the symmetric basis: A >= 0 iff N > 0 and S >= 0."""
    b = _congruent(entries)
    if k == 1:
        n11, n12, n22 = b[1][1], b[1][2], b[2][2]
        det = n11 * n22 - n12 * n12
        c1, c2 = b[0][1], b[0][2]
        return [b[0][0] - (c1 * c1 * n22 - 2 * c1 * c2 * n12 + c2 * c2 * n11) / det], [n11, det]
    n = b[0][0]
    return [b[i][j] - b[0][i] * b[0][j] / n for i in (1, 2) for j in (1, 2)], [n]


# --------------------------------------------------------------------------- the tests


def _enclosure(x: Any) -> Any:
    """A ball containing x over the box: x itself (a ball), its Taylor model's range, or a constant."""
    if isinstance(x, Taylor):
        return x.enclosure()
    return x if isinstance(x, load_flint().arb) else load_flint().arb(x)


def _semidefinite(g: Sequence[Any]) -> bool:
    """Every matrix of the 1x1 or 2x2 symmetric ball matrix g (row by row) positive semidefinite."""
    if len(g) == 1:
        return bool(g[0] >= 0)
    a, b, d = g[0], g[1], g[3]
    lo_a, lo_d, hi_b = a.lower(), d.lower(), abs(b).upper()
    if lo_a >= 0 and lo_d >= 0 and lo_a * lo_d - hi_b * hi_b >= 0:
        return True
    flint = load_flint()
    ma, mb, md = (flint.arb(x.mid()) for x in (a, b, d))
    smallest = (ma + md - ((ma - md) ** 2 + 4 * mb * mb).sqrt()) / 2  # of the midpoint matrix
    spread = (flint.arb(a.rad()) ** 2 + flint.arb(d.rad()) ** 2 + 2 * flint.arb(b.rad()) ** 2).sqrt()  # Frobenius norm of the radii
    return bool(smallest - spread >= 0)


def vertex_of(box: Box) -> int | None:
    """0 if the box holds t = (0, 0, 0) (Q-), 1 if t = (1, 1, 1) (Q+, or Q*+), else None."""
    t = box.bounds[1:]
    if all(lo == 0 for lo, _ in t):
        return 0
    if all(hi == 1 for _, hi in t):
        return 1
    return None


def _vertex(name: str, side: str, box: Box, k: int) -> bool:
    """The expansion from the vertex the box holds, for the critical block of dimension k."""
    v = vertex_of(box)
    if v is None:
        return False
    x = variables(box.centre(), box.half_widths())
    inputs = [Gradient.seed(x[0], None, 3)] + [Gradient.seed(x[i], i - 1, 3) for i in (1, 2, 3)]
    s, positive = _schur(_matrix(name, side, box, inputs), k)
    if not all(_enclosure(n.value) > 0 for n in positive):
        return False
    sign = 1 if v == 0 else -1
    return all(_semidefinite([sign * _enclosure(e.partials[i]) for e in s]) for i in range(3))


def _schur_corner(name: str, side: str, box: Box, k: int) -> Outcome:
    """The corner test on the Schur complement, N > 0 shown by ball arithmetic over the box."""
    _, positive = _schur(_matrix(name, side, box, box.balls()), k)
    if not all(n > 0 for n in positive):
        return Outcome.UNDECIDED
    return taylor_definite(lambda x: _rows(_schur(_matrix(name, side, box, x), k)[0]), box, 0)


def run_test(name: str, side: str, box: Box, test: str) -> bool:
    """Does the named test prove the side's matrix positive semidefinite on the box? (Errors of the arithmetic,
    a model leaving the domain of sqrt or 1/x, count as failure.)"""
    try:
        if test.startswith("vertex"):
            return _vertex(name, side, box, int(test[-1]))
        if test == "corner":
            return taylor_definite(lambda x: _rows(_matrix(name, side, box, x)), box, 0) is Outcome.PROVED
        return _schur_corner(name, side, box, int(test[-1])) is Outcome.PROVED
    except FAILURES:
        return False


def _critical_block(name: str, side: str, box: Box, at_vertex: int | None) -> int:
    """1 if the diagonal direction carries the smallest eigenvalue at the box centre (or at its vertex), else 2."""
    centre = list(box.centre())
    if at_vertex is not None:
        centre[1:] = [Fraction(at_vertex)] * AXES
    b = _congruent(_matrix(name, side, box, [exact_ball(c) for c in centre]))
    return 1 if float(b[0][0].mid()) < float((b[1][1] + b[2][2]).mid()) / 2 else 2


def _weights(name: str, side: str, box: Box) -> list[float]:
    """How much each variable spoils the corner test: the linear terms of the model times the half-widths."""
    try:
        with precision(PREC):
            model = taylor_model(lambda x: _rows(_matrix(name, side, box, x)), box)
    except FAILURES:
        return [MU_WEIGHT * float(box.width(0))] + [float(box.width(k)) for k in (1, 2, 3)]
    h = box.half_widths()
    out = [0.0] * box.dimension
    for k, slope in model.slopes.items():
        out[k] = float(h[k]) * max(float(abs(e).upper()) for row in slope for e in row)
    top = max(out) or 1.0
    return [w / top for w in out]


def _close_side(name: str, side: str, box: Box) -> tuple[str | None, list[float]]:
    """The first test that closes the side on the box, or None and the weights of the variables for the split."""
    if run_test(name, side, box, "corner"):
        return "corner", []
    v = vertex_of(box)
    try:
        k = _critical_block(name, side, box, v)
    except FAILURES:
        return None, _weights(name, side, box)
    test = f"vertex{k}" if v is not None else f"schur{k}"
    if run_test(name, side, box, test):
        return test, []
    return None, _weights(name, side, box)


def _fundamental(box: Box) -> bool:
    """Does the box meet the interior of t_x <= t_y <= t_z?"""
    (x0, x1), (y0, y1), (z0, z1) = box.bounds[1:]
    return x0 < y1 and y0 < z1 and x0 < z1


def _factor(side: str, gram: list[list[Any]]) -> tuple[Fraction, Fraction]:
    """An enclosure of the transmission factor that breaks the side's bound: the largest, lambda_min(M)^(-1/2) (lower side),
    or the smallest, lambda_max(M)^(-1/2) (upper side)."""
    low, high = (smallest_lower(gram), smallest_upper(gram)) if side == "lower" else (largest_lower(gram), largest_upper(gram))
    factor = _generated().transmission_factor  # decreasing in the eigenvalue
    return bounds(factor(high.upper()))[0], bounds(factor(low.lower()))[1]


def _refute(kind: str, box: Box) -> dict[str, Any] | None:
    """A counterexample at the box centre (mu, t), exact: a vector x with x^T A x < 0 certified for one side's matrix A,
    and an enclosure of the transmission factor that leaves [mu, 1/mu] there; or None."""
    flint = load_flint()
    name = branch(kind, box.bounds[0])
    if name is None:
        return None
    centre = box.centre()
    point = [exact_ball(c) for c in centre]
    for side in SIDES:
        try:
            entries = _matrix(name, side, Box(((centre[0], centre[0]),) + box.bounds[1:]), point)
        except FAILURES:
            continue
        rows = _rows(entries)
        values, vectors = np.linalg.eigh(np.array([[float(e.mid()) for e in row] for row in rows]))
        if values[0] >= 0:
            continue
        x = [Fraction(float(c)).limit_denominator(VECTOR_DENOMINATOR) for c in vectors[:, 0]]
        xa = [exact_ball(c) for c in x]
        quadratic = sum((xa[i] * rows[i][j] * xa[j] for i in range(AXES) for j in range(AXES)), flint.arb(0))
        if not quadratic < 0:
            continue
        a, b = _cube_ends(name, point[0], (centre[0], centre[0]))
        p = [(1 - point[0]) * (a + t * (b - a)) for t in point[1:]]
        lo, hi = _factor(side, [list(row) for row in gram_cartesian(p)])
        return {
            "point": [str(c) for c in centre],
            "side": side,
            "factor": [str(lo), str(hi)],
            "bound": str(1 / centre[0] if side == "lower" else centre[0]),
            "vector": [str(c) for c in x],
        }
    return None


# --------------------------------------------------------------------------- search and check


def _close(kind: str, box: Box) -> tuple[str | None, list[float]]:
    name = branch(kind, box.bounds[0])
    if name is None:
        raise AssertionError("a cell across mu = 1/2")
    names, weights = [], [0.0] * box.dimension
    for side in SIDES:
        test, w = _close_side(name, side, box)
        if test is None:
            weights = [x + y for x, y in zip(weights, w)]
        names.append(test)
    if None in names:
        return None, weights
    return "/".join(n for n in names if n is not None), weights


def _range(mu_range: Any) -> tuple[Fraction, Fraction]:
    if not isinstance(mu_range, (tuple, list)) or len(mu_range) != 2:
        raise InputError(f"mu_range must be a pair (mu_min, mu_max), got {show(mu_range)}")
    lo, hi = exact("mu_range[0]", mu_range[0]), exact("mu_range[1]", mu_range[1])
    if not 0 < lo < hi < 1:
        raise InputError(f"mu_range must satisfy 0 < mu_min < mu_max < 1, got [{show(lo)}, {show(hi)}]")
    return lo, hi


UNIT = (Fraction(0), Fraction(1))


def certify_transmission(
    kind: str,
    mu_range: tuple[Fraction, Fraction] = DOMAIN,
    *,
    max_depth: int = MAX_DEPTH,
    progress: Callable[[float, float, str], None] | None = None,
) -> Search:
    """Branch and bound: Proposition 1 (kind 'prop1') or the Corollary ('corollary') for mu in mu_range."""
    one_of("kind", kind, KINDS)
    lo, hi = _range(mu_range)
    max_depth = integer("max_depth", max_depth, 0, MAX_DEPTH_LIMIT)
    progress = callback("progress", progress)
    with precision(PREC):
        roots = [Box(((a, b), UNIT, UNIT, UNIT)) for a, b in cells(kind, (lo, hi))]
        return branch_and_bound(roots, lambda box: _close(kind, box), _fundamental, max_depth, lambda box: _refute(kind, box), progress)


def record(kind: str, mu_range: tuple[Fraction, Fraction], max_depth: int, search: Search) -> dict[str, Any]:
    """The deterministic certificate (no timings): statement, domain, tests, counts and the leaves."""
    return {
        "statement": STATEMENT[kind],
        "mu_range": [str(v) for v in mu_range],
        "box": "mu, then t in [0, 1]^3: the point (1 - mu)(a + t (b - a)) of the cube (1 - mu)[a, b]^3",
        "symmetry": SYMMETRY,
        "branches": BRANCHES[kind],
        "tests": {"lower/upper": "the test that proved K - mu^2 W^2 >= 0 (factors <= 1/mu) / W^2 - mu^2 K >= 0 (factors >= mu)", **TESTS},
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


def check_leaf(kind: str, box: Box, tests: str) -> str | None:
    """None if the named tests prove the leaf, else what fails."""
    name = branch(kind, box.bounds[0])
    if name is None:
        return "its mu interval crosses 1/2, where the cube's formula changes"
    if any(lo < 0 or hi > 1 for lo, hi in box.bounds[1:]):
        return "its t box leaves [0, 1]^3"
    parts = tests.split("/")
    if len(parts) != 2 or any(p not in TESTS for p in parts):
        raise CertificateError(f"unknown tests {tests!r} (expected lower/upper, each one of {', '.join(TESTS)})")
    for side, test in zip(SIDES, parts):
        if not run_test(name, side, box, test):
            return f"test {test} fails for the {side} matrix"
    return None


def check(kind: str, section: dict[str, Any]) -> str | None:
    """Re-verify a recorded certificate without searching: None if every leaf holds and they cover the stated domain
    (t_x <= t_y <= t_z), else a one-line description of the first failing or missing leaf."""
    try:
        lo, hi = (Fraction(v) for v in section["mu_range"])
        leaves, tests = section["leaves"], section["closed_by"]
    except (KeyError, TypeError, ValueError) as exc:
        raise CertificateError(f"{kind}: missing or malformed mu_range, leaves or closed_by ({exc})") from None
    if not isinstance(leaves, list) or not isinstance(tests, list) or len(leaves) != len(tests):
        raise CertificateError(f"{kind}: leaves and closed_by must be lists of the same length")
    with precision(PREC):
        boxes = []
        for i, (data, test) in enumerate(zip(leaves, tests)):
            box = box_from_json(data, 4, f"{kind} leaf {i}")
            if not isinstance(test, str):
                raise CertificateError(f"{kind} leaf {i}: closed_by must be a string, got {test!r}")
            failure = check_leaf(kind, box, test)
            if failure is not None:
                return f"{kind} leaf {i} {describe(box)}: {failure}"
            boxes.append(box)
        missing = uncovered(boxes, Box(((lo, hi), UNIT, UNIT, UNIT)), _fundamental)
        return None if missing is None else f"{kind}: no leaf covers {describe(missing)}"

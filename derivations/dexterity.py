"""Section 4: dexterity along the Q-axis, eqs. (8)-(16), and the joint limits it gives.

Names: w the manipulability and Delta its lower bound (8)-(10); cond the condition number
and delta its upper bound (11)-(13); lambda(p, e) = |J^-1 e|^-1 the velocity transmission
factor and lambda_min, lambda_max its bounds (14)-(16). On the Q-axis everything is a
function of chi (Section 3.2); the admissible chi form an interval [chi1, chi2] with
chi1 < 0 < chi2, whose ends are the paper's Q+ (chi1: rho_max, p_max) and Q- (chi2:
rho_min, p_min). Everything starts from the derived inverse Jacobian (5) of `jacobian`.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from functools import cache

import mpmath
import sympy as sp
from sympy.calculus.util import function_range

from . import jacobian, kinematics, printed
from .claims import Claim, check_equal, compare, text, verdict_from
from .codegen import Function, Module
from .model import RHO, L, P, bar, chi, constraint_equations, px, py, pz, rx, ry, rz
from .typeset import Prose

SECTION_W, SECTION_COND, SECTION_LAMBDA = "4.1", "4.2", "4.3"
Delta, delta, lam, phi = printed.Delta, printed.delta, printed.lam, printed.phi
lam_min, lam_max = printed.lam_min, printed.lam_max
theta = sp.Symbol("theta", real=True)
INTERVAL = sp.Interval.open(sp.Rational(-1, 2), 1)  # singularity-free Q-axis, eq7-interval
HALVES = (sp.Interval.open(sp.Rational(-1, 2), 0), sp.Interval.open(0, 1))  # the Q-axis on either side of O
CHI_DOMAIN = {chi: (sp.Rational(-1, 2), 1)}
QAXIS = "the Q-axis p = (p, p, p), chi in (-1/2, 1)"
LATTICE_STEPS = 6  # the sampled check of (14) uses the points (i, j, k) L/6 of W0
ZERO = {px: 0, py: 0, pz: 0}


# Q-axis forms, from the general inverse Jacobian (5)




@cache
def qaxis_manipulability() -> sp.Expr:
    """eq. (8): w = sqrt(det(J^-1 J^-T)) on the Q-axis."""
    M = jacobian.qaxis_inverse_jacobian_in_chi()
    return sp.simplify(sp.sqrt(sp.factor((M * M.T).det())))


@cache
def qaxis_eigen() -> tuple[tuple[sp.Expr, int, tuple[sp.Matrix, ...]], ...]:
    """Eigenvalues of the Q-axis J^-1 with multiplicity and eigenvectors, simple one first (Section 4.2)."""
    found = [(sp.factor(v), k, tuple(vs)) for v, k, vs in jacobian.qaxis_inverse_jacobian_in_chi().eigenvects()]
    return tuple(sorted(found, key=lambda e: e[1]))


@cache
def qaxis_transmission_factors() -> tuple[sp.Expr, sp.Expr]:
    """Section 4.3: lambda = |J^-1 e|^-1 along the Q-axis eigenvector and across it, 1/eigenvalue."""
    (axial, _, _), (transverse, _, _) = qaxis_eigen()
    return 1 / axial, 1 / transverse


@cache
def qaxis_condition_number() -> sp.Piecewise:
    """eq. (13): cond(J^-1) = largest/smallest eigenvalue of the symmetric Q-axis J^-1 (eq12)."""
    (axial, _, _), (transverse, _, _) = qaxis_eigen()
    axial_larger = sp.solve_univariate_inequality(axial >= transverse, chi)
    return sp.Piecewise((sp.factor(axial / transverse), axial_larger), (sp.factor(transverse / axial), True))


# eq. (10): the manipulability bound


@cache
def manipulability_cubic() -> sp.Expr:
    """eq. (10): w(chi) = Delta as a polynomial; w = det J^-1 on the interval, where 1 + 2chi > 0."""
    return sp.expand(jacobian.qaxis_inverse_jacobian_in_chi().det() - Delta)


@cache
def chebyshev_identity() -> sp.Expr:
    """The cubic at chi = 1/2 + cos(theta), minus (cos(3 theta) + 1 - 2 Delta)/2: identically 0."""
    at = manipulability_cubic().subs(chi, sp.Rational(1, 2) + sp.cos(theta))
    return sp.simplify(sp.expand_trig(at - (sp.cos(3 * theta) + 1 - 2 * Delta) / 2))


@cache
def manipulability_roots() -> tuple[tuple[sp.Expr, sp.Interval], ...]:
    """The three roots of (10) in phi = acos(1 - 2 Delta), each with its range over Delta in (0, 1).

    By `chebyshev_identity` a root is chi = 1/2 + cos(theta) with cos(3 theta) = 2 Delta - 1 =
    cos(pi - phi), i.e. theta_k = (pi - phi)/3 + 2 pi k/3. Sorted by position on the chi axis.
    """
    roots = [sp.simplify(sp.Rational(1, 2) + sp.cos(_theta(k))) for k in range(3)]
    ranged = [(r, function_range(r, phi, sp.Interval.open(0, sp.pi))) for r in roots]
    return tuple(sorted(ranged, key=lambda e: e[1].inf))


def _theta(k: int) -> sp.Expr:
    """The k-th solution theta of cos(3 theta) = cos(pi - phi) with cos(theta) distinct, k = 0, 1, 2."""
    return (sp.pi - phi) / 3 + 2 * sp.pi * k / 3


def _in_delta(expr: sp.Expr) -> sp.Expr:
    return expr.subs(phi, sp.acos(1 - 2 * Delta))


@cache
def manipulability_chi_range() -> tuple[sp.Expr, sp.Expr]:
    """(chi1, chi2): the roots of (10) in (-1/2, 0) and (0, 1), the two closest to zero."""
    (first, _), (second, _), _ = manipulability_roots()
    return _in_delta(first), _in_delta(second)


# eq. (13): the condition-number bound


@cache
def condition_chi_range() -> tuple[sp.Expr, sp.Expr]:
    """(chi1, chi2): each branch of (13) solved for cond = delta (one root per branch)."""
    (larger, _), (smaller, _) = qaxis_condition_number().args
    negative, = sp.solve(sp.Eq(smaller, delta), chi)
    positive, = sp.solve(sp.Eq(larger, delta), chi)
    return sp.factor(negative), sp.factor(positive)


# eq. (16): the transmission-factor bounds


@cache
def transmission_chi_ends() -> tuple[tuple[sp.Expr, sp.Expr, sp.Expr], ...]:
    """(factor, lower end, upper end) for each Q-axis factor: lambda_min <= factor <= lambda_max on [lower, upper].

    Each factor is monotone on the interval (see `_direction`): an increasing one meets
    lambda_min at its lower end, a decreasing one lambda_max.
    """
    ends = []
    for factor in qaxis_transmission_factors():
        at_min, = sp.solve(sp.Eq(factor, lam_min), chi)
        at_max, = sp.solve(sp.Eq(factor, lam_max), chi)
        increasing = _direction(factor) > 0
        ends.append((factor, at_min if increasing else at_max, at_max if increasing else at_min))
    return tuple(ends)


@cache
def transmission_chi_range() -> tuple[sp.Expr, sp.Expr]:
    """eq. (16) as derived: (chi1, chi2), chi1 the largest lower end of `transmission_chi_ends`, chi2 the smallest upper end."""
    ends = transmission_chi_ends()
    return sp.Max(*(lower for _, lower, _ in ends)), sp.Min(*(upper for _, _, upper in ends))


@cache
def _direction(expr: sp.Expr, interval: sp.Interval = INTERVAL) -> int:
    """+1 if expr increases on the whole interval, -1 if it decreases there, else 0."""
    slope = sp.factor(sp.diff(expr, chi))
    if interval.is_subset(sp.solve_univariate_inequality(slope > 0, chi, relational=False)):
        return 1
    return -1 if interval.is_subset(sp.solve_univariate_inequality(slope < 0, chi, relational=False)) else 0


# Whole-workspace quantities: det J^-1 on the branch s = +1, and a lattice of W0


@cache
def _rho_of_p() -> dict[sp.Symbol, sp.Expr]:
    ik = kinematics.inverse_kinematics().subs(dict.fromkeys(kinematics.S, 1))
    return dict(zip(RHO, ik))


@cache
def det_of_p() -> sp.Expr:
    """det J^-1 (6) as a function of p on the branch s = (+1, +1, +1) of (3)."""
    return jacobian.inverse_jacobian_det().subs(_rho_of_p())


def _at(expr: sp.Expr, point: tuple[sp.Expr, sp.Expr, sp.Expr]) -> sp.Expr:
    return sp.nsimplify(sp.simplify(expr.subs(_rho_of_p()).subs(dict(zip(P, point))).subs(L, 1)))


@cache
def _numerator() -> sp.Expr:
    """Numerator of (6) on the branch s = +1: negative exactly in the assembly mode m = -1 (eq6-singularities)."""
    return sp.fraction(sp.factor(jacobian.inverse_jacobian_det()))[0].subs(_rho_of_p())


def _in_w0(point: tuple[sp.Expr, sp.Expr, sp.Expr]) -> bool:
    """|p| < L and assembly mode m = -1, for L = 1."""
    return bool(sum(c**2 for c in point) < 1 and _at(_numerator(), point) < 0)


@cache
def lattice() -> tuple[tuple[tuple[sp.Rational, ...], tuple[mpmath.mpf, ...]], ...]:
    """(p, singular values of J^-1 descending, the square roots of the eigenvalues of J^-1 J^-T) at
    the points (i, j, k)/n of W0 other than p0, L = 1.

    J^-1 (5) is homogeneous of degree 0 in (p, rho, L), so L = 1 covers every L. Double
    precision (a sampled check with wide margins, see eq14).
    """
    n, unit = LATTICE_STEPS, {L: 1}
    evaluate = sp.lambdify(P, [_numerator().subs(unit), *jacobian.inverse_jacobian().subs(_rho_of_p()).subs(unit)], "math")
    found = []
    with mpmath.workdps(15):
        for ijk in itertools.product(range(-n, n + 1), repeat=3):
            if not 0 < sum(c * c for c in ijk) < n * n:
                continue
            numerator, *entries = evaluate(*(c / n for c in ijk))
            if numerator >= 0:  # assembly mode m = +1 or the parallel singularity: not W0
                continue
            A = mpmath.matrix([entries[0:3], entries[3:6], entries[6:9]])
            sigma = [mpmath.sqrt(v) for v in mpmath.eigsy(A * A.T, eigvals_only=True)]
            found.append((tuple(sp.Rational(c, n) for c in ijk), tuple(sorted(sigma, reverse=True))))
    return tuple(found)


# Claims


@cache
def _limits_follow() -> tuple[bool, str]:
    """rho(chi), p(chi) decrease on the interval (eq7-monotone), so rho_min = rho(chi2), rho_max = rho(chi1)."""
    _, p_of_chi, rho_of_chi = jacobian.qaxis_parametrisation()
    decreasing = _direction(p_of_chi) < 0 and _direction(rho_of_chi) < 0
    return decreasing, (
        "p(chi) and rho(chi) decrease on (-1/2, 1) (sign of the derivative, sympy.solve_univariate_inequality), "
        "so rho_min = rho(chi2), rho_max = rho(chi1), p_min = p(chi2), p_max = p(chi1)"
    )


def _manipulability_claims() -> Iterator[Claim]:
    yield compare(
        "eq8",
        SECTION_W,
        "Manipulability on the Q-axis: w = (1 - chi)^2 |1 + 2 chi|",
        printed.EQ8,
        qaxis_manipulability(),
        derivation="w = sqrt(det(J^-1 J^-T)) with J^-1 the derived (5) at p = p(chi)(1,1,1), rho = rho(chi)(1,1,1)",
        domain=CHI_DOMAIN,
    )
    yield _eq9()
    yield compare(
        "eq10",
        SECTION_W,
        "The manipulability bound w >= Delta on the Q-axis: 2 chi^3 - 3 chi^2 + (1 - Delta) = 0",
        printed.EQ10_CUBIC,
        manipulability_cubic(),
        derivation="det of the derived Q-axis J^-1 minus Delta, expanded (w = det J^-1 where 1 + 2chi > 0)",
    )
    yield from _manipulability_root_claims()


def _eq9() -> Claim:
    det = det_of_p()
    at_p0 = sp.simplify(det.subs(ZERO))
    gradient = [sp.simplify(sp.diff(det, s).subs(ZERO)) for s in P]
    hessian = sp.hessian(det, P).subs(ZERO).applyfunc(sp.simplify)
    curvatures = sorted(v for v, k in hessian.eigenvals().items() for _ in range(k))
    quadratic = sp.expand((P.T * hessian * P)[0] / 2)
    excess = sp.factor(1 - jacobian.qaxis_inverse_jacobian_in_chi().det())
    below_one = sp.solve_univariate_inequality(excess > 0, chi, relational=False)
    on_axis = at_p0 == 1 and (INTERVAL - sp.FiniteSet(0)).is_subset(below_one)
    on_x_axis = sp.simplify(det.subs({py: 0, pz: 0}))
    points = [(sp.Rational(1, 2), sp.Rational(-1, 2), 0), (sp.Rational(1, 2), 0, 0)]
    values = {pt: _at(det, pt) for pt in points if _in_w0(pt)}
    boundary = (-1 / sp.sqrt(3), 1 / sp.sqrt(3), 1 / sp.sqrt(3))
    return verdict_from(
        "eq9",
        SECTION_W,
        "det J^-1 = 1 at p0 and det J^-1 < 1 at every other point (maximum of w at the isotropic point only)",
        "det(J^-1(p0)) = 1; det(J^-1(p)) < 1 if p != p0",
        f"det J^-1 = {text(1 + quadratic)} + O(|p|^3) near p0; det J^-1 = {text(on_x_axis)} on the x-axis; "
        f"on the Q-axis 1 - det J^-1 = {text(excess)}",
        holds=at_p0 == 1 and not any(v >= 1 for v in values.values()),  # refuted by a W0 point with det >= 1
        holds_on=QAXIS if on_axis else None,
        method="symbolic",
        evidence=(
            f"derived (6) on the branch s = +1: det J^-1(p0) = {text(at_p0)}, gradient {text(gradient)} and Hessian "
            f"eigenvalues {text(curvatures)} there: a saddle, not a maximum; det J^-1 = {text(on_x_axis)} on the "
            "coordinate axes (J^-1 is triangular there); exact values "
            + "; ".join(f"det J^-1{text(pt)} = {text(v)}" for pt, v in values.items())
            + f" at these W0 points (L = 1); it tends to {text(_at(det, boundary))} at the sphere point L(-1,1,1)/sqrt(3) "
            f"(where rho_x = 0). On the Q-axis 1 - det J^-1 = {text(excess)} > 0 for chi in (-1/2, 1) except chi = 0 "
            "(sympy.solve_univariate_inequality), so the claim holds there"
        ),
        corrected=Prose(f"det J^-1 <= 1, with equality only at p0, on {QAXIS}; elsewhere in W0 det J^-1 >= 1 occurs "
                   "(= 1 on the coordinate axes, ", 1 + quadratic, " + O(|p|^3) near p0)"),
    )


def _manipulability_root_claims() -> Iterator[Claim]:
    roots = manipulability_roots()
    (chi1, range1), (chi2, range2), (chi3, range3) = roots
    _, printed2 = printed.EQ10_ROOTS
    residuals = [sp.simplify(sp.cos(3 * _theta(k)) + sp.cos(phi)) for k in range(3)]
    where_printed = check_equal(printed2, chi3, {phi: (sp.Rational(1, 10), 3)})
    at_one = [sp.limit(r, phi, sp.pi, "-") for r, _ in roots]
    yield compare(
        "eq10-roots",
        SECTION_W,
        "Trigonometric roots: chi1 = 0.5 - cos(phi/3), chi2 = 0.5 + cos(phi/3 - pi/3), phi = acos(1 - 2 Delta)",
        sp.Matrix(printed.EQ10_ROOTS),
        sp.Matrix([chi1, chi2]),
        derivation=(
            f"chi = 1/2 + cos(theta) turns the cubic into (cos 3theta + 1 - 2 Delta)/2 (identity, remainder "
            f"{text(chebyshev_identity())}); cos 3theta = 2 Delta - 1 = cos(pi - phi) gives theta_k = (pi - phi)/3 + 2 pi k/3 "
            f"(cos 3theta_k + cos phi = {text(residuals)}); over Delta in (0, 1) the roots range over "
            f"{text(range1)}, {text(range2)}, {text(range3)} (sympy function_range), and tend to {text(at_one)} as Delta -> 1. "
            f"The printed chi2 is the third root {text(chi3)} ({where_printed.evidence}), which lies beyond the P1 "
            f"singularity chi = 1; the root in (0, 1) is {text(chi2)}"
        ),
        domain={phi: (sp.Rational(1, 10), 3)},
    )
    w = jacobian.qaxis_inverse_jacobian_in_chi().det()
    sides = tuple(_direction(w, half) for half in HALVES)
    follow, how = _limits_follow()
    located = range1.is_subset(sp.Interval.open(sp.Rational(-1, 2), 0)) and range2.is_subset(sp.Interval.open(0, 1))
    closest = range3.inf >= max(abs(range1.inf), range2.sup)
    satisfied = all(e == 0 for e in residuals) and chebyshev_identity() == 0
    yield verdict_from(
        "eq10-range",
        SECTION_W,
        "w >= Delta on [chi1, chi2] given by the two roots closest to zero; rho_min = rho(chi2), rho_max = rho(chi1)",
        "select the two roots closest to zero, chi1 < 0 < chi2; rho_min = rho(chi2), rho_max = rho(chi1), "
        "p_min = p(chi2), p_max = p(chi1)",
        f"chi1 = {text(_in_delta(chi1))} in {text(range1)}, chi2 = {text(_in_delta(chi2))} in {text(range2)}",
        holds=satisfied and sides == (1, -1) and located and closest and follow,
        method="symbolic",
        evidence=(
            f"w = {text(sp.factor(w))} increases on (-1/2, 0) and decreases on (0, 1) (monotonicity {sides}), so "
            "{chi in (-1/2, 1): w >= Delta} = [chi1, chi2] with w(chi1) = w(chi2) = Delta; the roots in "
            f"{text(range1)} and {text(range2)} are the two closest to zero (the third lies in {text(range3)}); " + how
        ),
    )


def _condition_claims() -> Iterator[Claim]:
    yield _eq11()
    M = jacobian.qaxis_inverse_jacobian_in_chi()
    eigen = qaxis_eigen()
    positive = all(INTERVAL.is_subset(sp.solve_univariate_inequality(v > 0, chi, relational=False)) for v, _, _ in eigen)
    yield verdict_from(
        "eq12",
        SECTION_COND,
        "On the Q-axis cond(J^-1) is the ratio of the largest to the smallest eigenvalue of J^-1",
        "along the Q-axis the inverse Jacobian is symmetrical; cond = ratio of the largest to the smallest eigenvalue",
        Prose("J^-1(chi) = ", M, "; eigenvalues ", sp.Tuple(*[v for v, _, _ in eigen])),
        holds=M == M.T and positive,
        method="symbolic",
        evidence=(
            "the derived Q-axis J^-1 equals its transpose, so its singular values are the absolute values of its "
            "eigenvalues; both eigenvalues are positive on (-1/2, 1) (sympy.solve_univariate_inequality), so "
            "cond = sigma_max/sigma_min is the eigenvalue ratio there"
        ),
    )
    yield compare(
        "eq12-charpoly",
        SECTION_COND,
        "Characteristic equation lambda^3 - 3 lambda^2 + 3(1 - chi^2) lambda - (1 - chi)^2 (2 chi + 1) = 0",
        printed.EQ12_CHARPOLY,
        M.charpoly(lam).as_expr(),
        derivation="det(lambda I - J^-1) of the derived Q-axis J^-1 (= -det(J^-1 - lambda I): the same equation)",
    )
    yield compare(
        "eq12-eigenvalues",
        SECTION_COND,
        "Eigenvalues lambda_1 = 1 + 2 chi, lambda_{2,3} = 1 - chi",
        sp.Matrix(printed.EQ12_EIGENVALUES),
        sp.Matrix([v for v, k, _ in eigen for _ in range(k)]),
        derivation="sympy eigenvects of the derived Q-axis J^-1, with multiplicities",
    )
    yield from _condition_piecewise_claims()


def _eq11() -> Claim:
    """cond = 1 iff J^-1 J^-T = c^2 I. Row i of J^-1 is bar_i/(p_i - rho_i), so the bars must be orthogonal."""
    J = jacobian.inverse_jacobian()
    rows_are_bars = all(sp.simplify(J[i, :].T * (P[i] - RHO[i]) - bar(i)) == sp.zeros(3, 1) for i in range(3))
    orthogonal = [sp.expand((bar(i).T * bar(j))[0]) for i, j in ((0, 1), (0, 2), (1, 2))]
    poses = sp.solve([*constraint_equations(), *orthogonal], [*P, *RHO], dict=True)
    numerator = sp.fraction(sp.factor(jacobian.inverse_jacobian_det()))[0]
    found = []
    for pose in poses:
        at = J.subs(pose)
        sigma = sorted({sp.sqrt(sp.simplify(v)) for v in (at * at.T).eigenvals()})
        found.append((pose, at, sigma, sp.simplify(sum(pose[s] ** 2 for s in P) - L**2), sp.sign(numerator.subs(pose))))
    in_sphere = [pose for pose, _, sigma, outside, _ in found if len(sigma) == 1 and outside.is_negative]
    return verdict_from(
        "eq11",
        SECTION_COND,
        "cond(J^-1) = 1 at p0 and > 1 at every other point",
        "cond(J^-1(p0)) = 1; cond(J^-1(p)) > 1 if p != p0",
        "poses with orthogonal bars: "
        + "; ".join(
            f"{text(pose)}: J^-1 = {text(at.tolist())}, singular values {text(sigma)}, |p|^2 - L^2 = {text(outside)}, "
            f"assembly mode m = {text(mode)}"
            for pose, at, sigma, outside, mode in found
        ),
        holds=rows_are_bars and in_sphere == [{**ZERO, rx: L, ry: L, rz: L}],
        method="symbolic",
        evidence=(
            "row i of the derived (5) is bar_i/(p_i - rho_i) (checked), so J^-1 J^-T = c^2 I needs the three bars "
            "mutually orthogonal; sympy.solve of eq. (1) with bar_i . bar_j = 0 (rho > 0) gives only the poses listed "
            "under derived. Each is isotropic (one singular value), but only p0 lies inside the sphere S_L; the other "
            "is in the assembly mode m = +1 outside it. So (11) holds in S_L, hence in W0, and fails at that second pose"
        ),
    )


def _condition_piecewise_claims() -> Iterator[Claim]:
    cond = qaxis_condition_number()
    (larger, axial_side), (smaller, _) = cond.args
    axial_set = axial_side.as_set()
    derived_pieces = [larger if interval.is_subset(axial_set) else smaller for _, interval in printed.EQ13]
    covered = sp.Union(*(interval for _, interval in printed.EQ13)) == INTERVAL
    yield compare(
        "eq13",
        SECTION_COND,
        "Q-axis condition number 1 + 3chi/(1 - chi) on ]0, 1[ and 1 - 3chi/(1 + 2chi) on ]-0.5, 0]",
        sp.Matrix([expr for expr, _ in printed.EQ13]),
        sp.Matrix(derived_pieces),
        derivation=(
            f"largest/smallest derived eigenvalue; 1 + 2chi >= 1 - chi exactly on {text(axial_set)}, so the derived "
            f"branch of each printed interval is {text(derived_pieces)}; the printed intervals cover (-1/2, 1): {covered}"
        ),
    )
    chi1, chi2 = condition_chi_range()
    yield compare(
        "eq13-inverses",
        SECTION_COND,
        "chi1 = -(delta - 1)/(2 delta + 1), chi2 = (delta - 1)/(delta + 2)",
        sp.Matrix(printed.EQ13_INVERSES),
        sp.Matrix([chi1, chi2]),
        derivation="each derived branch of (13) set equal to delta and solved for chi (sympy.solve, one root each)",
    )
    eps = sp.Symbol("epsilon", positive=True)  # delta = 1 + epsilon > 1
    ends = [sp.factor(e.subs(delta, 1 + eps)) for e in (chi1 + sp.Rational(1, 2), chi1, chi2, 1 - chi2)]
    located = ends[0].is_positive and ends[1].is_negative and ends[2].is_positive and ends[3].is_positive
    follow, how = _limits_follow()
    sides = (_direction(smaller, HALVES[0]), _direction(larger, HALVES[1]))
    yield verdict_from(
        "eq13-range",
        SECTION_COND,
        "cond <= delta on [chi1, chi2]; rho_min = rho(chi2), rho_max = rho(chi1), p_min = p(chi2), p_max = p(chi1)",
        "rho_min = rho(chi2); rho_max = rho(chi1) and p_min = p(chi2); p_max = p(chi1)",
        f"chi1 = {text(chi1)}, chi2 = {text(chi2)}",
        holds=bool(located) and sides == (-1, 1) and follow,
        method="symbolic",
        evidence=(
            f"(13) decreases on (-1/2, 0) and increases on (0, 1) (monotonicity {sides}), so {{cond <= delta}} = "
            f"[chi1, chi2]; with delta = 1 + epsilon, chi1 + 1/2 = {text(ends[0])}, chi1 = {text(ends[1])}, "
            f"chi2 = {text(ends[2])}, 1 - chi2 = {text(ends[3])}: -1/2 < chi1 < 0 < chi2 < 1 for every delta > 1; " + how
        ),
    )


def _transmission_claims() -> Iterator[Claim]:
    yield _eq14()
    yield _eq15()
    derived = transmission_chi_range()
    symmetric = {lam_max: 1 / lam_min}
    same_if_symmetric = check_equal(
        sp.Matrix(printed.EQ16).subs(symmetric), sp.Matrix(derived).subs(symmetric), {lam_min: (sp.Rational(1, 10), sp.Rational(9, 10))}
    )
    spec = {lam_min: sp.Rational(1, 3), lam_max: sp.Rational(3, 2)}
    printed_ends = [e.subs(spec) for e in printed.EQ16]
    at_printed = [[sp.simplify(f.subs(chi, end)) for f in qaxis_transmission_factors()] for end in printed_ends]
    yield compare(
        "eq16",
        SECTION_LAMBDA,
        "chi1 = max{1 - lambda_max, (lambda_min - 1)/2}, chi2 = min{1 - lambda_min, (lambda_max - 1)/2}",
        sp.Matrix(printed.EQ16),
        sp.Matrix(derived),
        derivation=(
            "lambda_min <= 1/(1 + 2chi), 1/(1 - chi) <= lambda_max solved for chi (the factors are |J^-1 e|^-1 = "
            "1/eigenvalue, eq15; each is monotone on (-1/2, 1)). The printed form bounds the eigenvalues of J^-1 "
            "instead of their inverses; it agrees for symmetric bounds lambda_max = 1/lambda_min ("
            f"{same_if_symmetric.evidence}). For lambda in [1/3, 3/2] the printed [chi1, chi2] = {text(printed_ends)} "
            f"gives the factors {text(at_printed)} at its ends, outside [1/3, 3/2]"
        ),
        domain={lam_min: (sp.Rational(1, 10), sp.Rational(9, 10)), lam_max: (sp.Rational(11, 10), 3)},
    )
    yield _eq16_range()


def _eq14() -> Claim:
    J = jacobian.inverse_jacobian()
    unit_diagonal = all(J[i, i] == 1 for i in range(3))
    identity_at = sp.solve([J[i, j] for i in range(3) for j in range(3) if i != j], list(P), dict=True)
    sampled = lattice()
    top = max(sampled, key=lambda e: e[1][2])
    bottom = min(sampled, key=lambda e: e[1][0])
    straddle = all(s[2] < 1 < s[0] for _, s in sampled)
    corner = (-1 / sp.sqrt(3), 1 / sp.sqrt(3), 1 / sp.sqrt(3))
    at_corner = J.subs(_rho_of_p()).subs(dict(zip(P, corner))).subs(L, 1).applyfunc(sp.simplify)
    corner_sigma = sorted((sp.sqrt(v) for v, k in (at_corner * at_corner.T).eigenvals().items() for _ in range(k)), reverse=True)
    nstr = lambda x: mpmath.nstr(x, 6)  # noqa: E731
    return verdict_from(
        "eq14",
        SECTION_LAMBDA,
        "min_e lambda(p, e) < 1 < max_e lambda(p, e) at every point but p0",
        "min_e lambda(p, e) < 1; max_e lambda(p, e) > 1 if p != p0",
        "min_e lambda = 1/sigma_max(J^-1) < 1 (proved); max_e lambda = 1/sigma_min(J^-1) > 1 (sampled)",
        holds=unit_diagonal and identity_at == [ZERO] and straddle,
        method="numeric",
        evidence=(
            "lambda(p, e) = |J^-1 e|^-1 ranges over [1/sigma_max, 1/sigma_min] of J^-1. sigma_max >= 1: the derived (5) "
            "has a unit diagonal, so |J^-1 e_i| >= 1, with equality for all i only if J^-1 = I, i.e. (sympy.solve of the "
            f"off-diagonal entries) at {text(identity_at)}: proved. sigma_min < 1 is sampled, not proved: at the "
            f"{len(sampled)} points (i, j, k) L/{LATTICE_STEPS} of W0 other than p0 (mpmath eigsy of J^-1 J^-T, double precision) "
            f"sigma_min <= {nstr(top[1][2])} (at {text(top[0])}) and sigma_max >= {nstr(bottom[1][0])} (at "
            f"{text(bottom[0])}). The margin closes at the boundary: sigma_min -> 1 at the sphere points like L(-1,1,1)/sqrt(3) "
            f"(rho_x = 0, excluded by (2)), where J^-1 = {text(at_corner)} has singular values {text(corner_sigma)}. "
            "Not certified: sigma_min = 1 at p0 (a triple singular value) and in the limit at boundary points such as the one above, so no "
            "enclosure over boxes that meet them shows sigma_min < 1 strictly; that needs a local expansion at each"
        ),
    )


def _eq15() -> Claim:
    (axial, k_axial, v_axial), (transverse, k_transverse, v_transverse) = qaxis_eigen()
    axis = printed.EQ15_AXIS
    along = k_axial == 1 and sp.Matrix.hstack(*v_axial, axis).rank() == 1
    across = k_transverse == 2 and len(v_transverse) == 2 and all((axis.T * v)[0] == 0 for v in v_transverse)
    return verdict_from(
        "eq15",
        SECTION_LAMBDA,
        "On the Q-axis lambda_1 = 1 + 2chi has its eigenvector along the axis, lambda_{2,3} = 1 - chi across it",
        "lambda_1 = 1 + 2chi: eigenvector along the Q-axis; lambda_{2,3} = 1 - chi: eigenvectors perpendicular to it",
        Prose("eigenvectors of ", axial, ": ", sp.Tuple(*v_axial), "; of ", transverse, ": ", sp.Tuple(*v_transverse),
              "; transmission factors (15) ", sp.Tuple(*qaxis_transmission_factors())),
        holds=along and across,
        method="symbolic",
        evidence=(
            "sympy eigenvects of the derived Q-axis J^-1: the simple eigenvalue's eigenvector is parallel to (1,1,1), "
            "the double eigenvalue's eigenspace is 2-dimensional and orthogonal to (1,1,1). J^-1 being symmetric, "
            "lambda(rho, e) = |J^-1 e|^-1 ranges between the inverse eigenvalues 1/(1 + 2chi) (along) and 1/(1 - chi) (across)"
        ),
    )


def _eq16_range() -> Claim:
    chi1, chi2 = transmission_chi_range()
    a, b = sp.symbols("a b", positive=True)  # lambda_min = 1/(1 + a) < 1 < lambda_max = 1 + b
    spec = {lam_min: 1 / (1 + a), lam_max: 1 + b}
    lower = [sp.factor(e.subs(spec)) for e in chi1.args]
    upper = [sp.factor(e.subs(spec)) for e in chi2.args]
    located = (
        all(e.is_negative for e in lower)
        and any((e + sp.Rational(1, 2)).is_positive for e in lower)
        and all(e.is_positive for e in upper)
        and any((1 - e).is_positive for e in upper)
    )
    monotone = [_direction(f) for f in qaxis_transmission_factors()]
    follow, how = _limits_follow()
    return verdict_from(
        "eq16-range",
        SECTION_LAMBDA,
        "lambda_min <= lambda <= lambda_max on [chi1, chi2] of the derived (16); rho_min = rho(chi2), rho_max = rho(chi1)",
        "the desired parameter range [chi1, chi2]; joint limits rho_min = rho(chi2), rho_max = rho(chi1)",
        f"chi1 = {text(chi1)}, chi2 = {text(chi2)}",
        holds=bool(located) and 0 not in monotone and follow,
        method="symbolic",
        evidence=(
            f"the factors 1/(1 + 2chi), 1/(1 - chi) are monotone on (-1/2, 1) (directions {monotone}), so each bound "
            f"cuts one end; with lambda_min = 1/(1 + a), lambda_max = 1 + b (a, b > 0) the candidates for chi1 are "
            f"{text(lower)} and for chi2 {text(upper)}: -1/2 < chi1 < 0 < chi2 < 1 for every lambda_min < 1 < lambda_max; "
            + how
        ),
    )


@cache
def claims() -> tuple[Claim, ...]:
    """Every claim of Section 4 (cached: the lattice and the symbolic checks take seconds)."""
    return (*_manipulability_claims(), *_condition_claims(), *_transmission_claims())


CHI = ("the Q-axis parameter chi, eq. (7)",)


def module() -> Module:
    transmission = tuple(e.rewrite(sp.Piecewise) for e in transmission_chi_range())  # numpy.select, no functools
    return Module(
        name="dexterity",
        source="dexterity",
        doc="Dexterity indices on the Q-axis and the chi ranges they admit, Section 4, eqs. (8)-(16).",
        functions=(
            Function(
                "qaxis_manipulability",
                (chi,),
                qaxis_manipulability(),
                "w(chi) = (1 - chi)^2 |1 + 2chi| on the Q-axis, eq. (8).",
                ("chi",),
                CHI,
                "w, the manipulability (|det J^-1|)",
            ),
            Function(
                "qaxis_condition_number",
                (chi,),
                qaxis_condition_number(),
                "cond(J^-1(chi)) on the Q-axis, eq. (13): ratio of the eigenvalues 1 + 2chi and 1 - chi.",
                ("chi",),
                CHI,
                "the condition number, >= 1",
            ),
            Function(
                "qaxis_transmission_factors",
                (chi,),
                qaxis_transmission_factors(),
                "Velocity transmission factors on the Q-axis, Section 4.3 (eq. 15): (along the axis,\n"
                "across it) = (1/(1 + 2chi), 1/(1 - chi)), the inverse eigenvalues of J^-1(chi).",
                ("chi",),
                CHI,
                "(along the axis, across it)",
            ),
            Function(
                "chi_range_from_manipulability",
                (Delta,),
                manipulability_chi_range(),
                "(chi1, chi2) with w >= Delta on [chi1, chi2], 0 < Delta < 1: the roots of the cubic (10)\n"
                "closest to zero. ERRATUM eq. (10): chi2 = 1/2 + cos(phi/3 + pi/3), not cos(phi/3 - pi/3)\n"
                "(that is the third root, in (1, 3/2)); phi = acos(1 - 2 Delta).",
                ("Delta",),
                ("the manipulability bound Delta, 0 < Delta < 1",),
                "(chi1, chi2)",
            ),
            Function(
                "chi_range_from_condition",
                (delta,),
                condition_chi_range(),
                "(chi1, chi2) with cond <= delta on [chi1, chi2], delta > 1: the inverses of (13).",
                ("delta",),
                ("the condition-number bound delta > 1",),
                "(chi1, chi2)",
            ),
            Function(
                "chi_range_from_transmission",
                (lam_min, lam_max),
                transmission,
                "(chi1, chi2) with lambda_min <= lambda(rho, e) <= lambda_max, lambda_min < 1 < lambda_max.\n"
                "ERRATUM eq. (16): chi1 = max{1 - 1/lambda_min, (1/lambda_max - 1)/2},\n"
                "chi2 = min{1 - 1/lambda_max, (1/lambda_min - 1)/2} (the printed form bounds the\n"
                "eigenvalues of J^-1; the two agree when lambda_max = 1/lambda_min).",
                ("lambda_min", "lambda_max"),
                ("the lower bound of the transmission factors, < 1", "the upper bound, > 1"),
                "(chi1, chi2)",
            ),
        ),
    )

"""Section 3: the inverse Jacobian (5) by implicit differentiation of (1), its determinant (6),
the singularity conditions, the Q-axis form (7) with its chi parametrisation, and Table 1.
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import cache

import sympy as sp

from . import checks, kinematics, printed
from .checks import INVALID_INPUT, LARGE, PARALLEL_SINGULARITY, SERIAL_SINGULARITY, TOL
from .claims import Check, Claim, check_equal, compare, text, verdict_from
from .codegen import Arg, Compensated, ExponentScale, Function, Let, Module, Out, Parameter, Program, Refine, Require
from .codegen.source import Step
from .model import RHO, L, P, chi, constraint_equations, plain, px, py, pz, rx, ry, rz

SECTION = "3.1"
SECTION_Q = "3.2"
q = sp.Symbol("p", real=True)  # the common coordinate of a Q-axis point
r = sp.Symbol("rho", positive=True)  # the common joint value of a Q-axis point


@cache
def inverse_jacobian() -> sp.Matrix:
    """eq. (5): d rho / d p = -(dF/d rho)^-1 dF/dp for F = eq. (1)."""
    F = constraint_equations()
    return sp.simplify(-F.jacobian(RHO).inv() * F.jacobian(P))


@cache
def inverse_jacobian_det() -> sp.Expr:
    """eq. (6)."""
    return sp.factor(inverse_jacobian().det())


@cache
def jacobian() -> sp.Matrix:
    """J = (J^-1)^-1 as adjugate / determinant (used where the forward map is wanted)."""
    return inverse_jacobian().adjugate() / inverse_jacobian_det()


@cache
def qaxis_inverse_jacobian() -> sp.Matrix:
    """eq. (7): (5) at p = (p, p, p), rho = p + sqrt(L^2 - 2p^2) (branch s = +1), chi := p/(p - rho)."""
    rho_q = kinematics.inverse_kinematics().subs({px: q, py: q, pz: q}).subs(dict.fromkeys(kinematics.S, 1))
    return sp.simplify(inverse_jacobian().subs({px: q, py: q, pz: q}).subs(dict(zip(RHO, rho_q))))


@cache
def qaxis_parametrisation() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(chi(p), p(chi), rho(chi)) along the Q-axis, eq. (7) and Section 3.2."""
    chi_of_p = sp.simplify(qaxis_inverse_jacobian()[0, 1])
    # chi(p) = chi  <=>  chi^2 (L^2 - 2p^2) = p^2 with sign(p) = -sign(chi)
    roots = sp.solve(sp.Eq(chi**2 * (L**2 - 2 * q**2), q**2), q)
    p_of_chi = next(e for e in roots if sp.simplify(chi_of_p.subs(q, e).subs(chi, sp.Rational(1, 3)) - sp.Rational(1, 3)) == 0)
    rho_of_chi = sp.simplify(q + sp.sqrt(L**2 - 2 * q**2)).subs(q, p_of_chi)
    return chi_of_p, sp.simplify(p_of_chi), sp.simplify(sp.radsimp(rho_of_chi))


def chi_through_isotropic_point(rho_of_chi: sp.Expr, rho: sp.Symbol, radical: sp.Expr) -> sp.Expr:
    """chi(rho): the root of rho(chi)^2 = rho^2 through the isotropic point (chi = 0 at rho = L).

    Multiplied through by the conjugate of the radical `radical`, so that the result stays
    regular where the plain quadratic formula divides by zero.
    """
    def regular(root: sp.Expr) -> sp.Expr:
        numerator, denominator = sp.fraction(sp.together(root))
        conjugate = numerator.subs(radical, -radical)
        return sp.factor(sp.expand(numerator * conjugate)) / sp.factor(sp.expand(denominator * conjugate))

    roots = [regular(e) for e in sp.solve(sp.Eq(rho_of_chi**2, rho**2), chi)]
    return next(e for e in roots if sp.simplify(e.subs(rho, L).subs(L, 1)) == 0)


@cache
def qaxis_chi_of_rho() -> sp.Expr:
    """chi(rho) along the Q-axis, regular at rho = L/sqrt(2)."""
    _, _, rho_of_chi = qaxis_parametrisation()
    return chi_through_isotropic_point(rho_of_chi, r, sp.sqrt(3 * L**2 - 2 * r**2))


@cache
def qaxis_inverse_jacobian_in_chi() -> sp.Matrix:
    """(5) at p = p(chi) (1,1,1), rho = rho(chi) (1,1,1) of Section 3.2: the matrix (7) in chi, for every real chi."""
    _, p_of_chi, rho_of_chi = qaxis_parametrisation()
    point = {s: p_of_chi for s in P} | {s: rho_of_chi for s in RHO}
    return sp.simplify(inverse_jacobian().subs(point))


@cache
def qaxis_det() -> sp.Expr:
    """det J^-1 along the Q-axis as a function of chi, from the derived (5) (never from the printed (7))."""
    return sp.factor(qaxis_inverse_jacobian_in_chi().det())


@cache
def qaxis_singular_chi() -> tuple[sp.Expr, sp.Expr]:
    """The parallel singularities of the Q-axis nearest the isotropic point chi = 0: the roots of det J^-1(chi)
    on either side of it (eq7-interval); between them the Q-axis is singularity-free."""
    roots = sorted(sp.roots(sp.Poly(sp.numer(sp.together(qaxis_det())), chi)))
    return max(z for z in roots if z < 0), min(z for z in roots if z > 0)


@cache
def qaxis_regular_rho_max() -> sp.Expr:
    """The joint value of the flat singularity P2 on the Q-axis (chi at its negative singular root), L = 1."""
    return sp.radsimp(qaxis_parametrisation()[2].subs(chi, qaxis_singular_chi()[0]).subs(L, 1))


# --- the checked programs: eqs. (5)-(6) for the numpy and C targets --------------------------------

RANGE = Parameter(
    sp.Symbol("SCALE_RANGE"),
    sp.Float(2.0**300),
    "A pose whose coordinates' magnitudes sum beyond [1/SCALE_RANGE, SCALE_RANGE] is first rescaled by a power of two.",
)
CANCELLATION = Parameter(
    sp.Symbol("CANCELLATION_LIMIT"),
    sp.Float(0.125),
    "Where |numerator of eq. (6)| < CANCELLATION_LIMIT times the sum of its terms' magnitudes, it is recomputed compensated.",
)
PARAMETERS = (RANGE, CANCELLATION)

X = tuple(plain(s) for s in P)  # the program's inputs: p ...
Y = tuple(plain(s) for s in RHO)  # ... and rho
DIFF = sp.symbols("dx dy dz")  # p_i - rho_i
U = sp.symbols("ux uy uz")  # 1/(p_i - rho_i): row i of J^-1 is u_i (p - rho_i e_i)
SQ = sp.symbols("qx qy qz")  # p_i^2
TAN2 = sp.symbols("tan2x tan2y tan2z")  # tan^2 of the angle between bar i and its axis
SIZE, RESCALE, DYZ, INV, NUM, NUM_SCALE, DETJ = sp.symbols("size rescale dyz inv num num_scale det")
COF = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"x{i}{j}"))  # the cofactor matrix of B = diag(p - rho) + ... (rows p - rho_i e_i)


def numerator() -> sp.Expr:
    """The numerator of eq. (6), rx ry rz (px/rx + py/ry + pz/rz - 1) = det B, B the matrix of the bar vectors."""
    return sp.expand(sp.fraction(sp.factor(inverse_jacobian_det()))[0])


def bar_matrix() -> sp.Matrix:
    """B, row i the bar vector p - rho_i e_i (J^-1 = diag(u) B), with p_i - rho_i written d_i."""
    return sp.Matrix(3, 3, lambda i, j: DIFF[i] if i == j else X[j])


def cofactors() -> sp.Matrix:
    """cof(B): row i the cross product of the other two bar vectors (cyclically), in p and rho. An off-diagonal
    entry is a product p_j rho_k; a diagonal one rho_j rho_k - rho_j p_k - p_j rho_k, whose terms stay as small as
    the minor next to P1 (all bars parallel, rho -> 0), where the form d_j d_k - p_j p_k would cancel."""
    back = {DIFF[i]: X[i] - Y[i] for i in range(3)}
    return bar_matrix().cofactor_matrix().xreplace(back).applyfunc(lambda e: sp.factor(sp.expand(e)) if sp.expand(e).is_Mul else sp.expand(e))


def pose_steps(parallel: bool) -> tuple[Step, ...]:
    """The steps every (p, rho) program starts with: finite input, a rescaling of extreme poses, the row
    scales of (5), the serial check, and with `parallel` the determinant (6) and the parallel check."""
    inputs = (*X, *Y)
    d = DIFF
    steps: list[Step] = [
        Let(((SIZE, sum(sp.Abs(v) for v in inputs)),), "the size of the pose: the magnitudes of its coordinates summed"),
        Require(SIZE <= LARGE, INVALID_INPUT, "p and rho finite"),
        Refine(
            (SIZE > RANGE.symbol) | (SIZE * RANGE.symbol < 1),
            (Let(((RESCALE, ExponentScale(SIZE)), *((v, v * RESCALE) for v in inputs))),),
            "a pose beyond [1/SCALE_RANGE, SCALE_RANGE] rescaled by a power of two (exact; J^-1, J and the factors do not change)",
            guard=True,
        ),
        Let(
            (
                *zip(d, (x - y for x, y in zip(X, Y))),
                (DYZ, d[1] * d[2]),
                (INV, 1 / (d[0] * DYZ)),
                (U[0], DYZ * INV),
                (U[1], d[0] * d[2] * INV),
                (U[2], d[0] * d[1] * INV),
            ),
            "eq. (5): row i of J^-1 is u_i (p - rho_i e_i), u_i = 1/(p_i - rho_i), one division",
        ),
        Let(
            (*zip(SQ, (x**2 for x in X)), *((TAN2[i], U[i] ** 2 * (SQ[(i + 1) % 3] + SQ[(i + 2) % 3])) for i in range(3))),
            "tan^2 of the angle between bar i and its axis, |p - rho_i e_i|^2 u_i^2 - 1",
        ),
        Require(sp.And(*(TOL * (1 + t) < 1 for t in TAN2)), SERIAL_SINGULARITY, "eq. (3): cos^2 = 1/(1 + tan^2) of every bar's angle to its axis > tolerance"),
    ]
    if parallel:
        plain_numerator = Y[1] * Y[2] * d[0] + Y[0] * (X[1] * Y[2] + X[2] * Y[1])
        magnitude = sp.Abs(Y[1] * Y[2] * d[0]) + sp.Abs(Y[0]) * (sp.Abs(X[1] * Y[2]) + sp.Abs(X[2] * Y[1]))
        steps += [
            Let(((NUM, plain_numerator), (NUM_SCALE, magnitude)), "eq. (6): the numerator rx ry rz (px/rx + py/ry + pz/rz - 1), and its terms' magnitudes"),
            Refine(
                sp.Abs(NUM) < CANCELLATION.symbol * NUM_SCALE,
                (Compensated(NUM, plain(numerator()), "eq. (6): the numerator from the exact inputs"),),
                "where its terms cancel (near the parallel singularity), the numerator compensated: det J^-1 to a few ulps",
            ),
            Let(((DETJ, NUM * INV),), "eq. (6): det J^-1"),
            Require(sp.Abs(DETJ) > TOL, PARALLEL_SINGULARITY, "eq. (6): |det J^-1| > tolerance"),
        ]
    return tuple(steps)


def pose_inputs() -> tuple[Arg, Arg]:
    return (
        Arg("p", X, "tool point (px, py, pz)"),
        Arg("rho", Y, "its joint values (rho_x, rho_y, rho_z), eq. (3) (unchecked: the pose must satisfy eq. (1))"),
    )


def inverse_jacobian_program() -> Program:
    entries = [[sp.S.One if i == j else X[j] * U[i] for j in range(3)] for i in range(3)]
    return Program(
        name="checked_inverse_jacobian",
        c_name="orthoglide_inverse_jacobian",
        doc="J^-1 = d rho / d p at the pose (p, rho), eq. (5), checked.",
        inputs=pose_inputs(),
        outputs=(Out("jinv", tuple(e for row in entries for e in row), tuple(f"j{i}{j}" for i in range(3) for j in range(3)), "J^-1, row-major"),),
        steps=pose_steps(parallel=False),
    )


def jacobian_program() -> Program:
    """J = B^-1 diag(p - rho) = cof(B)^T diag(d) / det B."""
    cof = cofactors()
    inv_num = sp.Symbol("inv_num")
    steps = (
        *pose_steps(parallel=True),
        Let(
            ((inv_num, 1 / NUM), *((COF[i, j], cof[i, j]) for i in range(3) for j in range(3))),
            "J = (J^-1)^-1 = cof(B)^T diag(p - rho) / det B: the cross products of the bar vectors",
        ),
    )
    values = tuple(COF[j, i] * DIFF[j] * inv_num for i in range(3) for j in range(3))
    return Program(
        name="checked_jacobian",
        c_name="orthoglide_jacobian",
        doc="J = (J^-1)^-1 at the pose (p, rho), the inverse of eq. (5), checked.",
        inputs=pose_inputs(),
        outputs=(Out("j", values, tuple(f"j{i}{j}" for i in range(3) for j in range(3)), "J, row-major"),),
        steps=steps,
    )


def _program_claims() -> Iterator[Claim]:
    back = {DIFF[i]: X[i] - Y[i] for i in range(3)} | {U[i]: 1 / (X[i] - Y[i]) for i in range(3)}
    J = plain(jacobian())
    jinv = plain(inverse_jacobian())
    entries = sp.Matrix(3, 3, lambda i, j: 1 if i == j else X[j] * U[i]).xreplace(back)
    jinv_ok = all(sp.cancel(e) == 0 for e in entries - jinv)
    program_j = sp.Matrix(3, 3, lambda i, j: cofactors()[j, i] * DIFF[j] / plain(numerator())).xreplace(back)
    j_ok = all(sp.cancel(e) == 0 for e in program_j - J)
    det_ok = sp.expand(bar_matrix().det().xreplace(back) - plain(numerator())) == 0
    plain_ok = sp.expand((Y[1] * Y[2] * DIFF[0] + Y[0] * (X[1] * Y[2] + X[2] * Y[1])).xreplace(back) - plain(numerator())) == 0
    cosines = [1 / (1 + U[i] ** 2 * (X[(i + 1) % 3] ** 2 + X[(i + 2) % 3] ** 2)) for i in range(3)]
    tan_ok = all(sp.cancel((cosines[i] - DIFF[i] ** 2 / sum(v**2 for v in bar_matrix().row(i))).xreplace(back)) == 0 for i in range(3))
    yield verdict_from(
        "eq5-checked",
        SECTION,
        "The checked inverse Jacobian and Jacobian: J^-1 = diag(u) B, J = cof(B)^T diag(p - rho)/det B",
        "(the printed (5), (6))",
        "B = the bar vectors p - rho_i e_i as rows, u_i = 1/(p_i - rho_i), det B = the numerator of (6); "
        "cos^2 of bar i's angle to its axis = 1/(1 + u_i^2 (p_j^2 + p_k^2))",
        holds=jinv_ok and j_ok and det_ok and plain_ok and tan_ok,
        method="symbolic",
        evidence=(
            f"J^-1 entries equal the derived (5): {jinv_ok}; cof(B)^T diag(p - rho)/det B equals the derived J: {j_ok}; "
            f"det B equals the numerator of (6): {det_ok}, also as ry rz (px - rx) + rx (py rz + pz ry): {plain_ok}; the serial "
            f"measure 1/(1 + tan^2) = (p_i - rho_i)^2/|p - rho_i e_i|^2: {tan_ok}. The generated checked programs and the C target "
            "recompute the numerator compensated (double-double) where its terms cancel to less than CANCELLATION_LIMIT of their "
            "magnitudes, so that det J^-1, and J near the parallel singularity, are right to a few ulps of the given doubles"
        ),
    )


def claims() -> Iterator[Claim]:
    J = inverse_jacobian()
    yield compare(
        "eq5",
        SECTION,
        "Inverse Jacobian by implicit differentiation of (1)",
        printed.EQ5,
        J,
        derivation="J^-1 = -(dF/drho)^-1 dF/dp for F = eq. (1) (dF/drho is diagonal)",
    )
    yield compare(
        "eq6",
        SECTION,
        "Determinant of the inverse Jacobian",
        printed.EQ6,
        inverse_jacobian_det(),
        derivation="sympy det of the derived (5), factorised",
    )
    yield from _singularity_claims()
    yield _bar_singularity_claim()
    yield from _qaxis_claims()
    yield _table1()
    yield from _program_claims()


def _singularity_claims() -> Iterator[Claim]:
    numerator, denominator = sp.fraction(sp.factor(inverse_jacobian_det()))
    # Parallel: the numerator is rx ry rz (px/rx + py/ry + pz/rz - 1), i.e. rx ry rz m sqrt(D)/(2B) by eq4-index-m.
    plane = rx * ry * rz * printed.EQ4_M
    parallel = check_equal(numerator, plane)
    # Serial: on the inverse kinematics, p_i - rho_i = -s_i sqrt(L^2 - p_j^2 - p_k^2).
    ik = kinematics.inverse_kinematics()
    serial_factors = [sp.simplify(P[i] - ik[i]) for i in range(3)]
    radicands = [L**2 - sum(P[j] ** 2 for j in range(3) if j != i) for i in range(3)]
    serial = sp.simplify(denominator - sp.prod([P[i] - RHO[i] for i in range(3)])) == 0 and all(
        sp.simplify(f + kinematics.S[i] * sp.sqrt(radicands[i])) == 0 for i, f in enumerate(serial_factors)
    )
    yield verdict_from(
        "eq6-singularities",
        SECTION,
        "det(J) = 0 is the serial singularity, det(J^-1) = 0 the parallel one",
        "det(J) = 0 (serial) and det(J^-1) = 0 (parallel); B^2 = 4AC is the parallel singularity",
        f"numerator of (6) = {text(plane)}; denominator factors p_i - rho_i = {text(serial_factors)}",
        holds=parallel.equal and serial,
        method="symbolic",
        evidence=(
            "numerator of (6) equals rx ry rz (px/rx + py/ry + pz/rz - 1) ("
            + parallel.evidence
            + "), which by eq4-index-m is rx ry rz m sqrt(B^2-4AC)/(2B): det J^-1 = 0 iff B^2 = 4AC, the border of R_L "
            "where the two assembly modes meet. The denominator (p_x-rho_x)(p_y-rho_y)(p_z-rho_z) is, on (3), "
            "the product of -s_i sqrt(L^2 - p_j^2 - p_k^2): it vanishes (det J = 0) iff a bar is orthogonal to its "
            "axis, where the two inverse-kinematic branches of that leg meet"
        ),
    )


def _bar_singularity_claim() -> Claim:
    """Section 3.1: 'the remaining part of the sphere surface corresponds to the parallel bar singularity'."""
    b, c, d = sp.symbols("b c d", positive=True)
    det = inverse_jacobian_det().subs(L, 1)
    ik = kinematics.inverse_kinematics().subs(dict.fromkeys(kinematics.S, 1)).subs(L, 1)

    def on_sphere(point):  # det J^-1 at a point of |p| = 1, the third coordinate eliminated
        point = sp.Matrix(point)
        rho = ik.subs(dict(zip(P, point)))
        value = det.subs(dict(zip(P, point))).subs(dict(zip(RHO, rho)))
        return sp.simplify(sp.radsimp(value))

    one = on_sphere((-sp.sqrt(1 - c**2 - d**2), c, d))  # exactly one negative coordinate
    two = on_sphere((-sp.sqrt(1 - c**2 - d**2), -c, d))  # two negative coordinates
    holds_two = sp.simplify(two) == 0
    return verdict_from(
        "sec3.1-bar-singularity",
        SECTION,
        "The sphere |p| = L outside the first octant is the parallel 'bar' singularity",
        "the remaining part of the sphere surface corresponds to the parallel bar singularity",
        f"det J^-1 on the sphere: {text(one)} with one negative coordinate, {text(two)} with two",
        holds=holds_two and sp.simplify(one) == 0,
        holds_on="the parts of the sphere with at least two negative coordinates (two joints at rho = 0, their bars coincide)"
        if holds_two
        else None,
        method="symbolic",
        evidence=(
            "on |p| = L the branch s = +1 gives rho_i = p_i + |p_i|, so rho_i = 0 where p_i < 0; (6) there, with the "
            f"remaining coordinate eliminated by the sphere: one negative coordinate gives det J^-1 = {text(one)} (regular), "
            f"two give {text(two)}"
        ),
    )


def _qaxis_claims() -> Iterator[Claim]:
    chi_of_p, p_of_chi, rho_of_chi = qaxis_parametrisation()
    printed_chi_of_p, var = printed.EQ7_CHI_OF_P
    yield compare(
        "eq7",
        SECTION_Q,
        "Q-axis inverse Jacobian [[1, chi, chi], [chi, 1, chi], [chi, chi, 1]], chi = -p/sqrt(L^2 - 2p^2)",
        printed.EQ7.subs(chi, printed_chi_of_p.subs(var, q)),
        qaxis_inverse_jacobian(),
        derivation="(5) at p = (p,p,p) and rho = p + sqrt(L^2 - 2p^2) from (3) with s = +1",
        domain={q: (-sp.Rational(1, 2), sp.Rational(1, 2)), L: (1, 2)},
    )
    yield compare(
        "eq7-parametrisation",
        SECTION_Q,
        "p = -chi L/sqrt(1 + 2chi^2), rho = (1 - chi) L/sqrt(1 + 2chi^2)",
        sp.Matrix([printed.EQ7_P_OF_CHI, printed.EQ7_RHO_OF_CHI]),
        sp.Matrix([p_of_chi, rho_of_chi]),
        derivation="chi(p) = chi solved for p (root with sign(p) = -sign(chi)); rho = p + sqrt(L^2 - 2p^2)",
    )
    roots = sp.roots(sp.Poly(sp.numer(sp.together(qaxis_det())), chi))
    lo, hi = printed.EQ7_CHI_INTERVAL
    interval_ok = set(roots) == {lo, hi} and lo < 0 < hi
    p_range = (p_of_chi.subs(chi, hi), p_of_chi.subs(chi, lo))
    rho_range = (rho_of_chi.subs(chi, hi), rho_of_chi.subs(chi, lo))
    ranges_ok = all(sp.simplify(a - b) == 0 for a, b in zip((*p_range, *rho_range), (*printed.EQ7_P_RANGE, *printed.EQ7_RHO_RANGE)))
    serial = sp.limit(p_of_chi, chi, -sp.oo)
    yield verdict_from(
        "eq7-interval",
        SECTION_Q,
        "Singularity-free Q-axis: chi in (-0.5, 1), p in (-L/sqrt3, L/sqrt6), rho in (0, sqrt(3/2) L)",
        "chi in (-0.5, 1.0); p in (-L/sqrt(3), L/sqrt(6)); rho in (0, sqrt(3/2) L)",
        f"det J^-1(chi) = {text(qaxis_det())}; roots {text(sorted(roots))}; p range {text(p_range)}; rho range {text(rho_range)}",
        holds=interval_ok and ranges_ok,
        method="symbolic",
        evidence=(
            f"det of (7) factorises as {text(qaxis_det())}: parallel singularities at chi = {text(sorted(roots))}, "
            f"serial one at chi -> +-oo (p -> {text(serial)}); the interval between the roots containing chi = 0 "
            "(the isotropic point) is (-1/2, 1), mapped by p(chi), rho(chi) onto the printed ranges"
        ),
    )
    dp, drho = (sp.factor(sp.diff(e, chi)) for e in (p_of_chi, rho_of_chi))
    where_dp = sp.solve_univariate_inequality(dp < 0, chi, relational=False)
    where_drho = sp.solve_univariate_inequality(drho < 0, chi, relational=False)
    interval = sp.Interval.open(lo, hi)
    yield verdict_from(
        "eq7-monotone",
        SECTION_Q,
        "p(chi) and rho(chi) decrease monotonically on the singularity-free interval",
        "the relation between p, rho and chi is monotonously decreasing within chi in (-0.5, 1)",
        f"dp/dchi = {text(dp)}; drho/dchi = {text(drho)}",
        holds=interval.is_subset(where_dp) and interval.is_subset(where_drho),
        method="symbolic",
        evidence=(
            f"dp/dchi < 0 on {text(where_dp)} and drho/dchi < 0 on {text(where_drho)} "
            "(sympy.solve_univariate_inequality), both containing (-1/2, 1); rho(chi) turns at chi = -1/2"
        ),
    )
    printed_chi_of_rho = qaxis_chi_of_rho()
    proved = _inverse_proof(rho_of_chi, printed_chi_of_rho)
    check = proved or check_equal(rho_of_chi.subs(chi, printed_chi_of_rho), r, {r: (sp.Rational(1, 10), sp.Rational(6, 5)), L: (1, 1)})
    yield verdict_from(
        "eq7-inverse",
        SECTION_Q,
        "Inverse parametrisation chi(rho) along the Q-axis",
        "chi = -p/sqrt(L^2 - 2p^2) (in terms of p)",
        f"chi(rho) = {text(printed_chi_of_rho)}",
        holds=check.equal,
        method=check.method,
        evidence=(
            "root of rho(chi)^2 = rho^2 with chi(L) = 0, rationalised by its conjugate so that it stays regular at "
            "rho = L/sqrt(2); rho(chi(rho)) = rho: " + check.evidence
        ),
    )


def _inverse_proof(rho_of_chi: sp.Expr, chi_of_rho: sp.Expr) -> Check | None:
    """rho(chi(rho)) = rho for 0 < rho < sqrt(3/2) L, symbolically: with s = sqrt(3L^2 - 2rho^2) > 0, the square
    identity rho(chi)^2 = rho^2 is a polynomial one modulo s^2 = 3L^2 - 2rho^2, and 1 - chi(rho) > 0 makes
    rho(chi) = L(1 - chi)/sqrt(1 + 2chi^2) the positive root. None if either step does not close."""
    s = sp.Symbol("s", positive=True)
    c = chi_of_rho.subs(sp.sqrt(3 * L**2 - 2 * r**2), s)
    square = sp.numer(sp.together(rho_of_chi.subs(chi, c) ** 2 - r**2))
    margin = sp.factor(1 - c)
    if sp.rem(sp.expand(square), s**2 - (3 * L**2 - 2 * r**2), s) != 0 or not margin.is_positive or not (rho_of_chi.subs(chi, c) / (1 - c)).is_positive:
        return None
    return Check(
        True,
        "symbolic",
        f"rho(chi(rho))^2 - rho^2 reduces to 0 modulo s^2 = 3L^2 - 2rho^2 (s = sqrt(3L^2 - 2rho^2)), and 1 - chi(rho) = {text(margin)} > 0, "
        "so rho(chi(rho)) = rho",
    )


def _table1() -> Claim:
    _, p_of_chi, rho_of_chi = qaxis_parametrisation()
    unit = {L: 1}
    det_inv = qaxis_det()
    rows, wrong = [], []
    for name, (p_printed, rho_printed, chi_printed, detj_printed) in printed.TABLE1.items():
        if chi_printed.is_infinite:
            p_d, rho_d = (sp.limit(e.subs(unit), chi, chi_printed) for e in (p_of_chi, rho_of_chi))
            detj = sp.limit(1 / det_inv, chi, chi_printed)
        else:
            p_d, rho_d = (sp.simplify(e.subs(unit).subs(chi, chi_printed)) for e in (p_of_chi, rho_of_chi))
            d = det_inv.subs(chi, chi_printed)
            detj = sp.oo if d == 0 else 1 / d
        derived = (p_d, rho_d, chi_printed, detj)
        cells = ("p", "rho", "chi", "det J")
        for cell, a, b in zip(cells, (p_printed, rho_printed, chi_printed, detj_printed), derived):
            same = (a.is_infinite and b.is_infinite) if a.is_infinite else sp.simplify(a - b) == 0
            if not same:
                wrong.append(f"{name}: {cell} printed {text(a)}, derived {text(b)}")
        rows.append(f"{name}: p={text(p_d)}, rho={text(rho_d)}, chi={text(chi_printed)}, det J={text(detj)}")
    p3 = {P[i]: printed.TABLE1["P3"][0] for i in range(3)} | {RHO[i]: printed.TABLE1["P3"][1] for i in range(3)}
    p3_numerator = sp.simplify(sp.fraction(sp.factor(inverse_jacobian_det()))[0].subs(p3).subs(L, 1))
    p3_radius = sp.simplify(3 * printed.TABLE1["P3"][0] ** 2)
    return verdict_from(
        "table1",
        SECTION_Q,
        "Table 1: specific points P1, O, P2, P3, P4 of the Q-axis (L = 1)",
        "; ".join(f"{k}: p={text(v[0])}, rho={text(v[1])}, chi={text(v[2])}, det J={text(v[3])}" for k, v in printed.TABLE1.items()),
        "; ".join(rows),
        holds=not wrong,
        method="symbolic",
        evidence=(
            "p and rho from the derived chi parametrisation at the printed chi (limits at chi = -oo), "
            f"det J = 1/det J^-1 with det J^-1 = {text(det_inv)}, the determinant of the derived (5) along the Q-axis "
            "(not of the printed (7)). Mismatches: "
            + ("; ".join(wrong) or "none")
            + f". At P3, |p|^2 = {text(p3_radius)} (P3 is where the Q-axis meets the sphere |p| = L) and the numerator "
            f"of the derived (6) is {text(p3_numerator)} != 0 (assembly mode m = +1, not on the parallel singularity)"
        ),
        corrected="; ".join(wrong) + f" (P3 is no singularity of the model of eq. (1): det J^-1 = {text(sp.simplify(det_inv.subs(chi, -1)))})",
    )


def module() -> Module:
    chi_of_p, p_of_chi, rho_of_chi = qaxis_parametrisation()
    point = (px, py, pz, rx, ry, rz)
    names = ("px", "py", "pz", "rx", "ry", "rz")
    pose = ("x coordinate of the tool point p", "y coordinate of p", "z coordinate of p", "joint value rho_x (eq. 3)", "joint value rho_y", "joint value rho_z")
    programs = (inverse_jacobian_program(), jacobian_program())
    on_axis = ("Q-axis parameter chi", "link length")
    return Module(
        name="jacobian",
        source="jacobian",
        doc="The inverse Jacobian (5), its determinant (6) and the Q-axis parametrisation of Section 3.2, plain and checked.",
        constants=(
            (
                "QAXIS_SINGULAR_CHI",
                repr(tuple(float(c) for c in qaxis_singular_chi())),
                f"{text(qaxis_singular_chi())}: the parallel singularities P2, P1 of the Q-axis, roots of det J^-1(chi) "
                "(eq7-interval); the Q-axis is regular between them",
            ),
        ),
        functions=(
            Function(
                "inverse_jacobian",
                point,
                inverse_jacobian(),
                "J^-1 = d rho / d p at the tool point p with joint values rho, eq. (5); shape (..., 3, 3).",
                names,
                pose,
                "J^-1, an array (..., 3, 3) (unchecked: infinite on the serial singularity)",
            ),
            Function(
                "inverse_jacobian_det",
                point,
                inverse_jacobian_det(),
                "det(J^-1), eq. (6): 0 on the parallel singularity, infinite on the serial one.",
                names,
                pose,
                "det J^-1 (unchecked)",
            ),
            Function(
                "parallel_singularity_numerator",
                point,
                numerator(),
                "Numerator of eq. (6), rx ry rz (px/rx + py/ry + pz/rz - 1): its sign is the\n"
                "assembly mode m of eq. (4), its zero the parallel singularity.",
                names,
                pose,
                "the numerator, a cubic in the pose",
            ),
            Function(
                "jacobian",
                point,
                jacobian(),
                "J = (J^-1)^-1 (adjugate over determinant of eq. (5)); shape (..., 3, 3).",
                names,
                pose,
                "J, an array (..., 3, 3) (unchecked: infinite on the parallel singularity)",
            ),
            Function("qaxis_p_from_chi", (chi, L), p_of_chi, "Q-axis coordinate p(chi), Section 3.2.", ("chi", "L"), on_axis, "p, of the point (p, p, p)"),
            Function("qaxis_rho_from_chi", (chi, L), rho_of_chi, "Q-axis joint value rho(chi), Section 3.2.", ("chi", "L"), on_axis, "rho, of (rho, rho, rho)"),
            Function("qaxis_chi_from_p", (q, L), chi_of_p, "chi(p) = -p/sqrt(L^2 - 2p^2), eq. (7).", ("p", "L"), ("the coordinate p of (p, p, p)", "L"), "chi"),
            Function(
                "qaxis_chi_from_rho",
                (r, L),
                qaxis_chi_of_rho(),
                "chi(rho) on the branch through the isotropic point (chi(L) = 0), Section 3.2.",
                ("rho", "L"),
                ("the common joint value rho of a Q-axis point", "link length"),
                "chi",
            ),
        ),
        parameters=PARAMETERS,
        programs=programs,
        imports=checks.imports(programs),
    )

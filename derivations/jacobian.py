"""Section 3: the inverse Jacobian (5) by implicit differentiation of (1), its determinant (6),
the singularity conditions, the Q-axis form (7) with its chi parametrisation, and Table 1.
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import cache

import sympy as sp

from . import kinematics, printed
from .claims import Check, Claim, check_equal, compare, text, verdict_from
from .codegen import Function, Module
from .model import RHO, L, P, chi, constraint_equations, px, py, pz, rx, ry, rz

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
    numerator = sp.factor(sp.fraction(sp.factor(inverse_jacobian_det()))[0])
    return Module(
        name="jacobian",
        source="jacobian",
        doc="The inverse Jacobian (5), its determinant (6) and the Q-axis parametrisation of Section 3.2.",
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
            ),
            Function(
                "inverse_jacobian_det",
                point,
                inverse_jacobian_det(),
                "det(J^-1), eq. (6): 0 on the parallel singularity, infinite on the serial one.",
                names,
            ),
            Function(
                "parallel_singularity_numerator",
                point,
                numerator,
                "Numerator of eq. (6), rx ry rz (px/rx + py/ry + pz/rz - 1): its sign is the\n"
                "assembly mode m of eq. (4), its zero the parallel singularity.",
                names,
            ),
            Function(
                "jacobian",
                point,
                jacobian(),
                "J = (J^-1)^-1 (adjugate over determinant of eq. (5)); shape (..., 3, 3).",
                names,
            ),
            Function("qaxis_p_from_chi", (chi, L), p_of_chi, "Q-axis coordinate p(chi), Section 3.2.", ("chi", "L")),
            Function("qaxis_rho_from_chi", (chi, L), rho_of_chi, "Q-axis joint value rho(chi), Section 3.2.", ("chi", "L")),
            Function("qaxis_chi_from_p", (q, L), chi_of_p, "chi(p) = -p/sqrt(L^2 - 2p^2), eq. (7).", ("p", "L")),
            Function(
                "qaxis_chi_from_rho",
                (r, L),
                qaxis_chi_of_rho(),
                "chi(rho) on the branch through the isotropic point (chi(L) = 0), Section 3.2.",
                ("rho", "L"),
            ),
        ),
    )

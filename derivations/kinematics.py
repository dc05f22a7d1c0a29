"""Section 2: inverse kinematics (3), feasible branch under (2), direct kinematics (4), region R_L.

Everything is derived from eq. (1) (`model.constraint_equations`) and then compared with
the printed forms in `printed`.
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import cache

import sympy as sp

from . import checks, printed
from .checks import BIG, INVALID_INPUT, OUTSIDE_WORKSPACE, PARALLEL_SINGULARITY, SERIAL_SINGULARITY, SMALL, TOL, finite
from .claims import Claim, check_equal, compare, text, verdict_from
from .codegen import Arg, Compensated, ExponentScale, Function, Let, Module, Out, Program, Require
from .model import RHO, L, P, constraint_equations, plain, px, py, pz, rx, ry, rz

SECTION_IK = "2.2"
SECTION_DK = "2.3"
S = (printed.sx, printed.sy, printed.sz)
m, t = printed.m, printed.t


@cache
def inverse_kinematics() -> sp.Matrix:
    """eq. (3): rho_i = p_i + s_i sqrt(L^2 - p_j^2 - p_k^2), solved from row i of eq. (1)."""
    rows = []
    for i, eq in enumerate(constraint_equations()):
        r = sp.Symbol("r", real=True)
        a, b = sp.solve(eq.subs(RHO[i], r), r)  # eq. (1) is quadratic in rho_i
        centre, half_squared = sp.simplify((a + b) / 2), sp.expand(((a - b) / 2) ** 2)
        rows.append(centre + S[i] * sp.sqrt(half_squared))
    return sp.Matrix(rows)


@cache
def radicands() -> sp.Matrix:
    """The radicands L^2 - p_j^2 - p_k^2 of (3), read off the derived rows: the cylinders C_L are where they are
    >= 0, their surfaces (a bar orthogonal to its axis) the serial singularity."""
    return sp.Matrix([next(a.base for a in row.atoms(sp.Pow) if a.exp == sp.Rational(1, 2)) for row in inverse_kinematics()])


@cache
def sphere_margin() -> sp.Expr:
    """A radicand of (3) minus the square of its own coordinate, the same for x, y, z: positive inside the sphere
    |p| = L of Section 3.1, on which the branch s = +1 gives rho_i = p_i + |p_i|."""
    margins = {sp.expand(radicands()[i] - P[i] ** 2) for i in range(3)}
    if len(margins) != 1:
        raise ArithmeticError("the radicands of (3) do not differ by the squared coordinates alone")
    return margins.pop()


@cache
def quadratic_in_t() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """eq. (4): A, B, C of A t^2 + B t + C = 0, from substituting (4) into row x of (1)."""
    residual = constraint_equations(direct_kinematics_in_t())[0] * (rx * ry * rz) ** 2
    coeffs = sp.Poly(sp.expand(residual), t).all_coeffs()
    return tuple(sp.factor(c) for c in coeffs)


@cache
def direct_kinematics_in_t() -> sp.Matrix:
    """eq. (4): p_i = rho_i/2 + t/rho_i with t = p_i rho_i - rho_i^2/2 common to the three legs.

    Row i minus row j of (1) is -2 (t_i - t_j) with t_i = p_i rho_i - rho_i^2/2, so the
    differences vanish exactly when the t_i agree; solving t = t_i for p_i gives (4).
    """
    return sp.Matrix([sp.solve(sp.Eq(t, P[i] * RHO[i] - RHO[i] ** 2 / 2), P[i])[0] for i in range(3)])


@cache
def t_roots() -> sp.Expr:
    """The two roots of A t^2 + B t + C = 0, as one expression in the index m = +-1."""
    A, B, C = quadratic_in_t()
    return (-B + m * sp.sqrt(discriminant())) / (2 * A)


@cache
def discriminant() -> sp.Expr:
    A, B, C = quadratic_in_t()
    return sp.factor(B**2 - 4 * A * C)


@cache
def direct_kinematics() -> sp.Matrix:
    """eq. (4) with t = (-B + m sqrt(B^2 - 4AC)) / (2A)."""
    return direct_kinematics_in_t().subs(t, t_roots())


@cache
def existence_margin() -> sp.Expr:
    """(B^2 - 4AC) / B^2: non-negative exactly on the region R_L of Section 2.3."""
    A, B, C = quadratic_in_t()
    return sp.simplify(discriminant() / B**2)


@cache
def serial_margins() -> tuple[sp.Expr, ...]:
    """The radicands of eq. (3) over L^2, 1 - (p_j^2 + p_k^2)/L^2: on eq. (1) the squared cosine of the angle
    between bar i and its axis, (p_i - rho_i)^2/|p - rho_i e_i|^2 (0 on the serial singularity, negative
    outside the cylinder of leg i)."""
    ik = inverse_kinematics()
    return tuple(sp.expand(((ik[i] - P[i]) ** 2).subs(S[i] ** 2, 1) / L**2) for i in range(3))


# --- the checked programs: eqs. (3) and (4) for the numpy and C targets ----------------------------

UNIT = sp.symbols("ux uy uz")  # p / L: eq. (3) is homogeneous, solved at L = 1 and scaled back
MARGIN = sp.symbols("mx my mz")  # serial_margins() at the unit point
SCALE = sp.Symbol("scale")  # 2^-e with L = f 2^e: scaled lengths are exact and near 1
JOINT = sp.symbols("jx jy jz")  # rho * scale
LENGTH = sp.Symbol("length")  # L * scale
DISC = sp.Symbol("disc")  # (B^2 - 4AC)/B of eq. (4)
ROOT, TSUM, TVAL, DET = sp.symbols("root T t det")
POINT = sp.symbols("ax ay az")  # p * scale


@cache
def discriminant_over_b() -> sp.Expr:
    """(B^2 - 4AC)/B of eq. (4) in the joint values squared a_i = rho_i^2: e3 - e2 (e1 - 4 L^2), the e_k their
    elementary symmetric functions; a polynomial, so that it can be evaluated compensated (B = e3 > 0)."""
    a = [r**2 for r in RHO]
    e1, e2, e3 = sum(a), a[0] * a[1] + a[0] * a[2] + a[1] * a[2], a[0] * a[1] * a[2]
    return e3 - e2 * (e1 - 4 * L**2)


def _scaled(e: sp.Expr) -> sp.Expr:
    return e.xreplace(dict(zip(RHO, JOINT)) | {L: LENGTH})


def ik_program() -> Program:
    """Eq. (3) with the checks of the runtime: finite input, C_L (outside below -tolerance), serial singularity."""
    unit = dict(zip(P, UNIT)) | {L: 1}
    margins = tuple(e.subs(unit) for e in serial_margins())
    X, Lp = tuple(plain(s) for s in P), plain(L)
    return Program(
        name="checked_inverse_kinematics",
        c_name="orthoglide_inverse_kinematics",
        doc="Joint values rho of the tool point p, eq. (3), checked; in C on the branch s = (+1, +1, +1).",
        inputs=(
            Arg("p", X, "tool point (px, py, pz), in the unit of L"),
            Arg("L", (Lp,), "link length, 0 < L <= MAX_LENGTH"),
            Arg("s", S, "configuration indices, +1 or -1 each"),
        ),
        outputs=(Out("rho", tuple(Lp * (UNIT[i] + S[i] * sp.sqrt(MARGIN[i])) for i in range(3)), ("rho_x", "rho_y", "rho_z"), "joint values"),),
        steps=(
            Require(finite(*X, Lp) & (Lp > 0) & (Lp <= BIG), INVALID_INPUT, "p finite, 0 < L <= MAX_LENGTH"),
            Let(tuple(zip(UNIT, (x / Lp for x in X))), "eq. (3) is homogeneous: solved at the unit point p / L"),
            Let(tuple(zip(MARGIN, margins)), "eq. (3): the radicands over L^2, cos^2 of the angle between each bar and its axis"),
            Require(sp.And(*(mi >= -TOL for mi in MARGIN)), OUTSIDE_WORKSPACE, "eq. (3): p inside the cylinders C_L, every radicand over L^2 >= -tolerance"),
            Require(sp.And(*(mi > TOL for mi in MARGIN)), SERIAL_SINGULARITY, "eq. (3): every radicand over L^2 > tolerance, no bar orthogonal to its axis"),
        ),
        fixed=tuple((si, sp.Integer(1)) for si in S),
    )


def dk_program() -> Program:
    """Eq. (4) with the checks of the runtime: joint values in (0, 2L], R_L (a compensated discriminant),
    the parallel singularity (|det J^-1| at the solution, a quantity linear in the distance to it)."""
    R, Lp = tuple(plain(s) for s in RHO), plain(L)
    joints = tuple(p * SCALE for p in R)
    inside = sp.And(*(r > 0 for r in R), *(r <= 2 * Lp for r in R), *(r >= SMALL * Lp for r in R))
    t_scaled = (m * ROOT - 1) / (2 * TSUM)
    return Program(
        name="checked_direct_kinematics",
        c_name="orthoglide_direct_kinematics",
        doc="Tool point p of the joint values rho, eq. (4), checked; in C in the assembly mode m = -1 of the isotropic point.",
        inputs=(
            Arg("rho", R, "joint values (rho_x, rho_y, rho_z), SMALLEST_JOINT L <= rho_i <= 2L (eq. 2)"),
            Arg("L", (Lp,), "link length, 0 < L <= MAX_LENGTH"),
            Arg("m", (m,), "assembly mode, -1 (below the plane through the joint centres) or +1"),
        ),
        outputs=(Out("p", tuple(a / SCALE for a in POINT), ("px", "py", "pz"), "tool point"),),
        steps=(
            Require(finite(*R, Lp) & (Lp > 0) & (Lp <= BIG), INVALID_INPUT, "rho finite, 0 < L <= MAX_LENGTH"),
            Require(inside, INVALID_INPUT, "eq. (2): SMALLEST_JOINT L <= rho_i <= 2L"),
            Let(((SCALE, ExponentScale(Lp)), *zip(JOINT, joints), (LENGTH, Lp * SCALE)), "lengths scaled by a power of two: exact, L in [1/2, 1)"),
            Compensated(DISC, _scaled(discriminant_over_b()), "eq. (4): (B^2 - 4AC)/B = e3 - e2 (e1 - 4 L^2) in the a_i = rho_i^2"),
            Require(DISC >= 0, OUTSIDE_WORKSPACE, "eq. (4): rho in the region R_L, B^2 >= 4AC"),
            Let(
                (
                    (ROOT, sp.sqrt(DISC) / (JOINT[0] * JOINT[1] * JOINT[2])),
                    (TSUM, sum(1 / j**2 for j in JOINT)),
                    (TVAL, t_scaled),
                    *((POINT[i], JOINT[i] / 2 + TVAL / JOINT[i]) for i in range(3)),
                ),
                "eq. (4): t = (-B + m sqrt(B^2 - 4AC))/(2A) = (m root - 1)/(2T), root = sqrt(B^2 - 4AC)/B, T = A/B",
            ),
            Let(
                ((DET, m * JOINT[0] * JOINT[1] * JOINT[2] * ROOT / (2 * sp.prod(POINT[i] - JOINT[i] for i in range(3)))),),
                "eq. (6) at the solution: det J^-1 = m rho_x rho_y rho_z root / (2 prod(p_i - rho_i)), by eq4-index-m",
            ),
            Require(sp.Abs(DET) > TOL, PARALLEL_SINGULARITY, "eq. (6): |det J^-1| at the solution > tolerance"),
        ),
        fixed=((m, sp.Integer(-1)),),
    )


def _program_claims() -> Iterator[Claim]:
    ik = inverse_kinematics()
    unit_ik = [L * (P[i] / L + S[i] * sp.sqrt(serial_margins()[i].subs(L, 1).subs(dict(zip(P, P / L))))) for i in range(3)]
    ik_ok = all(sp.simplify(a - b) == 0 for a, b in zip(unit_ik, ik))
    cosines = [sp.simplify(serial_margins()[i] - (ik[i] - P[i]) ** 2 / L**2) for i in range(3)]
    yield verdict_from(
        "eq3-checked",
        SECTION_IK,
        "The checked inverse kinematics: rho = L (u + s sqrt(m)), u = p/L, m_i the radicand of (3) over L^2",
        "(the printed (3))",
        f"m = {text(list(serial_margins()))}; L (u_i + s_i sqrt(m_i)) = (3): {ik_ok}",
        holds=ik_ok and all(c.subs(S[0] ** 2, 1).subs(S[1] ** 2, 1).subs(S[2] ** 2, 1) == 0 for c in cosines),
        method="symbolic",
        evidence=(
            "the generated checked_inverse_kinematics and the C target compute (3) at the unit point and scale by L; "
            "m_i = (rho_i - p_i)^2/L^2 = (p_i - rho_i)^2/|p - rho_i e_i|^2 on eq. (1), the squared cosine of the angle "
            "between bar i and its axis: the serial singularity is m_i = 0 and the cylinder C_L of leg i is m_i >= 0"
        ),
    )
    A, B, C = quadratic_in_t()
    margin_ok = sp.simplify(discriminant_over_b() / B - existence_margin()) == 0 and sp.expand(B - sp.prod(r**2 for r in RHO)) == 0
    root = sp.sqrt(existence_margin())
    near_rho0 = {r: (sp.Rational(9, 10), sp.Rational(11, 10)) for r in RHO} | {L: (1, 1)}  # a numeric fallback's domain, around the isotropic point
    t_check = check_equal(t_roots(), (m * root - 1) / (2 * (A / B)), near_rho0)
    p = direct_kinematics()
    numerator = rx * ry * rz * (sum(p[i] / RHO[i] for i in range(3)) - 1)
    det_check = check_equal(numerator, m * rx * ry * rz * root / 2, near_rho0)
    yield verdict_from(
        "eq4-checked",
        SECTION_DK,
        "The checked direct kinematics: R_L by a compensated polynomial, the refusal zone on |det J^-1| (linear in the distance)",
        "(the printed (4) and the region R_L)",
        "(B^2 - 4AC)/B = e3 - e2 (e1 - 4L^2), a_i = rho_i^2; t = (m root - 1)/(2T) with root = sqrt(B^2 - 4AC)/B, T = A/B = sum rho_i^-2; "
        "det J^-1 at the solution = m rho_x rho_y rho_z root / (2 prod(p_i - rho_i))",
        holds=margin_ok and t_check.equal and det_check.equal and sp.simplify(A / B - sum(1 / r**2 for r in RHO)) == 0,
        method="symbolic" if margin_ok and t_check.method == det_check.method == "symbolic" else "numeric",
        evidence=(
            f"(B^2 - 4AC)/B from the derived A, B, C equals e3 - e2 (e1 - 4 L^2) ({margin_ok}), B = (rx ry rz)^2 > 0. "
            "The generated checked_direct_kinematics and the C target scale rho and L by a power of two (exactly), evaluate this "
            "polynomial in double-double arithmetic (so that its sign, R_L, and its square root are right to a few units in "
            "the last place for the given doubles, however close to the border), then t and p by (4). The parallel singularity "
            "is refused where |det J^-1| <= tolerance, det J^-1 = rx ry rz (px/rx + py/ry + pz/rz - 1)/prod(p_i - rho_i) and "
            "px/rx + py/ry + pz/rz - 1 = m root/2 on the solution (eq4-index-m): t: " + t_check.evidence + "; numerator: " + det_check.evidence
        ),
    )


def _model_claims() -> Iterator[Claim]:
    zero = {px: 0, py: 0, pz: 0}
    solutions = [sp.simplify(inverse_kinematics()[i].subs(zero)) for i in range(3)]
    branches = sorted({tuple(e.subs(dict(zip(S, signs))) for e in solutions) for signs in _signs()})
    feasible = [b for b in branches if all(0 < v <= 2 * L for v in b)]
    residual = constraint_equations(sp.zeros(3, 1), sp.Matrix([L, L, L]))
    yield verdict_from(
        "eq1",
        "2.1",
        "Zero position: p0 = (0,0,0) corresponds to rho0 = (L,L,L)",
        "p0 = (0, 0, 0) corresponds to rho0 = (L, L, L); eight solutions (+-L, +-L, +-L), one feasible",
        f"eq. (1) at (p0, rho0): {text(list(residual))}; solutions at p0: {text(branches)}; feasible under (2): {text(feasible)}",
        holds=all(e == 0 for e in residual) and len(branches) == 8 and feasible == [(L, L, L)],
        method="symbolic",
        evidence="eq. (1) evaluated at p0, rho0; the eight branches of the derived (3) at p0, filtered by 0 < rho <= 2L",
    )
    # (2): the upper bound 2L is implied by (1): rho_i - p_i = s_i sqrt(...) with |rho_i - p_i| <= L and |p_i| <= L.
    bound = sp.simplify(sp.expand((inverse_kinematics()[0] - px) ** 2).subs(S[0] ** 2, 1) - (L**2 - py**2 - pz**2))
    yield verdict_from(
        "eq2",
        "2.1",
        "Joint limits 0 < rho <= 2L: the upper bound is implied by (1)",
        "0 < rho_x, rho_y, rho_z <= 2L; the upper bound is implicit",
        "(rho_i - p_i)^2 = L^2 - p_j^2 - p_k^2 <= L^2 and p_i^2 <= L^2, so rho_i <= |p_i| + L <= 2L",
        holds=bound == 0,
        method="symbolic",
        evidence=(
            "row i of (1) gives (rho_i - p_i)^2 = L^2 - p_j^2 - p_k^2 (checked on the derived (3): difference "
            f"{text(bound)}), hence |rho_i - p_i| <= L; it also gives p_j^2 + p_k^2 <= L^2 for every pair, so |p_i| <= L "
            "and rho_i <= 2L, with equality only at p = (L, 0, 0)-type points. The lower bound is a design choice"
        ),
    )


def _signs() -> Iterator[tuple[int, int, int]]:
    for a in (1, -1):
        for b in (1, -1):
            for c in (1, -1):
                yield (a, b, c)


def _ik_claims() -> Iterator[Claim]:
    derived = inverse_kinematics()
    yield compare(
        "eq3",
        SECTION_IK,
        "Inverse kinematics: the eight branches s in {+1,-1}^3",
        printed.EQ3,
        derived,
        derivation="each row of eq. (1) solved for its joint variable by sympy.solve (two roots, centre +- half-difference)",
    )
    # Feasible branch inside S_L: Vieta on row x of (1) as a quadratic in rho_x.
    poly = sp.Poly(sp.expand(constraint_equations()[0]), rx)
    lead, lin, const = poly.all_coeffs()
    product, total = sp.factor(const / lead), sp.factor(-lin / lead)
    holds = sp.simplify(product - (px**2 + py**2 + pz**2 - L**2)) == 0 and sp.simplify(total - 2 * px) == 0
    yield verdict_from(
        "eq3-branch",
        SECTION_IK,
        "Inside the sphere S_L only s = (+1,+1,+1) meets the joint limits (2); in G_L all eight do",
        "a single solution (s = +1) inside S_L; eight solutions inside G_L",
        "rho_x^+ rho_x^- = |p|^2 - L^2 and rho_x^+ + rho_x^- = 2 p_x",
        holds=holds,
        method="symbolic",
        evidence=(
            f"Vieta on row x of eq. (1) in rho_x: product of roots = {text(product)}, sum = {text(total)}. "
            "Inside S_L the product is negative, so the s = -1 root is negative and violates 0 < rho; the s = +1 "
            "root is positive and at most p_x + L <= 2L. In G_L (|p| > L, p > 0) the product and the sum are "
            "positive, so both roots are positive (and <= 2L): 2^3 = 8 feasible solutions. Same for y, z by symmetry"
        ),
    )


def _dk_claims() -> Iterator[Claim]:
    eqs = constraint_equations(direct_kinematics_in_t())
    differences = [sp.simplify(eqs[0] - eqs[1]), sp.simplify(eqs[0] - eqs[2])]
    yield compare(
        "eq4",
        SECTION_DK,
        "Direct kinematics through the auxiliary variable t",
        printed.EQ4,
        direct_kinematics_in_t(),
        derivation=(
            "row i - row j of (1) equals -2 (t_i - t_j), t_i = p_i rho_i - rho_i^2/2, so t is common; solving for p_i; "
            f"substituted back, the differences of (1) are {text(differences)}"
        ),
    )
    A, B, C = quadratic_in_t()
    yield compare(
        "eq4-quadratic",
        SECTION_DK,
        "Coefficients A, B, C of A t^2 + B t + C = 0",
        sp.Matrix([printed.EQ4_A, printed.EQ4_B, printed.EQ4_C]),
        sp.Matrix([A, B, C]),
        derivation="(4) substituted into row x of (1), multiplied by (rx ry rz)^2, coefficients of sympy.Poly in t",
    )
    yield compare(
        "eq4-roots",
        SECTION_DK,
        "The two roots t = (-B + m sqrt(B^2 - 4AC)) / (2A), m = +-1",
        printed.EQ4_T,
        t_roots(),
        derivation="quadratic formula on the derived A, B, C",
    )
    index = sp.simplify(printed.EQ4_M.subs(dict(zip(P, direct_kinematics()))))
    side = m * sp.sqrt(discriminant()) / (2 * B)
    check = check_equal(index, side)
    yield verdict_from(
        "eq4-index-m",
        SECTION_DK,
        "The configuration index m = sgn(px/rx + py/ry + pz/rz - 1)",
        "m = sgn(px/rx + py/ry + pz/rz - 1)",
        f"px/rx + py/ry + pz/rz - 1 = {text(side)} on the solution with index m",
        holds=check.equal,
        method=check.method,
        evidence=(
            "the left side evaluated on the derived solution with index m equals m sqrt(B^2-4AC)/(2B), whose sign is m "
            "since B > 0; so m is the side of the plane x/rx + y/ry + z/rz = 1 through the joint centres. "
            + check.evidence
        ),
    )
    yield compare(
        "eq4-region",
        SECTION_DK,
        "Existence region R_L: (rx^2+ry^2+rz^2-4L^2)(rx^-2+ry^-2+rz^-2) <= 1",
        1 - printed.EQ4_REGION,
        existence_margin(),
        derivation="(B^2 - 4AC)/B^2 from the derived coefficients; B^2 > 0, so B^2 >= 4AC iff the printed inequality holds",
    )


def claims() -> list[Claim]:
    return [*_model_claims(), *_ik_claims(), *_dk_claims(), *_program_claims()]


def module() -> Module:
    sx, sy, sz = S
    point = ("x coordinate of the tool point p", "y coordinate of p", "z coordinate of p")
    joints = ("joint value rho_x", "joint value rho_y", "joint value rho_z")
    programs = (ik_program(), dk_program())
    return Module(
        name="kinematics",
        source="kinematics",
        doc="Inverse and direct kinematics of the Orthoglide, eqs. (3)-(4), derived from eq. (1), plain and checked.",
        functions=(
            Function(
                "inverse_kinematics",
                (px, py, pz, L, sx, sy, sz),
                tuple(inverse_kinematics()),
                "Joint values (rho_x, rho_y, rho_z) of the tool point p, eq. (3).\n\n"
                "s_x, s_y, s_z in {+1, -1} are the configuration indices; (+1, +1, +1) is the\n"
                "only branch meeting the joint limits (2) inside the sphere |p| < L.",
                arg_names=("px", "py", "pz", "L", "sx", "sy", "sz"),
                args_doc=(*point, "link length", "configuration index of leg x, +1 or -1", "of leg y", "of leg z"),
                returns="(rho_x, rho_y, rho_z): the joint values (NaN outside the cylinders C_L: unchecked)",
            ),
            Function(
                "sphere_margin",
                (px, py, pz, L),
                sphere_margin(),
                "L^2 - |p|^2: positive inside the sphere |p| = L of Section 3.1 (a radicand of eq. (3) minus\n"
                "the square of its own coordinate).",
                arg_names=("px", "py", "pz", "L"),
                args_doc=(*point, "link length"),
                returns="the margin L^2 - |p|^2, in squared units of L",
            ),
            Function(
                "direct_kinematics",
                (rx, ry, rz, L, m),
                tuple(direct_kinematics()),
                "Tool point (p_x, p_y, p_z) of the joint values rho, eq. (4).\n\n"
                "m = -1 is the assembly mode of the isotropic point (below the plane through the\n"
                "joint centres), m = +1 the other one.",
                arg_names=("rx", "ry", "rz", "L", "m"),
                args_doc=(*joints, "link length", "assembly mode, +1 or -1"),
                returns="(px, py, pz): the tool point (NaN outside the region R_L: unchecked)",
            ),
            Function(
                "direct_kinematics_margin",
                (rx, ry, rz, L),
                existence_margin(),
                "(B^2 - 4AC)/B^2 of eq. (4): >= 0 on the existence region R_L, 0 on the parallel singularity.",
                arg_names=("rx", "ry", "rz", "L"),
                args_doc=(*joints, "link length"),
                returns="the margin, quadratic in the distance to the border of R_L (negative outside)",
            ),
        ),
        programs=programs,
        imports=checks.imports(programs),
    )

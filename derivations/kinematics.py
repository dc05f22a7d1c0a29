"""Section 2: inverse kinematics (3), feasible branch under (2), direct kinematics (4), region R_L.

Everything is derived from eq. (1) (`model.constraint_equations`) and then compared with
the printed forms in `printed`.
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import cache

import sympy as sp

from . import printed
from .claims import Claim, check_equal, compare, text, verdict_from
from .codegen import Function, Module
from .model import RHO, L, P, constraint_equations, px, py, pz, rx, ry, rz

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
    return [*_model_claims(), *_ik_claims(), *_dk_claims()]


def module() -> Module:
    sx, sy, sz = S
    return Module(
        name="kinematics",
        source="kinematics",
        doc="Inverse and direct kinematics of the Orthoglide, eqs. (3)-(4), derived from eq. (1).",
        functions=(
            Function(
                "inverse_kinematics",
                (px, py, pz, L, sx, sy, sz),
                tuple(inverse_kinematics()),
                "Joint values (rho_x, rho_y, rho_z) of the tool point p, eq. (3).\n\n"
                "s_x, s_y, s_z in {+1, -1} are the configuration indices; (+1, +1, +1) is the\n"
                "only branch meeting the joint limits (2) inside the sphere |p| < L.",
                arg_names=("px", "py", "pz", "L", "sx", "sy", "sz"),
            ),
            Function(
                "inverse_kinematics_radicands",
                (px, py, pz, L),
                tuple(radicands()),
                "The radicands L^2 - p_j^2 - p_k^2 of eq. (3): >= 0 inside the cylinders C_L, 0 on the serial singularity.",
                arg_names=("px", "py", "pz", "L"),
            ),
            Function(
                "sphere_margin",
                (px, py, pz, L),
                sphere_margin(),
                "L^2 - |p|^2: positive inside the sphere |p| = L of Section 3.1 (a radicand of eq. (3) minus\n"
                "the square of its own coordinate).",
                arg_names=("px", "py", "pz", "L"),
            ),
            Function(
                "direct_kinematics",
                (rx, ry, rz, L, m),
                tuple(direct_kinematics()),
                "Tool point (p_x, p_y, p_z) of the joint values rho, eq. (4).\n\n"
                "m = -1 is the assembly mode of the isotropic point (below the plane through the\n"
                "joint centres), m = +1 the other one.",
                arg_names=("rx", "ry", "rz", "L", "m"),
            ),
            Function(
                "direct_kinematics_margin",
                (rx, ry, rz, L),
                existence_margin(),
                "(B^2 - 4AC)/B^2 of eq. (4): >= 0 on the existence region R_L, 0 on the parallel singularity.",
                arg_names=("rx", "ry", "rz", "L"),
            ),
        ),
    )

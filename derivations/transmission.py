"""Section 4.3: the velocity transmission factors, i.e. the singular values of J, in closed form.

For a fixed tool point the transmission factor lambda(p, e) = ||J^-1 e||^-1 of Section 4.3
ranges over [1/s_1, 1/s_3], s_1 >= s_2 >= s_3 the singular values of J^-1 (those of J are
their inverses). Here they come from the characteristic polynomial of

    M = J^-1 J^-T,    det(x I - M) = x^3 - c1 x^2 + c2 x - c3,

whose roots sigma_1 >= sigma_2 >= sigma_3 are s_k^2, with no per-point linear algebra.

Names: R = J^-1 of eq. (5) = I + (a_ij), a_ij = p_j u_i with the row scales
u_i = 1/(p_i - rho_i); c1 = ||R||_F^2, c2 = sum of the squared 2x2 minors of R,
c3 = (det R)^2 with det R from eq. (6); B = M - (c1/3) I the deviator, T2 = tr B^2,
T3 = tr B^3, W = T2 B^2 - T3 B - (T2^2/3) I and W2 = |W|_F^2; adj M = C C^T, C the
cofactor matrix of R (row i the cross product of the other two rows), the adjugate, whose
roots are sigma_1 sigma_2 >= sigma_1 sigma_3 >= sigma_2 sigma_3.

Accuracy, which decides the form of every formula below (eps = 2^-52):
  * the trigonometric solution takes cos 3theta from atan2(sqrt(W2), sqrt(T2) T3), and W2 =
    T2^4/6 - T2 T3^2 (T2/3 times the discriminant) is a sum of squares of entries of W:
    it stays accurate at (near-)double roots, where T2^3/2 - 3 T3^2 is lost to cancellation;
  * only the largest root sigma_1 = c1/3 + t cos(theta) is read from it (no cancellation);
  * sigma_2 sigma_3 = c3/sigma_1 with c3 from eq. (6) keeps the smallest root accurate as
    det J^-1 -> 0 (the parallel singularity);
  * sigma_2 - sigma_3 = sqrt(3) t sin(theta) has a rounding error of about eps sigma_1, fine
    unless sigma_1 >> sigma_2: near the serial singularity (a bar orthogonal to its axis,
    sigma_1 -> oo) and near P1 (all three bars parallel, sigma_2, sigma_3 -> 0). There
    sigma_1 sigma_2 is the largest root of adj M, read off its own trigonometric solution
    at its own scale: orthoglide_sym.workspace takes sigma_2 from it where sigma_1 > 10^3 sigma_2.
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import cache

import sympy as sp

from . import evidence as stored_evidence
from . import jacobian
from .claims import Claim, text, verdict_from
from .codegen import Function, Module
from .model import px, py, pz, rx, ry, rz

SECTION = "4.3"

# R = J^-1 (eq. 5): unit diagonal, off-diagonal a_ij.
a01, a02, a10, a12, a20, a21 = A = sp.symbols("a01 a02 a10 a12 a20 a21", real=True)
R = sp.Matrix([[1, a01, a02], [a10, 1, a12], [a20, a21, 1]])
ROW_SCALES = sp.symbols("ux uy uz", real=True)  # u_i = 1/(p_i - rho_i)
DET = sp.Symbol("d", real=True)  # det J^-1, eq. (6)

# Arguments of the later stages (each stage is one generated function).
trace, b0, b1, b2, e01, e02, e12 = SPLIT = sp.symbols("c1 b0 b1 b2 m01 m02 m12", real=True)
t2, t3, w2, c3 = ROOT_INPUTS = sp.symbols("T2 T3 W2 c3", real=True)
sigma1, sigma2 = ROOTS = sp.symbols("sigma1 sigma2", real=True)
x = sp.Symbol("x")  # the variable of the characteristic polynomials


def _symmetric(d0: sp.Expr, d1: sp.Expr, d2: sp.Expr, f01: sp.Expr, f02: sp.Expr, f12: sp.Expr) -> sp.Matrix:
    return sp.Matrix([[d0, f01, f02], [f01, d1, f12], [f02, f12, d2]])


@cache
def row_scales() -> tuple[sp.Expr, ...]:
    """u_i = 1/(p_i - rho_i): row i of J^-1 (eq. 5) is u_i (p - rho_i e_i), the bar vector over its axial part."""
    return tuple(1 / (p - rho) for p, rho in ((px, rx), (py, ry), (pz, rz)))


@cache
def inverse_jacobian_entries() -> dict[sp.Symbol, sp.Expr]:
    """a_ij = p_j u_i, read off the derived eq. (5); raises if (5) does not have that structure."""
    P = (px, py, pz)
    entries = {a: P[j] * ROW_SCALES[i] for a, (i, j) in zip(A, ((0, 1), (0, 2), (1, 0), (1, 2), (2, 0), (2, 1)))}
    residual = R.xreplace(entries).xreplace(dict(zip(ROW_SCALES, row_scales()))) - jacobian.inverse_jacobian()
    if any(sp.cancel(e) != 0 for e in residual):
        raise ValueError("the derived inverse Jacobian (5) is not I + (p_j/(p_i - rho_i))")
    return entries


@cache
def gram() -> sp.Matrix:
    """M = R R^T, entries as polynomials in the a_ij."""
    return (R * R.T).applyfunc(sp.expand)


@cache
def cofactors() -> sp.Matrix:
    """C = cof(R): row i is the cross product of the other two rows of R (cyclically), entries 2x2 minors."""
    rows = [R.row(i) for i in range(3)]
    return sp.Matrix([list(rows[(i + 1) % 3].cross(rows[(i + 2) % 3])) for i in range(3)])


@cache
def adjugate() -> sp.Matrix:
    """adj M = adj(R^T) adj(R) = C C^T: dot products of the rows of C, kept unexpanded.

    Each entry stays a sum of products of 2x2 minors: expanded into monomials of the a_ij
    it would cancel catastrophically where R is nearly of rank 1 (next to P1).
    """
    C = cofactors()
    return sp.Matrix(3, 3, lambda i, j: sum(C[i, k] * C[j, k] for k in range(3)))


@cache
def invariants() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(c1, c2, c3) of det(x I - M) = x^3 - c1 x^2 + c2 x - c3, each free of cancellation.

    c1 = ||R||_F^2, c2 = ||C||_F^2 (the sum of the squared 2x2 minors of R, i.e. of the
    principal 2x2 minors of R R^T by Cauchy-Binet), c3 = (det R)^2.
    """
    return sum(e**2 for e in R), sum(e**2 for e in cofactors()), R.det() ** 2


@cache
def charpoly_residuals() -> dict[str, list[sp.Expr]]:
    """sympy's charpoly of M and of adj M minus the closed forms; all zero when they are right.

    det(x I - M) = x^3 - c1 x^2 + c2 x - c3 and det(x I - adj M) = x^3 - c2 x^2 + c1 c3 x - c3^2.
    """
    c1_, c2_, c3_ = invariants()
    expected = {"M": (1, -c1_, c2_, -c3_), "adj M": (1, -c2_, c1_ * c3_, -(c3_**2))}
    residuals = {}
    for name, matrix in (("M", gram()), ("adj M", adjugate())):
        coeffs = matrix.applyfunc(sp.expand).charpoly(x).all_coeffs()
        residuals[name] = [sp.expand(a - b) for a, b in zip(coeffs, expected[name])]
    residuals["C C^T - adjugate(M)"] = [sp.expand(e) for e in adjugate() - gram().adjugate()]
    return residuals


def _split(matrix: sp.Matrix, trace_: sp.Expr) -> tuple[sp.Expr, ...]:
    """(trace, b0, b1, b2, m01, m02, m12): matrix = (trace/3) I + B, B traceless."""
    return (trace_, *(matrix[i, i] - trace_ / 3 for i in range(3)), matrix[0, 1], matrix[0, 2], matrix[1, 2])


@cache
def gram_split() -> tuple[sp.Expr, ...]:
    """M split as (c1, B entries) in the a_ij; B's diagonal expanded, so the unit diagonal of R cancels exactly."""
    m = gram()
    c1_ = invariants()[0]
    return tuple(sp.expand(e) for e in _split(m, c1_))


@cache
def adjugate_split() -> tuple[sp.Expr, ...]:
    """adj M split as (c2, B' entries), in sums of products of the 2x2 minors of R (unexpanded)."""
    return _split(adjugate(), invariants()[1])


def _power_traces(b: sp.Matrix) -> tuple[sp.Matrix, sp.Expr, sp.Expr]:
    """(B^2, tr B^2, tr B^3) for a symmetric B."""
    b2 = b * b
    return b2, b2.trace(), sum(b[i, j] * b2[i, j] for i in range(3) for j in range(3))


def _w(b: sp.Matrix) -> sp.Matrix:
    """W = T2 B^2 - T3 B - (T2^2/3) I, whose squared norm T2^4/6 - T2 T3^2 is T2/3 times the discriminant."""
    b2, tr2, tr3 = _power_traces(b)
    return tr2 * b2 - tr3 * b - tr2**2 / 3 * sp.eye(3)


@cache
def deviator_invariants() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(T2, T3, W2) = (tr B^2, tr B^3, |W|_F^2) as polynomials in the entries of a deviator B."""
    b = _symmetric(*SPLIT[1:])
    _, tr2, tr3 = _power_traces(b)
    return tr2, tr3, sum(e**2 for e in _w(b))


@cache
def roots() -> tuple[sp.Expr, sp.Expr]:
    """(sigma_1, sigma_2): the two largest roots of x^3 - c1 x^2 + c2 x - c3, from (c1, T2, T3, W2, c3).

    With t = sqrt(2 T2/3) the roots are c1/3 + t cos(theta + 2 pi k/3), k = 0, -1, +1, where
    3 theta = atan2(sqrt(W2), sqrt(T2) T3) in [0, pi]; cos(theta) = sqrt(1 - sin^2 theta) since
    theta <= pi/3. sigma_2 = (g + sqrt(g^2 + 4 P))/2 from the gap g = sigma_2 - sigma_3 =
    sqrt(3) t sin(theta) and the product P = sigma_2 sigma_3 = c3/sigma_1 (Vieta).
    """
    theta = sp.atan2(sp.sqrt(w2), sp.sqrt(t2) * t3) / 3
    t = sp.sqrt(2 * t2 / 3)
    sine = sp.sin(theta)
    largest = trace / 3 + t * sp.sqrt(1 - sine**2)
    gap = sp.sqrt(3) * t * sine
    return largest, (gap + sp.sqrt(gap**2 + 4 * c3 / largest)) / 2


@cache
def factors() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(lambda_min, lambda_mid, lambda_max) = sigma^(-1/2) of the roots, with sigma_3 = c3/(sigma_1 sigma_2)."""
    return 1 / sp.sqrt(sigma1), 1 / sp.sqrt(sigma2), sp.sqrt(sigma1 * sigma2 / c3)


def _root_checks() -> list[tuple[str, bool]]:
    """Each identity the root formulas rest on, with its outcome (an expansion to zero)."""
    d0, d1, f01, f02, f12 = sp.symbols("d0 d1 f01 f02 f12", real=True)
    b = _symmetric(d0, d1, -d0 - d1, f01, f02, f12)  # traceless symmetric
    _, tr2, tr3 = _power_traces(b)
    t2_, cos_theta = sp.symbols("T2 c", positive=True)
    t = sp.sqrt(2 * t2_ / 3)
    depressed = b.charpoly(x).as_expr() - (x**3 - tr2 / 2 * x - tr3 / 3)
    # x = t cos(theta) solves x^3 - (T2/2) x - T3/3 = 0 when T3/3 = (t^3/4) cos(3 theta).
    chebyshev = (t * cos_theta) ** 3 - t2_ / 2 * t * cos_theta - t**3 / 4 * (4 * cos_theta**3 - 3 * cos_theta)
    norm_w = sum(e**2 for e in _w(b)) - (tr2**4 / 6 - tr2 * tr3**2)
    m = _symmetric(*sp.symbols("n00 n11 n22 n01 n02 n12", real=True))
    _, mtr2, mtr3 = _power_traces(m - m.trace() / 3 * sp.eye(3))
    disc = sp.discriminant(m.charpoly(x).as_expr(), x) - (mtr2**3 / 2 - 3 * mtr3**2)
    theta = sp.Symbol("theta", real=True)
    gap = sp.cos(theta - 2 * sp.pi / 3) - sp.cos(theta + 2 * sp.pi / 3) - sp.sqrt(3) * sp.sin(theta)
    return [
        ("det(x I - B) = x^3 - (T2/2) x - T3/3 for traceless B", sp.expand(depressed) == 0),
        ("t cos(theta) is a root when cos(3 theta) = 4 T3/(3 t^3) (Chebyshev)", sp.expand(chebyshev) == 0),
        ("W2 = T2^4/6 - T2 T3^2, so cos(3 theta) = sqrt(T2) T3/sqrt(T2 T3^2 + W2)", sp.expand(norm_w) == 0),
        ("discriminant of det(x I - M) = T2^3/2 - 3 T3^2 = 3 W2/T2", sp.expand(disc) == 0),
        ("sigma_2 - sigma_3 = t (cos(theta - 2pi/3) - cos(theta + 2pi/3)) = sqrt(3) t sin(theta)", sp.simplify(sp.expand_trig(gap)) == 0),
    ]


def claims() -> Iterator[Claim]:
    residuals = charpoly_residuals()
    det_R = R.det().xreplace(inverse_jacobian_entries()).xreplace(dict(zip(ROW_SCALES, row_scales())))
    eq6 = sp.cancel(det_R - jacobian.inverse_jacobian_det()) == 0
    checks = _root_checks()
    yield verdict_from(
        "sec4.3-transmission-factors",
        SECTION,
        "Transmission factors are bounded by the singular values of J: 1/sqrt of the roots of det(x I - J^-1 J^-T)",
        "the deviation of lambda(p, e) = ||J^-1(p) e||^-1 for fixed p is bounded by the smallest and largest singular values of J",
        "det(x I - J^-1 J^-T) = x^3 - c1 x^2 + c2 x - c3 with c1 = ||J^-1||_F^2, c2 = sum of the squared 2x2 minors "
        "of J^-1, c3 = (det J^-1)^2 from eq. (6); lambda(p, e) ranges over [sigma_1^(-1/2), sigma_3^(-1/2)]",
        holds=all(r == 0 for rs in residuals.values() for r in rs) and eq6 and all(ok for _, ok in checks),
        method="symbolic",
        evidence=(
            "||J^-1 e||^2 = e^T (J^-T J^-1) e is a Rayleigh quotient, so over unit e it ranges over the eigenvalues of "
            "J^-T J^-1, which are those of M = J^-1 J^-T; the derived (5) is R = I + (p_j/(p_i - rho_i)). "
            "sympy charpoly minus the closed forms, expanded: "
            + "; ".join(f"{name}: {text(rs)}" for name, rs in residuals.items())
            + f"; det R equals the derived (6): {eq6}. Root formulas (generated/transmission.py): "
            + "; ".join(f"{name}: {'identity' if ok else 'FAILS'}" for name, ok in checks)
        ),
    )
    yield from stored_evidence.claims()


def module() -> Module:
    entries = inverse_jacobian_entries()
    point = (px, py, pz, *ROW_SCALES)
    point_names = ("px", "py", "pz", "ux", "uy", "uz")
    split_names = ("c1", "b0", "b1", "b2", "m01", "m02", "m12")
    return Module(
        name="transmission",
        source="transmission",
        doc=(
            "Velocity transmission factors (singular values of J, Section 4.3) in closed form, in stages: the row\n"
            "scales of J^-1 (eq. 5), M = J^-1 J^-T split into trace and deviator, the deviator's invariants, the\n"
            "two largest roots of the characteristic polynomial, the factors. Composed with inverse_jacobian_det of\n"
            "generated/jacobian.py (orthoglide_sym.workspace does it, chunked):\n\n"
            "    ux, uy, uz = row_scales(px, py, pz, rx, ry, rz); d = inverse_jacobian_det(px, py, pz, rx, ry, rz)\n"
            "    c1, b0, b1, b2, m01, m02, m12 = gram_split(px, py, pz, ux, uy, uz)\n"
            "    sigma1, sigma2 = largest_roots(c1, *deviator_invariants(b0, b1, b2, m01, m02, m12), d**2)\n"
            "    lambda_min, lambda_mid, lambda_max = transmission_factors_from_roots(sigma1, sigma2, d**2)\n\n"
            "Where sigma1 > 1e3 sigma2, sigma2 is instead sigma1 sigma2 (the largest root of adj M, from\n"
            "adjugate_split and the same two stages, with c3 -> d**4) over sigma1."
        ),
        functions=(
            Function(
                "row_scales",
                (px, py, pz, rx, ry, rz),
                row_scales(),
                "(ux, uy, uz) = 1/(p_i - rho_i): row i of J^-1 (eq. 5) is u_i (p - rho_i e_i), the bar vector\n"
                "over its axial part (infinite on the serial singularity).",
                ("px", "py", "pz", "rx", "ry", "rz"),
            ),
            Function(
                "gram_split",
                point,
                tuple(e.xreplace(entries) for e in gram_split()),
                "(c1, b0, b1, b2, m01, m02, m12): M = J^-1 J^-T = (c1/3) I + B, B traceless with diagonal\n"
                "(b0, b1, b2) and off-diagonal (m01, m02, m12); c1 = ||J^-1||_F^2. From the tool point p and the\n"
                "row scales u: J^-1 = I + (p_j u_i), eq. (5). Sums of squares: no cancellation in c1 or in B's diagonal.",
                point_names,
            ),
            Function(
                "adjugate_split",
                point,
                tuple(e.xreplace(entries) for e in adjugate_split()),
                "(c2, b0, b1, b2, m01, m02, m12) of adj M = C C^T = (c2/3) I + B', C the cofactor matrix of J^-1\n"
                "(its entries the 2x2 minors); c2 = ||C||_F^2 is the second coefficient of det(x I - M).\n"
                "det(x I - adj M) = x^3 - c2 x^2 + c1 c3 x - c3^2: its largest root is sigma1 sigma2.",
                point_names,
            ),
            Function(
                "deviator_invariants",
                SPLIT[1:],
                deviator_invariants(),
                "(T2, T3, W2) = (tr B^2, tr B^3, |W|_F^2) of a traceless symmetric B, W = T2 B^2 - T3 B - (T2^2/3) I.\n\n"
                "W2 = T2^4/6 - T2 T3^2 = T2 (T2^3/2 - 3 T3^2)/3, the discriminant times T2/3, as a sum of squares:\n"
                "it stays accurate where the matrix has a (near-)double eigenvalue.",
                split_names[1:],
            ),
            Function(
                "largest_roots",
                (trace, *ROOT_INPUTS),
                roots(),
                "(sigma1, sigma2): the two largest roots of x^3 - c1 x^2 + c2 x - c3 (a symmetric matrix's\n"
                "characteristic polynomial) from c1, its deviator's (T2, T3, W2) and c3.\n\n"
                "sigma1 = c1/3 + t cos(theta), t = sqrt(2 T2/3), 3 theta = atan2(sqrt(W2), sqrt(T2) T3) (trigonometric\n"
                "solution of the depressed cubic); sigma2 = (g + sqrt(g^2 + 4 c3/sigma1))/2 from the gap\n"
                "g = sigma2 - sigma3 = sqrt(3) t sin(theta): relative rounding error about eps sigma1/sigma2.",
                ("c1", "T2", "T3", "W2", "c3"),
            ),
            Function(
                "transmission_factors_from_roots",
                (sigma1, sigma2, c3),
                factors(),
                "(lambda_min, lambda_mid, lambda_max), ascending: sigma^(-1/2) for the roots sigma1 >= sigma2 >= sigma3\n"
                "of det(x I - J^-1 J^-T), with sigma3 = c3/(sigma1 sigma2) (Section 4.3). lambda_max is infinite on\n"
                "the parallel singularity (c3 = 0).",
                ("sigma1", "sigma2", "c3"),
            ),
        ),
    )

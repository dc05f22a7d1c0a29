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

import mpmath
import sympy as sp

from . import checks, jacobian
from . import evidence as stored_evidence
from .claims import Claim, text, verdict_from
from .codegen import Function, Let, Module, Out, Parameter, Program, Refine
from .codegen.source import Step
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


# --- the checked kernel: the factors for the numpy and C targets ------------------------------------

REPAIR = Parameter(
    sp.Symbol("REPAIR_RATIO"),
    sp.Float(32.0),
    "Where both forms of sigma2 lose more than REPAIR_RATIO units in its last place (the gap: about sigma1/sigma2), sigma2 "
    "is recomputed as the largest root of adj M over sigma1.",
)
TINY = Parameter(
    sp.Symbol("TINY"),
    sp.Float(2.2250738585072014e-308),
    "The smallest normal double: a floor under T2^2 (M = c I at T2 = 0, where cos and sin 3theta are 0/0).",
)
PARAMETERS = (REPAIR, TINY)
QUAD_WEIGHT = 16  # the error of sigma2 from sigma2 + sigma3, in units of (sigma2 + sigma3)/(2 (sigma2 - sigma3)) (measured)
TRISECTION_DEGREE = 10  # of the polynomial start of cos(acos(x)/3) on [0, 1]: error 4e-11, then one Newton step


@cache
def trisection_polynomial() -> tuple[sp.Float, ...]:
    """Coefficients (ascending, in t = 2x - 1, rounded to doubles) of the Chebyshev interpolant of cos(acos(x)/3)
    on [0, 1], at 50 digits: the largest root of 4c^3 - 3c = x. Analytic on the interval (its nearest singularity,
    x = -1, is a double root), so the error falls like 5.8^-n."""
    n = TRISECTION_DEGREE
    tt = sp.Symbol("t")
    with mpmath.workdps(50):
        nodes = [mpmath.cos(mpmath.pi * (k + mpmath.mpf(1) / 2) / (n + 1)) for k in range(n + 1)]
        values = [mpmath.cos(mpmath.acos((node + 1) / 2) / 3) for node in nodes]
        angle = [mpmath.pi * (k + mpmath.mpf(1) / 2) / (n + 1) for k in range(n + 1)]
        cheb = [2 * mpmath.fsum(v * mpmath.cos(j * a) for a, v in zip(angle, values)) / (n + 1) for j in range(n + 1)]
        cheb[0] /= 2
        monomial = [mpmath.mpf(0)] * (n + 1)
        for j, a in enumerate(cheb):
            for k, c in enumerate(sp.Poly(sp.chebyshevt(j, tt), tt).all_coeffs()[::-1]):
                monomial[k] += a * int(c)
        return tuple(sp.Float(float(c)) for c in monomial)


def trisection_steps(x: sp.Symbol, y: sp.Symbol, c: sp.Symbol, s: sp.Symbol, prefix: str) -> tuple[Step, ...]:
    """(c, s) = (cos theta, sin theta) for (x, y) = (cos 3theta, sin 3theta), 3theta in [0, pi]: the trigonometric
    solution of the cubic without a trigonometric function (libm's atan2 and sin cost more than the whole rest).

    With x0 = |x| (3theta0 in [0, pi/2], theta0 in [0, pi/6]): c0 = cos theta0, the root of 4c^3 - 3c = x0, from
    `trisection_polynomial` (error d below 4e-11) and one Newton step (4c^3 - 3c has slope 6 to 9 there: error 2 d^2);
    s0 = sin theta0 = y/(4c0^2 - 1), the divisor in [2, 3] (relative accuracy for tiny theta), with the Newton step's
    reciprocal corrected to first order in the step (error 16 d^2). For x < 0, theta = pi/3 - theta0."""
    x0, tt, c0, r, c1, s0, neg = sp.symbols(f"{prefix}x0 {prefix}t {prefix}c0 {prefix}r {prefix}c1 {prefix}s0 {prefix}neg")
    horner = sp.Integer(0)
    for a in reversed(trisection_polynomial()):
        horner = a + tt * horner if horner != 0 else a
    half3 = sp.sqrt(3) / 2
    return (
        Let(
            (
                (x0, sp.Abs(x)),
                (tt, 2 * x0 - 1),
                (c0, horner),
                (r, 1 / (4 * c0**2 - 1)),
                (c1, c0 - (c0 * (4 * c0**2 - 3) - x0) * r / 3),
                (s0, y * r * (1 - 8 * c0 * (c1 - c0) * r)),
                (neg, sp.Piecewise((1, x < 0), (0, True))),
                (c, (1 - neg / 2) * c1 + half3 * neg * s0),
                (s, half3 * neg * c1 + (1 - 3 * neg / 2) * s0),
            ),
            "cos and sin of theta, 3 theta = atan2(y, x): a polynomial start, one Newton step, theta = pi/3 - theta0 for x < 0",
        ),
    )


def largest_root_steps(trace: sp.Expr, diag: tuple[sp.Expr, ...], off: tuple[sp.Expr, ...], prefix: str) -> tuple[tuple[Step, ...], dict[str, sp.Symbol]]:
    """Steps giving the largest eigenvalue `{prefix}max` of the symmetric matrix with diagonal `diag` (of sum `trace`)
    and off-diagonal `off` (01, 02, 12), and the names of its T2, t, cos theta, sin theta: the trigonometric
    solution of `roots` on the deviator B (diag - trace/3), with W2 a sum of squares (accurate at double roots)."""
    names = "b0 b1 b2 m01 m02 m12 e00 e11 e22 e01 e02 e12 T2 T3 h w00 w11 w22 w01 w02 w12 W2 rt q x y cos_theta sin_theta t largest"
    n = {k: sp.Symbol(prefix + k) for k in names.split()}
    b0_, b1_, b2_, m01_, m02_, m12_ = (n[k] for k in "b0 b1 b2 m01 m02 m12".split())
    mean = sp.Symbol(prefix + "mean")
    steps: list[Step] = [
        Let(((mean, trace / 3), *zip((b0_, b1_, b2_), (d - mean for d in diag)), *zip((m01_, m02_, m12_), off)), "the deviator B: M = (trace/3) I + B"),
        Let(
            (
                (n["e00"], b0_**2 + m01_**2 + m02_**2),
                (n["e11"], b1_**2 + m01_**2 + m12_**2),
                (n["e22"], b2_**2 + m02_**2 + m12_**2),
                (n["e01"], m02_ * m12_ - b2_ * m01_),
                (n["e02"], m01_ * m12_ - b1_ * m02_),
                (n["e12"], m01_ * m02_ - b0_ * m12_),
                (n["T2"], n["e00"] + n["e11"] + n["e22"]),
                (n["T3"], b0_ * n["e00"] + b1_ * n["e11"] + b2_ * n["e22"] + 2 * (m01_ * n["e01"] + m02_ * n["e02"] + m12_ * n["e12"])),
                (n["h"], n["T2"] ** 2 / 3),
                (n["w00"], n["T2"] * n["e00"] - n["T3"] * b0_ - n["h"]),
                (n["w11"], n["T2"] * n["e11"] - n["T3"] * b1_ - n["h"]),
                (n["w22"], n["T2"] * n["e22"] - n["T3"] * b2_ - n["h"]),
                (n["w01"], n["T2"] * n["e01"] - n["T3"] * m01_),
                (n["w02"], n["T2"] * n["e02"] - n["T3"] * m02_),
                (n["w12"], n["T2"] * n["e12"] - n["T3"] * m12_),
                (n["W2"], n["w00"] ** 2 + n["w11"] ** 2 + n["w22"] ** 2 + 2 * (n["w01"] ** 2 + n["w02"] ** 2 + n["w12"] ** 2)),
            ),
            "T2 = tr B^2, T3 = tr B^3 from B^2 (B traceless), W = T2 B^2 - T3 B - (T2^2/3) I and W2 = |W|_F^2 = T2^4/6 - T2 T3^2",
        ),
        Let(
            (
                (n["rt"], sp.sqrt(n["T2"])),
                (n["q"], 1 / sp.Max(n["T2"] ** 2, TINY.symbol)),
                (n["x"], sp.sqrt(6) * n["T3"] * n["rt"] * n["q"]),
                (n["y"], sp.sqrt(6) * sp.sqrt(n["W2"]) * n["q"]),
            ),
            "cos 3theta = sqrt(6) T3/T2^(3/2) and sin 3theta = sqrt(6 W2)/T2^2 (3theta = atan2(sqrt(W2), sqrt(T2) T3))",
        ),
        *trisection_steps(n["x"], n["y"], n["cos_theta"], n["sin_theta"], prefix + "tri_"),
        Let(
            ((n["t"], sp.sqrt(sp.Rational(2, 3)) * n["rt"]), (n["largest"], mean + n["t"] * n["cos_theta"])),
            "the largest root trace/3 + t cos theta, t = sqrt(2 T2/3)",
        ),
    ]
    return tuple(steps), n


def kernel_program() -> Program:
    """The transmission factors at a pose (p, rho): eqs. (5)-(6) and Section 4.3 with the runtime's checks.

    sigma1 from the trigonometric solution; sigma2 from whichever of two forms is accurate at the point: the gap
    g = sigma2 - sigma3 (absolute error eps sigma1) or sigma2 + sigma3 = (c2 - c3/sigma1)/sigma1 with the product
    sigma2 sigma3 = c3/sigma1 (error eps sigma2/(sigma2 - sigma3)), c2 the sum of the squared 2x2 minors of J^-1;
    where both lose more than REPAIR_RATIO (next to P1: sigma1 >> sigma2 ~ sigma3), sigma2 from adj M."""
    X, U, SQ, TAN2 = jacobian.X, jacobian.U, jacobian.SQ, jacobian.TAN2
    m01_ = U[0] * (U[1] * SQ[2] + X[1]) + U[1] * X[0]
    m02_ = U[0] * (U[2] * SQ[1] + X[2]) + U[2] * X[0]
    m12_ = U[1] * (U[2] * SQ[0] + X[2]) + U[2] * X[1]
    tan_sum = sp.Symbol("tan2_sum")
    gram, g = largest_root_steps(tan_sum, tuple(TAN2), (m01_, m02_, m12_), "")
    s1, inv_s1, s2, gap, c3_, p23, s2_gap, s23, disc23, root23, s2_quad, use_quad = sp.symbols(
        "sigma1 inv_sigma1 sigma2 gap c3 p23 sigma2_gap s23 disc23 root23 sigma2_quad use_quad"
    )
    # C = cof(J^-1) = diag(uy uz, ux uz, ux uy) cof(B): c2 = ||C||_F^2, adj M = C C^T
    cof = jacobian.COF
    v = sp.symbols("v0 v1 v2")
    norms = sp.symbols("n0 n1 n2")
    dots = {(i, j): sp.Symbol(f"g{i}{j}") for i in range(3) for j in range(i + 1, 3)}
    adj = {(i, j): sp.Symbol(f"adj{i}{j}") for i in range(3) for j in range(i, 3)}
    c2_, product = sp.symbols("c2 product")
    adj_steps, a = largest_root_steps(c2_, (adj[0, 0], adj[1, 1], adj[2, 2]), (adj[0, 1], adj[0, 2], adj[1, 2]), "adj_")
    repair = Refine(
        (s1 > REPAIR.symbol * s2_gap) & (QUAD_WEIGHT * s23 > 2 * REPAIR.symbol * root23),
        (
            Let(
                (
                    *((dots[i, j], sum(cof[i, k] * cof[j, k] for k in range(3))) for i, j in dots),
                    *((adj[i, i], v[i] ** 2 * norms[i]) for i in range(3)),
                    *((adj[i, j], v[i] * v[j] * dots[i, j]) for i, j in dots),
                ),
                "adj M = C C^T, its rows' dot products",
            ),
            *adj_steps,
            Let(((product, a["largest"]), (s2, product / s1)), "sigma2 = (sigma1 sigma2)/sigma1, sigma1 sigma2 the largest root of adj M"),
        ),
        "where both forms of sigma2 lose more than REPAIR_RATIO (sigma1 >> sigma2 ~ sigma3, next to P1): sigma2 from adj M",
    )
    l0, l1, l2, r1, r2, absdet, k12, lo, hi, mid0 = sp.symbols("l0 l1 l2 r1 r2 absdet k12 lo hi mid0")
    steps = (
        *jacobian.pose_steps(parallel=True),
        Let(((tan_sum, TAN2[0] + TAN2[1] + TAN2[2]),), "M = J^-1 J^-T = I + (off-diagonal m_ij) + diag(tan2_i): its eigenvalues are 1 + those of the rest"),
        *gram,
        Let(
            (
                *((cof[i, j], jacobian.cofactors()[i, j]) for i in range(3) for j in range(3)),
                (v[0], U[1] * U[2]),
                (v[1], U[0] * U[2]),
                (v[2], U[0] * U[1]),
                *((norms[i], sum(cof[i, k] ** 2 for k in range(3))) for i in range(3)),
                (c2_, sum(v[i] ** 2 * norms[i] for i in range(3))),
            ),
            "c2 = ||C||_F^2, C = cof(J^-1) = diag(uy uz, ux uz, ux uy) cof(B): the squared 2x2 minors summed (no cancellation)",
        ),
        Let(
            (
                (s1, 1 + g["largest"]),
                (inv_s1, 1 / s1),
                (c3_, jacobian.DETJ**2),
                (p23, c3_ * inv_s1),
                (gap, sp.sqrt(3) * g["t"] * g["sin_theta"]),
                (s2_gap, (gap + sp.sqrt(gap**2 + 4 * p23)) / 2),
                (s23, (c2_ - p23) * inv_s1),
                (disc23, sp.Max(s23**2 - 4 * p23, 0)),
                (root23, sp.sqrt(disc23)),
                (s2_quad, (s23 + root23) / 2),
                (use_quad, sp.Piecewise((1, QUAD_WEIGHT * s23 * s2_gap < 2 * s1 * root23), (0, True))),
                (s2, s2_quad * use_quad + s2_gap * (1 - use_quad)),
            ),
            "sigma2 from the gap g = sqrt(3) t sin theta = sigma2 - sigma3, or from sigma2 + sigma3 = (c2 - c3/sigma1)/sigma1: "
            "the one of smaller error, sigma1/sigma2 against 16 (sigma2 + sigma3)/(2 (sigma2 - sigma3)), selected without a branch "
            "(exact: a 1 + b 0 = a for finite a, b); sigma2 sigma3 = c3/sigma1",
        ),
        repair,
        Let(
            (
                (r1, sp.sqrt(s1)),
                (r2, sp.sqrt(s2)),
                (absdet, sp.Abs(jacobian.DETJ)),
                (k12, 1 / (r1 * r2 * absdet)),
                (l0, r2 * absdet * k12),
                (l1, r1 * absdet * k12),
                (l2, (r1 * r2) ** 2 * k12),
                (lo, sp.Min(l0, l1)),
                (hi, sp.Max(l0, l1)),
                (mid0, sp.Min(hi, l2)),
            ),
            "the factors sigma^(-1/2), sigma3 = c3/(sigma1 sigma2), by one division; sorted (rounding may swap two that coincide)",
        ),
    )
    return Program(
        name="checked_transmission_factors",
        c_name="orthoglide_transmission_factors",
        doc="Velocity transmission factors at the pose (p, rho), ascending: the singular values of J (Section 4.3), checked.",
        inputs=jacobian.pose_inputs(),
        outputs=(Out("factors", (sp.Min(lo, mid0), sp.Max(lo, mid0), sp.Max(hi, l2)), ("lambda_min", "lambda_mid", "lambda_max"), "the factors, ascending"),),
        steps=steps,
        batch="orthoglide_transmission_factors_batch",
        kernel="transmission_factors_kernel",
        batch_doc="The kernel of a workspace scan: rho from orthoglide_inverse_kinematics, or from encoders.",
    )


def _double(x: mpmath.mpf) -> mpmath.mpf:
    return mpmath.mpf(float(x))


def trisection_error() -> tuple[float, float, float]:
    """(start error, cos error, sin error) of `trisection_steps`: the largest distance of the polynomial start from
    cos(acos(x)/3) on [0, 1] (50 digits, 4001 nodes), and the largest errors of (cos theta, sin theta) computed in
    double precision (mpmath at 53 bits, rounding every operation as IEEE doubles do) over 3theta in [0, pi] (2001
    angles, x and y the doubles of cos 3theta and sin 3theta), in units u = 2^-53 against 50 digits."""
    x_, y_, c_, s_ = sp.symbols("x y c s")
    steps = trisection_steps(x_, y_, c_, s_, "")
    names = [k for k, _ in steps[0].pairs]
    lets = list(steps[0].pairs)
    start = sp.lambdify([x_], dict(lets)[names[2]].xreplace({names[1]: 2 * sp.Abs(x_) - 1}), modules="mpmath")
    worst_start = mpmath.mpf(0)
    with mpmath.workdps(50):
        for k in range(4001):
            x = mpmath.mpf(k) / 4000
            worst_start = max(worst_start, abs(start(x) - mpmath.cos(mpmath.acos(x) / 3)))
    known = [x_, y_]
    compiled = []
    for name, value in lets:  # each step as a function of the earlier ones: rounded to 53 bits one step at a time
        compiled.append((name, sp.lambdify(list(known), value, modules="mpmath")))
        known.append(name)
    worst_c = worst_s = mpmath.mpf(0)
    for k in range(2001):
        with mpmath.workdps(50):
            phi = mpmath.pi * k / 2000
            x, y = _double(mpmath.cos(phi)), _double(abs(mpmath.sin(phi)))
            exact_c, exact_s = mpmath.cos(mpmath.atan2(y, x) / 3), mpmath.sin(mpmath.atan2(y, x) / 3)
        with mpmath.workprec(53):
            env: dict[sp.Symbol, mpmath.mpf] = {x_: x, y_: y}
            for name, function in compiled:
                env[name] = function(*env.values())
        with mpmath.workdps(50):
            worst_c = max(worst_c, abs(env[c_] - exact_c) / 2**-53)
            worst_s = max(worst_s, abs(env[s_] - exact_s) / 2**-53)
    return float(worst_start), float(worst_c), float(worst_s)


def _kernel_claims() -> Iterator[Claim]:
    """The kernel's formulas (generated checked_transmission_factors and the C target) against the derived ones."""
    X, U, TAN2 = jacobian.X, jacobian.U, jacobian.TAN2
    program = kernel_program()
    pairs = dict(pair for s in program.steps if isinstance(s, Let) for pair in s.pairs)
    squares = {jacobian.SQ[i]: X[i] ** 2 for i in range(3)}
    values = {k: pairs[k].xreplace(squares) for k in (*TAN2, *(sp.Symbol(f"m{i}{j}") for i, j in ((0, 1), (0, 2), (1, 2))))}
    plain_entries = {a: X[j] * U[i] for a, (i, j) in zip(A, ((0, 1), (0, 2), (1, 0), (1, 2), (2, 0), (2, 1)))}
    M = gram().xreplace(plain_entries)
    m_ok = all(sp.expand(M[i, i] - (1 + values[TAN2[i]])) == 0 for i in range(3)) and all(
        sp.expand(M[i, j] - values[sp.Symbol(f"m{i}{j}")]) == 0 for i, j in ((0, 1), (0, 2), (1, 2))
    )
    # the deviator's invariants from B^2, for a traceless B
    b0_, b1_, m01_, m02_, m12_ = sp.symbols("b0_ b1_ m01_ m02_ m12_")
    free = {sp.Symbol("b0"): b0_, sp.Symbol("b1"): b1_, sp.Symbol("b2"): -b0_ - b1_, sp.Symbol("m01"): m01_, sp.Symbol("m02"): m02_, sp.Symbol("m12"): m12_}
    lets: dict[sp.Symbol, sp.Expr] = {}
    for name, value in next(s for s in program.steps if isinstance(s, Let) and "T2 = tr B^2" in s.comment).pairs:
        lets[name] = value.xreplace(lets)  # the names of the step in the deviator's entries
    derived = [e.xreplace(dict(zip(SPLIT[1:], (b0_, b1_, -b0_ - b1_, m01_, m02_, m12_)))) for e in deviator_invariants()]
    ours = [lets[sp.Symbol(k)].xreplace(free) for k in ("T2", "T3", "W2")]
    invariants_ok = all(sp.expand(a - b) == 0 for a, b in zip(ours, derived))
    # cof(J^-1) = diag(v) cof(B): entrywise, rational in p and u (rho = p - 1/u); then c2 and adj M from its rows
    v = sp.symbols("v0 v1 v2")
    cof, x_ = jacobian.cofactors(), jacobian.COF
    joints = {jacobian.Y[i]: X[i] - 1 / U[i] for i in range(3)}
    scale = (U[1] * U[2], U[0] * U[2], U[0] * U[1])
    cof_ok = all(sp.cancel(cofactors()[i, j].xreplace(plain_entries) - scale[i] * cof[i, j].xreplace(joints)) == 0 for i in range(3) for j in range(3))
    c2_let = next(s for s in program.steps if isinstance(s, Let) and any(k == sp.Symbol("c2") for k, _ in s.pairs))
    rows = {k: e for k, e in c2_let.pairs}
    c2_sum = rows[sp.Symbol("c2")].xreplace({sp.Symbol(f"n{i}"): rows[sp.Symbol(f"n{i}")] for i in range(3)})
    c2_ok = cof_ok and sp.expand(c2_sum - sum((v[i] * x_[i, k]) ** 2 for i in range(3) for k in range(3))) == 0
    repair = next(s for s in program.steps if isinstance(s, Refine) and "adj M" in s.comment)
    adj_let = dict(repair.body[0].pairs)
    norms = {sp.Symbol(f"n{i}"): rows[sp.Symbol(f"n{i}")] for i in range(3)}
    adj_ok = cof_ok and all(
        sp.expand(adj_let[sp.Symbol(f"adj{i}{j}")].xreplace(adj_let).xreplace(norms) - sum(v[i] * x_[i, k] * v[j] * x_[j, k] for k in range(3))) == 0
        for i in range(3)
        for j in range(i, 3)
    )  # = (C C^T)_ij, the derived adjugate(), with C = diag(v) cof(B)
    # sigma2 from sigma2 + sigma3 = (c2 - c3/sigma1)/sigma1 and sigma2 sigma3 = c3/sigma1 (Vieta)
    s1_, s3_, gap_ = sp.symbols("s1 s3 g", positive=True)
    s2_ = s3_ + gap_
    c2v, c3v = s1_ * s2_ + s1_ * s3_ + s2_ * s3_, s1_ * s2_ * s3_
    total = (c2v - c3v / s1_) / s1_
    quad_ok = sp.simplify((total + sp.sqrt(total**2 - 4 * c3v / s1_)) / 2 - s2_) == 0 and sp.simplify(total - s2_ - s3_) == 0
    theta0 = sp.Symbol("theta0", real=True)
    reflect_ok = sp.simplify(sp.expand_trig(sp.cos(sp.pi / 3 - theta0) - (sp.cos(theta0) / 2 + sp.sqrt(3) / 2 * sp.sin(theta0)))) == 0 and sp.simplify(
        sp.expand_trig(sp.sin(sp.pi / 3 - theta0) - (sp.sqrt(3) / 2 * sp.cos(theta0) - sp.sin(theta0) / 2))
    ) == 0
    start, cos_error, sin_error = trisection_error()
    holds = m_ok and invariants_ok and c2_ok and adj_ok and quad_ok and reflect_ok and start < 1e-10 and cos_error < 4 and sin_error < 4
    yield verdict_from(
        "sec4.3-kernel",
        SECTION,
        "The transmission-factor kernel of the numpy and C targets computes the singular values of J^-1",
        "(the printed Section 4.3: the factors are the singular values of J)",
        "M = I + diag(tan^2) + (m_ij), its deviator's T2, T3, W2 from B^2; theta by a polynomial start and a Newton step; "
        "sigma2 from the gap or from sigma2 + sigma3 = (c2 - c3/sigma1)/sigma1, or from adj M = C C^T, C = cof(J^-1)",
        holds=holds,
        method="numeric",
        evidence=(
            f"symbolic: M's entries equal the derived J^-1 J^-T ({m_ok}); T2, T3, W2 from B^2 equal deviator_invariants for a "
            f"traceless B ({invariants_ok}); cof(J^-1) = diag(uy uz, ux uz, ux uy) cof(B) ({cof_ok}), so that c2 = sum v_i^2 |row i "
            f"of cof(B)|^2 is the sum of the squared 2x2 minors of J^-1 ({c2_ok}) and adj M = C C^T ({adj_ok}); (s + sqrt(s^2 - 4 c3/sigma1))/2 = sigma2 for "
            f"s = (c2 - c3/sigma1)/sigma1 (Vieta) ({quad_ok}); theta = pi/3 - theta0 for x < 0 ({reflect_ok}). Numeric (50 digits, "
            f"and double precision emulated by mpmath at 53 bits): the degree-{TRISECTION_DEGREE} start of cos(acos(x)/3) is within "
            f"{start:.2g} on [0, 1]; after the Newton step cos theta and sin theta are within {cos_error:.2g} u and {sin_error:.2g} u "
            "(u = 2^-53) over 3theta in [0, pi]"
        ),
    )


def claims() -> Iterator[Claim]:
    residuals = charpoly_residuals()
    det_R = R.det().xreplace(inverse_jacobian_entries()).xreplace(dict(zip(ROW_SCALES, row_scales())))
    eq6 = sp.cancel(det_R - jacobian.inverse_jacobian_det()) == 0
    root_checks = _root_checks()
    yield verdict_from(
        "sec4.3-transmission-factors",
        SECTION,
        "Transmission factors are bounded by the singular values of J: 1/sqrt of the roots of det(x I - J^-1 J^-T)",
        "the deviation of lambda(p, e) = ||J^-1(p) e||^-1 for fixed p is bounded by the smallest and largest singular values of J",
        "det(x I - J^-1 J^-T) = x^3 - c1 x^2 + c2 x - c3 with c1 = ||J^-1||_F^2, c2 = sum of the squared 2x2 minors "
        "of J^-1, c3 = (det J^-1)^2 from eq. (6); lambda(p, e) ranges over [sigma_1^(-1/2), sigma_3^(-1/2)]",
        holds=all(r == 0 for rs in residuals.values() for r in rs) and eq6 and all(ok for _, ok in root_checks),
        method="symbolic",
        evidence=(
            "||J^-1 e||^2 = e^T (J^-T J^-1) e is a Rayleigh quotient, so over unit e it ranges over the eigenvalues of "
            "J^-T J^-1, which are those of M = J^-1 J^-T; the derived (5) is R = I + (p_j/(p_i - rho_i)). "
            "sympy charpoly minus the closed forms, expanded: "
            + "; ".join(f"{name}: {text(rs)}" for name, rs in residuals.items())
            + f"; det R equals the derived (6): {eq6}. Root formulas (generated/transmission.py): "
            + "; ".join(f"{name}: {'identity' if ok else 'FAILS'}" for name, ok in root_checks)
        ),
    )
    yield from _kernel_claims()
    yield from stored_evidence.claims()


POSE_DOC = ("x coordinate of the tool point p", "y coordinate of p", "z coordinate of p", "joint value rho_x (eq. 3)", "joint value rho_y", "joint value rho_z")
POINT_DOC = (*POSE_DOC[:3], "row scale ux = 1/(px - rho_x)", "row scale uy", "row scale uz")


def module() -> Module:
    programs = (kernel_program(),)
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
                POSE_DOC,
                "(ux, uy, uz), the row scales",
            ),
            Function(
                "gram_split",
                point,
                tuple(e.xreplace(entries) for e in gram_split()),
                "(c1, b0, b1, b2, m01, m02, m12): M = J^-1 J^-T = (c1/3) I + B, B traceless with diagonal\n"
                "(b0, b1, b2) and off-diagonal (m01, m02, m12); c1 = ||J^-1||_F^2. From the tool point p and the\n"
                "row scales u: J^-1 = I + (p_j u_i), eq. (5). Sums of squares: no cancellation in c1 or in B's diagonal.",
                point_names,
                POINT_DOC,
                "(c1, b0, b1, b2, m01, m02, m12): the trace of M and the entries of its deviator",
            ),
            Function(
                "adjugate_split",
                point,
                tuple(e.xreplace(entries) for e in adjugate_split()),
                "(c2, b0, b1, b2, m01, m02, m12) of adj M = C C^T = (c2/3) I + B', C the cofactor matrix of J^-1\n"
                "(its entries the 2x2 minors); c2 = ||C||_F^2 is the second coefficient of det(x I - M).\n"
                "det(x I - adj M) = x^3 - c2 x^2 + c1 c3 x - c3^2: its largest root is sigma1 sigma2.",
                point_names,
                POINT_DOC,
                "(c2, b0, b1, b2, m01, m02, m12): the trace of adj M and the entries of its deviator",
            ),
            Function(
                "deviator_invariants",
                SPLIT[1:],
                deviator_invariants(),
                "(T2, T3, W2) = (tr B^2, tr B^3, |W|_F^2) of a traceless symmetric B, W = T2 B^2 - T3 B - (T2^2/3) I.\n\n"
                "W2 = T2^4/6 - T2 T3^2 = T2 (T2^3/2 - 3 T3^2)/3, the discriminant times T2/3, as a sum of squares:\n"
                "it stays accurate where the matrix has a (near-)double eigenvalue.",
                split_names[1:],
                ("diagonal entry 0 of the traceless B", "diagonal entry 1", "diagonal entry 2", "entry (0, 1)", "entry (0, 2)", "entry (1, 2)"),
                "(T2, T3, W2)",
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
                ("trace of the matrix", "tr B^2 of its deviator", "tr B^3", "|W|_F^2", "its determinant"),
                "(sigma1, sigma2), the two largest roots",
            ),
            Function(
                "transmission_factors_from_roots",
                (sigma1, sigma2, c3),
                factors(),
                "(lambda_min, lambda_mid, lambda_max), ascending: sigma^(-1/2) for the roots sigma1 >= sigma2 >= sigma3\n"
                "of det(x I - J^-1 J^-T), with sigma3 = c3/(sigma1 sigma2) (Section 4.3). lambda_max is infinite on\n"
                "the parallel singularity (c3 = 0).",
                ("sigma1", "sigma2", "c3"),
                ("the largest root of det(x I - J^-1 J^-T)", "the second", "(det J^-1)^2"),
                "(lambda_min, lambda_mid, lambda_max), the factors ascending",
            ),
        ),
        parameters=PARAMETERS,
        programs=programs,
        imports=checks.imports(programs, ("jacobian", jacobian.PARAMETERS)),
    )

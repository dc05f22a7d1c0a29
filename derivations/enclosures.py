"""The expressions the proofs evaluate, printed as python-flint arb code (generated/enclosures.py).

Everything `orthoglide_sym.certify` evaluates comes from here, derived from eq. (1) through the
other modules, and put in forms that keep ball and Taylor-model enclosures tight. Each form is
checked against the derivation it stands for when the module is built (a failed identity raises).

Names (L = 1 throughout, the unit manipulator of Section 4):
  * bar_i = p - rho_i e_i, the bar vectors of eq. (1), |bar_i| = 1; B the matrix of rows bar_i.
  * w_i = p_i - rho_i (the axial part of bar i, zero on the serial singularity) and
    u_i = 1/w_i: row i of J^-1 (eq. 5) is u_i bar_i, i.e. J^-1 = D_u B.
  * K = B B^T, the Gram matrix of the bars: K_ii = 1 and, on the constraint manifold (1),
    K_ij = 1 - (rho_i^2 + rho_j^2)/2 (from 2 rho_i p_i = |p|^2 + rho_i^2 - 1).
  * M = J^-1 J^-T = D_u K D_u (its eigenvalues are the squared singular values of J^-1, so the
    smallest transmission factor is lambda_max(M)^(-1/2), Section 4.3), and
    N = J^T J = D_w K^-1 D_w = D_w adj(K) D_w / det K (lambda_max(N)^(1/2) is the largest factor).
  * Joint coordinates use the direct kinematics (4) on the mode m = -1 in the form
    t = -(1 + sqrt(margin))/(2 sigma), sigma = sum rho_k^-2, margin = (B^2 - 4AC)/B^2 = 1 - G of the
    region R_L: sqrt(B^2 - 4AC) = B sqrt(margin) with B = (rho_x rho_y rho_z)^2 > 0.
  * Cartesian coordinates use the inverse kinematics (3) on the branch s = +1.
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import cache

import sympy as sp

from . import critical_points as cp
from . import global_indices as gi
from . import jacobian, kinematics, printed
from .claims import Claim
from .codegen import Function, Module
from .model import RHO, L, P, bar, chi, constraint_equations, px, py, pz, rx, ry, rz

mu, r = printed.mu, printed.r
UNIT = {L: 1}
rho = sp.Symbol("rho", positive=True)  # a Q-axis joint value
root_symbol = sp.Symbol("s", nonnegative=True)  # sqrt of the assembly margin of eq. (4)
q = sp.Symbol("p", real=True)  # a Q-axis coordinate


def _zero(expr: sp.Expr) -> bool:
    return sp.simplify(sp.expand(expr)) == 0


def _require(ok: bool, what: str) -> None:
    if not ok:
        raise ValueError(f"derivations.enclosures: {what} does not hold")


# --------------------------------------------------------------------------- structure of J^-1


@cache
def bar_gram() -> sp.Matrix:
    """K = B B^T on the constraint manifold: K_ii = 1, K_ij = 1 - (rho_i^2 + rho_j^2)/2 (L = 1)."""
    F = constraint_equations()
    bars = [bar(i) for i in range(3)]
    K = sp.Matrix(3, 3, lambda i, j: 1 if i == j else 1 - (RHO[i] ** 2 + RHO[j] ** 2) / 2)
    for i in range(3):
        for j in range(3):
            # bar_i . bar_j minus the reduced form is a combination of the constraints (1), here with L = 1
            reduced = (bars[i].dot(bars[j]) - K[i, j]).subs(UNIT)
            combination = (F[i] if i == j else (F[i] + F[j]) / 2).subs(UNIT)
            _require(_zero(reduced - combination), f"K_{i}{j} = bar_{i} . bar_{j} on the manifold (1)")
    return K


@cache
def axial_parts() -> tuple[sp.Expr, ...]:
    """(w_x, w_y, w_z) = p_i - rho_i, with J^-1 = D_u B, u_i = 1/w_i (checked against eq. 5)."""
    w = tuple(P[i] - RHO[i] for i in range(3))
    B = sp.Matrix([list(bar(i)) for i in range(3)])
    _require(all(_zero(e) for e in sp.diag(*[1 / v for v in w]) * B - jacobian.inverse_jacobian()), "J^-1 = D_u B, eq. (5)")
    return w


@cache
def gram_structure() -> tuple[sp.Matrix, sp.Matrix]:
    """(M, N) in terms of w and rho: M = D_u K D_u = J^-1 J^-T, N = D_w adj(K) D_w / det K = J^T J."""
    w = axial_parts()
    K = bar_gram()
    M = sp.Matrix(3, 3, lambda i, j: K[i, j] / (w[i] * w[j]))
    adjugate, det = K.adjugate().applyfunc(sp.expand), sp.expand(K.det())
    N = sp.Matrix(3, 3, lambda i, j: w[i] * w[j] * adjugate[i, j] / det)
    _require(all(_zero(e) for e in (M * N - sp.eye(3)).applyfunc(sp.cancel)), "N = M^-1")
    return M, N


# --------------------------------------------------------------------------- coordinates


@cache
def joint_pose() -> tuple[sp.Expr, tuple[sp.Expr, ...]]:
    """(margin, p(rho, s)) on the mode m = -1 of eq. (4), with s = sqrt(margin) kept as a variable (module docstring)."""
    A, Bq, _ = kinematics.quadratic_in_t()
    margin = kinematics.existence_margin()
    root = Bq * sp.sqrt(margin)
    _require(_zero(root**2 - kinematics.discriminant()) and Bq.is_positive, "sqrt(B^2 - 4AC) = B sqrt(margin), B > 0")
    t_form = (-Bq - root) / (2 * A)  # t of eq. (4), m = -1
    derived = kinematics.t_roots().subs(printed.m, -1)
    # t_form - derived = (sqrt(B^2 - 4AC) - root)/(2A), and root = sqrt(B^2 - 4AC) by the check above
    _require(_zero((t_form - derived) * 2 * A - (sp.sqrt(kinematics.discriminant()) - root)), "t = (-B - B sqrt(margin))/(2A)")
    sigma = sum(1 / v**2 for v in RHO)
    t_short = -(1 + sp.sqrt(margin)) / (2 * sigma)  # A/B = sigma
    _require(_zero(t_form - t_short), "t = -(1 + sqrt(margin))/(2 sigma)")
    p = tuple(e.subs(printed.t, t_short).subs(UNIT).subs(sp.sqrt(margin.subs(UNIT)), root_symbol) for e in kinematics.direct_kinematics_in_t())
    _require(all(root_symbol in e.free_symbols for e in p), "p(rho) written in s = sqrt(margin)")
    # the margin as 1 - G, G = (sum rho^2 - 4)(sum rho^-2) the region R_L of eq. (4): a product, no cancellation in balls
    factored = sp.Add(1, -sp.Mul(sum(v**2 for v in RHO) - 4, sum(1 / v**2 for v in RHO), evaluate=False), evaluate=False)
    _require(_zero(factored - margin.subs(UNIT)), "margin = 1 - (sum rho^2 - 4)(sum rho^-2)")
    return factored, p


@cache
def point_pose() -> tuple[sp.Expr, ...]:
    """rho(p) on the branch s = +1 of eq. (3)."""
    return tuple(kinematics.inverse_kinematics().subs(dict.fromkeys(kinematics.S, 1)).subs(UNIT))


@cache
def point_gram_structure() -> tuple[sp.Matrix, sp.Matrix]:
    """(M, N) at the tool point p: the same forms with K_ij = bar_i . bar_j expanded at rho = rho(p) of (3),
    p_k^2 - p_i w_i - p_j w_j (fewer operations on p than through rho; the same values, checked)."""
    rho = point_pose()
    K = sp.Matrix(3, 3, lambda i, j: sp.expand(bar(i).dot(bar(j)).subs(dict(zip(RHO, rho)))))
    _require(all(_zero(a - b.subs(dict(zip(RHO, rho)))) for a, b in zip(K, bar_gram())), "K at p = K(rho(p))")
    w = tuple(_at_point(v) for v in axial_parts())
    M = sp.Matrix(3, 3, lambda i, j: sp.expand(K[i, j] / (w[i] * w[j])))  # expanded: p_i w_i / (w_i w_j) = p_i / w_j
    adjugate, det = K.adjugate().applyfunc(sp.expand), sp.expand(K.det())
    N = sp.Matrix(3, 3, lambda i, j: w[i] * w[j] * adjugate[i, j] / det)
    return M, N


def _at_joints(expr: sp.Expr) -> sp.Expr:
    return expr.subs(dict(zip(P, joint_pose()[1])))


def _at_point(expr: sp.Expr) -> sp.Expr:
    return expr.subs(dict(zip(RHO, point_pose())))


# --------------------------------------------------------------------------- closed forms at points


@cache
def qaxis_singular_values() -> tuple[sp.Expr, ...]:
    """Singular values of J^-1 on the Q-axis, (1 + 2chi, 1 - chi, 1 - chi): |eigenvalues| of the symmetric (7)."""
    values = cp.singular_values_in_chi("Q")
    expected = (1 + 2 * chi, 1 - chi, 1 - chi)
    probe = {chi: sp.Rational(1, 7)}
    _require(sorted(sp.N(v.subs(probe)) for v in values) == sorted(sp.N(v.subs(probe)) for v in expected), "Q-axis singular values (7)")
    return expected


@cache
def strategy_cubes() -> dict[str, tuple[sp.Expr, sp.Expr]]:
    """(p_min, p_max) of the cube of Proposition 1 and of the Corollary, per branch of their closed forms in mu.

    Proposition 1: vertices Q+, Q- of the Q-axis technique (16), chi1 = (mu - 1)/2 and chi2 = (1/mu - 1)/2
    ("prop1-upper", mu >= 1/2) or 1 - mu ("prop1-lower"). Corollary: p_max = rho(Q+) - 1 (36a), p_min the Q
    coordinate (17) at rho_min = the Q- ("corollary-q", mu >= mu*) or R- ("corollary-r") bound of (36b).
    """
    _, p_of_chi, _ = (e.subs(UNIT) for e in jacobian.qaxis_parametrisation())
    lim = gi.symmetric_limits()
    p_max = p_of_chi.subs(chi, (mu - 1) / 2)
    q_at = cp.coordinate_of_limit("Q")
    return {
        "prop1_upper": (p_of_chi.subs(chi, (1 / mu - 1) / 2), p_max),
        "prop1_lower": (p_of_chi.subs(chi, 1 - mu), p_max),
        "corollary_q": (q_at.subs(r, lim["Q-"]), lim["Q+"] - 1),
        "corollary_r": (q_at.subs(r, lim["R-"]), lim["Q+"] - 1),
    }


def _signed(expr: sp.Expr) -> sp.Expr:
    """expr with each |a| replaced by a or -a, the sign it has at r = 1/5: power series have no abs().

    Valid where the signs do not change; certify checks it where it uses the result (a wrong sign
    makes the value negative, never the largest of the point's singular values)."""
    return expr.replace(sp.Abs, lambda a: a if sp.N(a.subs(r, sp.Rational(1, 5))) > 0 else -a)


# --------------------------------------------------------------------------- claims and code


def claims() -> Iterator[Claim]:
    """No claims of their own: the forms here are identities checked when the module is built."""
    return iter(())


ARG_DOCS = {
    "rx": "joint value rho_x (L = 1)",
    "ry": "joint value rho_y",
    "rz": "joint value rho_z",
    "s": "sqrt(assembly_margin(rx, ry, rz)), which selects the mode m = -1",
    "px": "tool point coordinate p_x (L = 1)",
    "py": "tool point coordinate p_y",
    "pz": "tool point coordinate p_z",
    "rho": "the joint value of the Q-axis point (rho, rho, rho) (L = 1)",
    "p": "the coordinate of the Q-axis point (p, p, p) (L = 1)",
    "r": "the joint limit at which the point's x joint lies (L = 1)",
    "mu": "the transmission bound mu of [mu, 1/mu], 0 < mu < 1",
}


def _f(name: str, args: tuple[sp.Symbol, ...], outputs, doc: str, names: tuple[str, ...]) -> Function:
    """A function of balls (or series, or Taylor models) documented from ARG_DOCS and its output's shape."""
    if isinstance(outputs, sp.MatrixBase):
        returns = f"the {outputs.rows} x {outputs.cols} matrix, as a tuple of rows, enclosed like the arguments"
    elif isinstance(outputs, tuple):
        returns = f"the {len(outputs)} values, as a tuple, enclosed like the arguments"
    else:
        returns = "the value, enclosed like the arguments"
    return Function(name, args, outputs, doc, names, tuple(ARG_DOCS[n] for n in names), returns)


def module() -> Module:
    M, N = gram_structure()
    M_p, N_p = point_gram_structure()
    margin, p_of_rho = joint_pose()
    w = axial_parts()
    det = jacobian.inverse_jacobian_det()
    rho_of_p = point_pose()
    joints, point = (rx, ry, rz, root_symbol), (px, py, pz)
    jn, pn = ("rx", "ry", "rz", "s"), ("px", "py", "pz")
    chi_of_rho = jacobian.qaxis_chi_of_rho().subs(jacobian.r, rho).subs(UNIT)
    chi_of_p = jacobian.qaxis_parametrisation()[0].subs(UNIT).subs(jacobian.q, q)
    lim = gi.symmetric_limits()
    largest = {kind: _signed(gi._largest(kind)) for kind in ("S", "R", "Q")}  # the choice the constants of (27) rest on
    threshold_p = jacobian.qaxis_parametrisation()[1].subs(UNIT).subs(chi, (mu - 1) / 2)
    functions = [
        # joint coordinates (eq. 4, mode m = -1)
        _f("assembly_margin", joints[:3], margin, "(B^2 - 4AC)/B^2 of eq. (4), L = 1: positive inside the region R_L, 0 on the parallel singularity.\n"
           "The functions of joint values below take s = sqrt(assembly_margin(rx, ry, rz)) as their last argument.", jn[:3]),
        _f("direct_kinematics", joints, p_of_rho, "Tool point p(rho) of eq. (4) on the mode m = -1, L = 1: p_i = rho_i/2 + t/rho_i,\n"
           "t = -(1 + s)/(2 sum rho_k^-2), s = sqrt(assembly_margin).", jn),
        _f("axial_parts_from_joints", joints, tuple(_at_joints(v) for v in w),
           "(p_i - rho_i) at the joint values rho (eq. 4, m = -1): negative, zero only on a serial singularity.", jn),
        _f("gram_from_joints", joints, M.applyfunc(_at_joints), "M = J^-1 J^-T = D_u K D_u at the joint values rho (eqs. 4, 5; m = -1, L = 1).", jn),
        _f("inverse_gram_from_joints", joints, N.applyfunc(_at_joints),
           "N = J^T J = D_w adj(K) D_w / det K at the joint values rho (eqs. 4, 5; m = -1, L = 1).", jn),
        _f("inverse_jacobian_det_from_joints", joints, _at_joints(det), "det J^-1 (eq. 6) at the joint values rho (eq. 4, m = -1, L = 1).", jn),
        # Cartesian coordinates (eq. 3, branch s = +1)
        _f("axial_squares_from_point", point, tuple(sp.expand((rho_of_p[i] - P[i]) ** 2) for i in range(3)),
           "(rho_i - p_i)^2 = 1 - p_j^2 - p_k^2 of eq. (3), L = 1: positive off the serial singularities.", pn),
        _f("gram_from_point", point, M_p, "M = J^-1 J^-T = D_u K D_u at the tool point p (eqs. 3, 5; s = +1, L = 1).", pn),
        _f("inverse_gram_from_point", point, N_p, "N = J^T J = D_w adj(K) D_w / det K at the tool point p (eqs. 3, 5; s = +1, L = 1).", pn),
        _f("inverse_jacobian_det_from_point", point, _at_point(det), "det J^-1 (eq. 6) at the tool point p (eq. 3, s = +1, L = 1).", pn),
        # Q-axis: the vertex spectra in closed form
        _f("qaxis_singular_values_from_rho", (rho,), tuple(v.subs(chi, chi_of_rho) for v in qaxis_singular_values()),
           "Singular values (1 + 2chi, 1 - chi, 1 - chi) of J^-1 at the Q-axis point with joint values (rho, rho, rho), eq. (7), L = 1.", ("rho",)),
        _f("qaxis_singular_values_from_point", (q,), tuple(v.subs(chi, chi_of_p) for v in qaxis_singular_values()),
           "Singular values (1 + 2chi, 1 - chi, 1 - chi) of J^-1 at the Q-axis point (p, p, p), eq. (7), L = 1.", ("p",)),
    ]
    for kind in ("S", "R", "Q"):
        values = tuple(v.subs(chi, cp.chi_of_limit(kind)) for v in cp.singular_values_in_chi(kind))
        functions.append(_f(f"{kind.lower()}_point_singular_values", (r,), values,
                            f"Singular values of J^-1 at the {kind}- point whose x joint is at the limit r (Section 5.1), L = 1.", ("r",)))
        functions.append(_f(f"{kind.lower()}_point_largest_singular_value", (r,), largest[kind],
                            f"The largest of {kind.lower()}_point_singular_values(r), chosen and signed at r = 1/5 (certify checks\n"
                            "both where it uses it).", ("r",)))
    functions += [
        _f("r_point_other_joint", (r,), cp.other_joint_of_limit("R"), "The third joint value rho_2 of the R- point, eq. (20), L = 1.", ("r",)),
        _f("s_point_other_joint", (r,), cp.other_joint_of_limit("S"), "The other two joint values rho_2 of the S- point, eq. (24), L = 1.", ("r",)),
        # the named constants of Sections 5.2-5.3: the equations they solve, and the formulas of the derived ones
        _f("symmetric_rho_max", (mu,), lim["Q+"], "Upper joint limit of the symmetric bounds [mu, 1/mu] over W_rho, the Q+ bound (36a).", ("mu",)),
        _f("symmetric_rho_min_q", (mu,), lim["Q-"], "Lower joint limit from Q- for [mu, 1/mu] over W_rho, the Q- bound of (36b).", ("mu",)),
        _f("symmetric_rho_min_r", (mu,), lim["R-"], "Lower joint limit from R- for [mu, 1/mu] over W_rho, the R- bound of (36b).", ("mu",)),
        _f("mu_star_equation", (mu,), lim["Q-"] - lim["R-"], "Q- bound minus R- bound of (36b): mu* is its root in (1/3, 1), positive above it.", ("mu",)),
        _f("rho_sr_equation", (r,), largest["S"] - largest["R"], "Largest singular value at S- minus that at R-: rho_SR is its root (27).", ("r",)),
        _f("rho_rq_equation", (r,), largest["R"] - largest["Q"], "Largest singular value at R- minus that at Q-: rho_RQ is its root (27).", ("r",)),
        _f("strategy1_equation", (mu,), 1 + threshold_p - sp.sqrt(sp.Rational(3, 2)),
           "1 + p(Q+) - sqrt(3/2), chi(Q+) = (mu - 1)/2: strategy 1's rho_max minus the singular sqrt(3/2) (Section 5.3).", ("mu",)),
    ]
    for kind in ("S", "R", "Q"):
        functions.append(_f(f"{kind.lower()}_point_smallest_factor", (r,), 1 / largest[kind],
                            f"The smallest transmission factor at the {kind}- point of joint limit r: 1/{kind.lower()}_point_largest_singular_value.", ("r",)))
    for name, (lo, hi) in strategy_cubes().items():
        doc = f"(p_min, p_max) of the cube, branch {name.replace('_', '-')} (strategy_cubes in derivations/enclosures.py)."
        functions.append(_f(f"{name}_cube", (mu,), (lo, hi), doc, ("mu",)))
    return Module(
        name="enclosures",
        source="enclosures",
        doc=(
            "The expressions the proofs evaluate (orthoglide_sym.certify), as python-flint arb code: exact\n"
            "rationals, square roots as .sqrt(). The functions take arb balls, arb power series or the\n"
            "Taylor models of orthoglide_sym.certify.taylor. L = 1. M = J^-1 J^-T and N = J^T J; joint\n"
            "coordinates use the mode m = -1 of eq. (4), Cartesian ones the branch s = +1 of eq. (3)."
        ),
        functions=tuple(functions),
        backend="arb",
    )

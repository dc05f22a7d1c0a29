"""The matrices and closed forms the certificates of Propositions 1-2 and the Corollary evaluate (Section 5.3).

Certifying that the transmission factors lie in [mu, 1/mu] means showing M - mu^2 I >= 0 and
mu^-2 I - M >= 0 for M = J^-1 J^-T (positive semidefinite). Two exact rewritings make the enclosures tight:

* Congruence by W = diag(rho_i - p_i) = diag(w_i), w_i = sqrt(1 - p_j^2 - p_k^2) (L = 1, branch s = +1 of (3)):
  M = D_u K D_u with u_i = 1/(p_i - rho_i) and K = B B^T the Gram matrix of the bars (derivations.enclosures),
  so W M W = K, whose diagonal is 1 and whose off-diagonal entries are, at the point p,
  p_k^2 - p_i w_i - p_j w_j. Hence M - mu^2 I >= 0 iff K - mu^2 W^2 >= 0, and mu^-2 I - M >= 0 iff
  W^2 - mu^2 K >= 0: no divisions, no 1/w.
* Scaling by eps = 1 - mu: the cubes shrink to the isotropic point like eps, so p = eps pi with pi of
  order 1, and both matrices are eps times a matrix whose entries stay of order 1 as mu -> 1 (the
  cancellation of 1 - mu^2 against eps is done here, symbolically, not in ball arithmetic).

A cube is [p_min, p_max]^3 = eps [a, b]^3; a point of it is pi = a + t (b - a), t in [0, 1]^3. The cube ends
(p_min, p_max) are those of derivations.enclosures.strategy_cubes (Proposition 1 on either side of mu = 1/2,
where chi2 of (16) changes branch; the Corollary with rho_min the Q- or the R- bound of (36b)); here they are
divided by eps without cancellation, each checked against its unscaled form. Proposition 2 uses the
inverse kinematics (3) in the form rho_x(p_x, 1 - p_y^2 - p_z^2), and W_rho's limits in terms of the cube ends.
The functions are printed for python-flint arb (exact constants), for the runtime's certificates.
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import cache

import sympy as sp

from . import enclosures, jacobian, kinematics, printed
from .claims import Claim, verdict_from
from .codegen import Function, Module
from .model import RHO, L, P, chi

SECTION = "5.3"
mu = printed.mu
eps = sp.Symbol("epsilon", positive=True)  # 1 - mu
a, b = sp.symbols("a b", real=True)  # the scaled cube ends p_min/eps, p_max/eps
T = sp.symbols("tx ty tz", real=True)  # the point of the cube, in [0, 1]^3
SIDES = ("lower", "upper")
CUBES = ("prop1_lower", "prop1_upper", "corollary_q", "corollary_r")  # the branches of enclosures.strategy_cubes


@cache
def cartesian_gram() -> tuple[sp.Matrix, sp.Matrix]:
    """(W^2, K) at the tool point p (L = 1, branch s = +1): W = diag(rho_i - p_i), K = B B^T the bars' Gram matrix
    (derivations.enclosures), M = D_u K D_u with u_i = 1/(p_i - rho_i), so W M W = K."""
    at_point = dict(zip(RHO, enclosures.point_pose()))
    w2 = sp.diag(*[sp.expand(sp.expand(-v).subs(at_point) ** 2) for v in enclosures.axial_parts()])
    k = enclosures.bar_gram().subs(at_point).applyfunc(sp.expand)
    return w2, k


@cache
def certificate_matrices() -> dict[str, sp.Matrix]:
    """Unscaled: lower K - mu^2 W^2 (congruent to M - mu^2 I), upper W^2 - mu^2 K (to mu^2 (mu^-2 I - M))."""
    w2, k = cartesian_gram()
    return {"lower": k - mu**2 * w2, "upper": w2 - mu**2 * k}


PI = sp.symbols("pi_x pi_y pi_z", real=True)  # the scaled point p / eps


@cache
def scaled_matrices() -> dict[str, sp.Matrix]:
    """The certificate matrices at p = eps pi, divided by eps, in terms of mu and pi = a + t (b - a).

    The part free of pi, 1 - mu^2 on the diagonal, is divided by eps = 1 - mu exactly (sympy.cancel); every other
    term carries a factor eps or eps^2.
    """
    point = {P[i]: eps * PI[i] for i in range(3)}
    on_cube = {PI[i]: a + T[i] * (b - a) for i in range(3)}

    def scaled(entry: sp.Expr) -> sp.Expr:
        e = entry.subs(point)
        constant = e.subs(dict.fromkeys(PI, 0))
        rest = sp.expand(e - constant)
        return (sp.cancel(constant.subs(mu, 1 - eps) / eps) + sp.expand(rest / eps)).subs(eps, 1 - mu).subs(on_cube)

    return {side: m.applyfunc(scaled) for side, m in certificate_matrices().items()}


def _scaled_point() -> dict[sp.Symbol, sp.Expr]:
    return {P[i]: eps * (a + T[i] * (b - a)) for i in range(3)}


def _q_point(chi_value: sp.Expr) -> sp.Expr:
    """p of the Q-axis point with parameter chi (Section 3.2, L = 1)."""
    return jacobian.qaxis_parametrisation()[1].subs(L, 1).subs(chi, chi_value)


def _per_eps(e: sp.Expr) -> sp.Expr:
    """e / eps, simplified with mu = 1 - eps (e of order eps as mu -> 1)."""
    return sp.simplify(e.subs(mu, 1 - eps) / eps).subs(eps, 1 - mu)


@cache
def cube_ends() -> dict[str, tuple[sp.Expr, sp.Expr]]:
    """(a, b) = (p_min, p_max)/eps of the cubes of enclosures.strategy_cubes, without cancellation as mu -> 1:
    p(chi) with chi of order eps, and p(Q*+) = rho(Q+) - 1 as (rho(Q+)^2 - 1)/(rho(Q+) + 1), rho(Q+)^2 rational in mu."""
    rho_plus = enclosures.strategy_cubes()["corollary_q"][1] + 1
    star = sp.cancel(sp.together((rho_plus**2 - 1).subs(mu, 1 - eps)) / eps).subs(eps, 1 - mu) / (rho_plus + 1)
    plus = _per_eps(_q_point((mu - 1) / 2))
    lower = {name: p_min for name, (p_min, _) in enclosures.strategy_cubes().items()}
    return {
        "prop1_lower": (_per_eps(_q_point(1 - mu)), plus),
        "prop1_upper": (_per_eps(_q_point((1 / mu - 1) / 2)), plus),
        "corollary_q": (_per_eps(_q_point((1 / mu - 1) / 2)), star),
        # mu <= mu* < 0.54: no cancellation to avoid
        "corollary_r": (lower["corollary_r"] / (1 - mu), star),
    }


w2 = sp.Symbol("w2", nonnegative=True)  # (rho_x - p_x)^2 = 1 - p_y^2 - p_z^2, enclosures.axial_squares_from_point


@cache
def joint_value() -> sp.Expr:
    """rho_x of eq. (3), branch s = +1, L = 1, in terms of p_x and w2 = 1 - p_y^2 - p_z^2."""
    rho_x = kinematics.inverse_kinematics()[0].subs(dict.fromkeys(kinematics.S, 1)).subs(L, 1)
    return sp.simplify(rho_x.subs(P[1], sp.sqrt(1 - w2 - P[2] ** 2)))


# --------------------------------------------------------------------------- claims


def _zero(e: sp.Expr) -> bool:
    return sp.simplify(sp.radsimp(sp.simplify(e))) == 0


def claims() -> Iterator[Claim]:
    yield _congruence_claim()
    yield _symmetry_claim()
    yield _scaling_claim()
    yield _largest_cube_claim()


def _congruence_claim() -> Claim:
    w2, k = cartesian_gram()
    ik = enclosures.point_pose()
    inverse = jacobian.inverse_jacobian().subs(L, 1).subs(dict(zip(RHO, ik)))
    w = w2.applyfunc(sp.sqrt)
    congruent = all(_zero(e) for e in (w * inverse * inverse.T * w - k))
    unit_diagonal = all(k[i, i] == 1 for i in range(3))
    return verdict_from(
        "certificate-congruence",
        SECTION,
        "W M W = K with W = diag(rho_i - p_i), K the bars' Gram matrix: the bounds [mu, 1/mu] as two division-free matrix inequalities",
        "transmission factors in [mu, 1/mu] iff the eigenvalues of M = J^-1 J^-T lie in [mu^2, mu^-2] (Section 4.3)",
        k,
        holds=congruent and unit_diagonal,
        method="symbolic",
        evidence=(
            "M from (5) at the inverse kinematics (3), branch s = +1, L = 1; W = diag(w_i), w_i = rho_i - p_i = sqrt(1 - p_j^2 - p_k^2) > 0 "
            "inside the cylinders; K = B B^T of derivations.enclosures (the Gram matrix of the bars) at (3): sympy.simplify(W M W - K) == 0 "
            "and diag(K) = 1. A congruence by an invertible matrix keeps the signs of the eigenvalues (Sylvester's law of inertia), "
            "so M - mu^2 I >= 0 iff K - mu^2 W^2 >= 0 and mu^-2 I - M >= 0 iff W^2 - mu^2 K >= 0"
        ),
    )


def _symmetry_claim() -> Claim:
    """W^2 and K are equivariant under permutations of the axes; so are M, the cubes and the joint box."""
    w2, k = cartesian_gram()
    ok = True
    for perm in ((1, 0, 2), (1, 2, 0)):
        swap = dict(zip(P, [P[j] for j in perm]))
        pm = sp.Matrix(3, 3, lambda i, j, perm=perm: 1 if perm[i] == j else 0)
        for m in (w2, k):
            ok &= all(_zero(e) for e in (m.xreplace(swap) - pm * m * pm.T))
    return verdict_from(
        "certificate-symmetry",
        SECTION,
        "Permuting the axes permutes M: the certificates cover t_x <= t_y <= t_z (cubes) or l_x <= l_y <= l_z (cube corners)",
        "the Orthoglide's symmetric architecture (Section 5.3)",
        "M(P p) = P M(p) P^T for every permutation matrix P",
        holds=ok,
        method="symbolic",
        evidence=(
            "sympy.simplify of W^2(P p) - P W^2(p) P^T and of K(P p) - P K(p) P^T is 0 for the transposition (x y) and "
            "the cycle (x y z), which generate all six permutations; so M = W^-1 K W^-1 is equivariant, its eigenvalues "
            "are invariant, and the cube [p_min, p_max]^3 and the joint box [rho_min, rho_max]^3 are permutation-invariant: "
            "every point has a permuted copy with sorted coordinates"
        ),
    )


def _scaling_claim() -> Claim:
    point = _scaled_point()
    scaled = scaled_matrices()
    ok = all(_zero((eps * s - u.subs(point)).subs(eps, 1 - mu)) for side in SIDES for s, u in zip(scaled[side], certificate_matrices()[side]))
    ends, plain = cube_ends(), enclosures.strategy_cubes()
    rows = []
    for name in CUBES:
        same = all(_zero((1 - mu) * x - y) for x, y in zip(ends[name], plain[name]))
        ok &= same
        rows.append(f"{name.replace('_', ' ')}: (1 - mu)(a, b) = (p_min, p_max) {'proved' if same else 'FAILS'}")
    # the branches of chi2 = min(1 - mu, (1/mu - 1)/2) switch at mu = 1/2 only
    switch = sp.factor((1 / mu - 1) / 2 - (1 - mu))
    ok &= switch == sp.factor((2 * mu - 1) * (mu - 1) / (2 * mu))
    return verdict_from(
        "certificate-scaling",
        SECTION,
        "The certificate matrices and cube ends scaled by eps = 1 - mu, without cancellation",
        "the cube shrinks to the isotropic point as mu -> 1 (Section 5.3)",
        "B(p) = eps B~(pi), p = eps pi; (p_min, p_max) = eps (a, b)",
        holds=ok,
        method="symbolic",
        evidence=(
            "sympy.simplify(eps B~ - B(eps pi)) == 0 for both matrices; the cubes (p_min, p_max) of derivations.enclosures: "
            + "; ".join(rows)
            + f"; chi2 = min(1 - mu, (1/mu - 1)/2) of (16): (1/mu - 1)/2 - (1 - mu) = {sp.sstr(switch)}, so 1 - mu below mu = 1/2 "
            "and (1/mu - 1)/2 above"
        ),
    )


def _largest_cube_claim() -> Claim:
    """W_rho's limits from the cube ends: rho(Q-) = rho_x(p(Q-), 2 p(Q-)^2), rho(Q+) = rho_x(p(Q*+), 0) = 1 + p(Q*+)."""
    rho_of_chi = jacobian.qaxis_parametrisation()[2].subs(L, 1)
    cubes = enclosures.strategy_cubes()
    p_star = cubes["corollary_q"][1]
    rows, ok = [], True
    for name, chi2 in (("prop1_lower", 1 - mu), ("prop1_upper", (1 / mu - 1) / 2)):
        p_min = cubes[name][0]
        at_vertex = _zero(joint_value().subs({P[0]: p_min, w2: 1 - 2 * p_min**2}) - rho_of_chi.subs(chi, chi2))
        ok &= at_vertex
        rows.append(f"mu {'<=' if name == 'prop1_lower' else '>='} 1/2: rho_x(p(Q-), 1 - 2 p(Q-)^2) = rho(Q-) {at_vertex}")
    star = _zero(joint_value().subs({P[0]: p_star, w2: 1}) - (p_star + 1)) and cubes["corollary_r"][1] == p_star
    ok &= star
    rows.append(f"rho_x(p(Q*+), 1) = 1 + p(Q*+) = rho(Q+) {star}")
    return verdict_from(
        "certificate-largest-cube",
        SECTION,
        "Proposition 2's W_rho from the cube ends: rho_min = rho_x at Q-, rho_max = 1 + p(Q*+), the joint value at (p(Q*+), 0, 0)",
        "p(Q*+) = rho(Q+) - 1 (Proposition 2); rho(Q-) of (38)",
        "; ".join(rows),
        holds=ok,
        method="symbolic",
        evidence=(
            "eq. (3), branch s = +1, L = 1, as rho_x(p_x, w2) with w2 = 1 - p_y^2 - p_z^2; p(Q-) and p(Q*+) = rho(Q+) - 1 from "
            "derivations.enclosures.strategy_cubes; rho(Q-) = rho(chi2) of the Q-axis parametrisation (Section 3.2) on both "
            "branches of chi2 (16): sympy.simplify of the differences is 0. The certificate of Proposition 2 takes rho_min and "
            "rho_max in these forms"
        ),
    )


# --------------------------------------------------------------------------- generated code


ARGS_DOC = (
    "the bound mu of the transmission factors, 0 < mu < 1",
    "the cube's lower end divided by 1 - mu (a scaled_cube function gives it)",
    "the cube's upper end divided by 1 - mu",
    "the point's place t_x in [0, 1] between the cube's ends, along x",
    "the same along y",
    "the same along z",
)


def module() -> Module:
    args = (mu, a, b, *T)
    names = ("mu", "a", "b", "tx", "ty", "tz")
    scaled = scaled_matrices()
    functions = [
        Function(
            f"{side}_matrix",
            args,
            scaled[side],
            (
                f"{'K - mu^2 W^2' if side == 'lower' else 'W^2 - mu^2 K'} at p = (1 - mu)(a + t (b - a)), divided by 1 - mu.\n\n"
                f"Positive semidefinite iff {'M - mu^2 I' if side == 'lower' else 'mu^-2 I - M'} is, M = J^-1 J^-T (W M W = K, L = 1):\n"
                f"the transmission factors are {'at most 1/mu' if side == 'lower' else 'at least mu'} at the point."
            ),
            names,
            ARGS_DOC,
            "the 3x3 matrix as a tuple of rows, each entry a ball (or a model) enclosing its value",
        )
        for side in SIDES
    ]
    what = {
        "prop1_lower": "Proposition 1 for mu <= 1/2 (chi2 = 1 - mu)",
        "prop1_upper": "Proposition 1 for mu >= 1/2 (chi2 = (1/mu - 1)/2)",
        "corollary_q": "the Corollary for mu >= mu* (rho_min the Q- bound of (36b))",
        "corollary_r": "the Corollary for mu <= mu* (rho_min the R- bound of (36b))",
    }
    for name in CUBES:
        functions.append(
            Function(
                f"{name}_scaled_cube",
                (mu,),
                cube_ends()[name],
                f"(a, b) = (p_min, p_max)/(1 - mu) of the cube of {what[name]}.",
                ("mu",),
                (ARGS_DOC[0],),
                "(a, b): the cube's ends divided by 1 - mu, in units of L",
            )
        )
    x = sp.Symbol("x", positive=True)
    functions.append(
        Function(
            "transmission_factor",
            (x,),
            1 / sp.sqrt(x),
            "The transmission factor of an eigenvalue x of M = J^-1 J^-T: 1/sqrt(x) (Section 4.3, claim sec4.3-transmission-factors).",
            ("x",),
            ("an eigenvalue of M = J^-1 J^-T, x > 0",),
            "the transmission factor 1/sqrt(x)",
        )
    )
    functions.append(
        Function(
            "joint_value",
            (P[0], w2),
            joint_value(),
            "rho_x of eq. (3), branch s = +1, L = 1, with w2 = 1 - p_y^2 - p_z^2 (>= 0).",
            ("px", "w2"),
            ("the tool point's coordinate p_x, in units of L", "1 - p_y^2 - p_z^2 >= 0 (the squared axial part (rho_x - p_x)^2)"),
            "the joint value rho_x, in units of L",
        )
    )
    return Module(
        name="propositions",
        source="propositions",
        doc=(
            "The matrices and closed forms of the certificates of Propositions 1-2 and the Corollary (Section 5.3),\n"
            "for python-flint arb balls and for the Taylor models of orthoglide_sym.certify.taylor (L = 1)."
        ),
        functions=tuple(functions),
        backend="arb",
    )

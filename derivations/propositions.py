"""The matrices and closed forms the certificates of Propositions 1-2 and the Corollary evaluate (Section 5.3).

Certifying that the transmission factors lie in [mu, 1/mu] means showing M - mu^2 I >= 0 and
mu^-2 I - M >= 0 for M = J^-1 J^-T (positive semidefinite). Two exact rewritings make the enclosures tight:

* Congruence by W = diag(rho_i - p_i) = diag(w_i), w_i = sqrt(1 - p_j^2 - p_k^2) (L = 1, branch s = +1 of (3)):
  W J^-1 = Q with rows (w_i e_i - p + p_i e_i), so W M W = Q Q^T, whose diagonal is 1 and whose
  off-diagonal entries are p_k^2 - p_i w_i - p_j w_j. Hence M - mu^2 I >= 0 iff Q Q^T - mu^2 W^2 >= 0, and
  mu^-2 I - M >= 0 iff W^2 - mu^2 Q Q^T >= 0: no divisions, no 1/w.
* Scaling by eps = 1 - mu: the cubes shrink to the isotropic point like eps, so p = eps pi with pi of
  order 1, and both matrices are eps times a matrix whose entries stay of order 1 as mu -> 1 (the
  cancellation of 1 - mu^2 against eps is done here, symbolically, not in ball arithmetic).

A cube is [p_min, p_max]^3 = eps [a, b]^3; a point of it is pi = a + t (b - a), t in [0, 1]^3. The cube ends
a, b are derived for Proposition 1 (the Q-axis technique, eq. 16, on either side of mu = 1/2 where chi2
changes branch) and for the Corollary (p(Q*+) = rho(Q+) - 1, and the Q-axis point at the lower limit of
(36b): the Q- bound for mu >= mu*, the R- bound below), each checked against its unscaled form.
Proposition 2 uses the joint limits rho(Q-), rho(Q+) of (38), p(Q-), p(Q*+) and the inverse kinematics (3).
The functions are printed for python-flint arb (exact constants), for the runtime's certificates.
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import cache

import sympy as sp

from . import critical_points as cp
from . import global_indices as gi
from . import jacobian, kinematics, printed
from .claims import Claim, verdict_from
from .codegen import Function, Module
from .model import RHO, L, P, chi

SECTION = "5.3"
mu = printed.mu
eps = sp.Symbol("epsilon", positive=True)  # 1 - mu
a, b = sp.symbols("a b", real=True)  # the scaled cube ends p_min/eps, p_max/eps
T = sp.symbols("tx ty tz", real=True)  # the point of the cube, in [0, 1]^3
SIDES = ("lower", "upper")
BRANCHES = {"prop1": ("below_half", "above_half"), "corollary": ("r_bound", "q_bound")}


@cache
def joint_space_gram() -> tuple[sp.Matrix, sp.Matrix]:
    """(W, Q Q^T) at the point p (L = 1, branch s = +1), from the derived (5) and (3): W M W = Q Q^T."""
    ik = kinematics.inverse_kinematics().subs(dict.fromkeys(kinematics.S, 1)).subs(L, 1)
    inverse = jacobian.inverse_jacobian().subs(L, 1).subs(dict(zip(RHO, ik)))
    w = sp.diag(*[sp.simplify(ik[i] - P[i]) for i in range(3)])
    q = (w * inverse).applyfunc(sp.simplify)
    return w, (q * q.T).applyfunc(lambda e: sp.simplify(sp.expand(e)))


@cache
def certificate_matrices() -> dict[str, sp.Matrix]:
    """Unscaled: lower Q Q^T - mu^2 W^2 (congruent to M - mu^2 I), upper W^2 - mu^2 Q Q^T (to mu^2 (mu^-2 I - M))."""
    w, g = joint_space_gram()
    w2 = w.applyfunc(lambda e: sp.expand(e**2))
    return {"lower": g - mu**2 * w2, "upper": w2 - mu**2 * g}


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


CHI2 = {"below_half": 1 - mu, "above_half": (1 / mu - 1) / 2}  # eq. (16): chi2 = min(1 - mu, (1/mu - 1)/2), switch at mu = 1/2


def _per_eps(e: sp.Expr) -> sp.Expr:
    """e / eps, simplified with mu = 1 - eps (e of order eps as mu -> 1, e.g. p(chi) with chi of order eps)."""
    return sp.simplify(e.subs(mu, 1 - eps) / eps).subs(eps, 1 - mu)


@cache
def cube_ends() -> dict[tuple[str, str], tuple[sp.Expr, sp.Expr]]:
    """(a, b) = (p_min, p_max)/eps of the cube of `kind` on each branch; unscaled forms in `unscaled_cube_ends`."""
    lim = gi.symmetric_limits()
    rho_plus = lim["Q+"]
    # p(Q*+) = rho(Q+) - 1 = (rho(Q+)^2 - 1)/(rho(Q+) + 1): rho(Q+)^2 - 1 is rational in mu and vanishes at mu = 1
    star = sp.cancel(sp.together((rho_plus**2 - 1).subs(mu, 1 - eps)) / eps).subs(eps, 1 - mu) / (rho_plus + 1)
    upper_plus = _per_eps(_q_point((mu - 1) / 2))
    return {
        ("prop1", "below_half"): (_per_eps(_q_point(CHI2["below_half"])), upper_plus),
        ("prop1", "above_half"): (_per_eps(_q_point(CHI2["above_half"])), upper_plus),
        # the Q- bound of (36b) is the joint value of the Q-axis point chi = (1/mu - 1)/2 (global_indices.symmetric_limits)
        ("corollary", "q_bound"): (_per_eps(_q_point(CHI2["above_half"])), star),
        ("corollary", "r_bound"): (cp.coordinate_of_limit("Q").subs(printed.r, lim["R-"]) / (1 - mu), star),
    }


@cache
def unscaled_cube_ends() -> dict[tuple[str, str], tuple[sp.Expr, sp.Expr]]:
    """(p_min, p_max) as the paper defines them: vertices Q-, Q+ of the Q-axis technique; Q-, Q*+ for the Corollary."""
    lim = gi.symmetric_limits()
    star = lim["Q+"] - 1
    upper_plus = _q_point((mu - 1) / 2)
    vertex = cp.coordinate_of_limit("Q")
    return {
        ("prop1", "below_half"): (_q_point(CHI2["below_half"]), upper_plus),
        ("prop1", "above_half"): (_q_point(CHI2["above_half"]), upper_plus),
        ("corollary", "q_bound"): (vertex.subs(printed.r, lim["Q-"]), star),
        ("corollary", "r_bound"): (vertex.subs(printed.r, lim["R-"]), star),
    }


@cache
def largest_cube() -> dict[str, dict[str, sp.Expr]]:
    """Proposition 2, per branch of chi2: the joint limits rho(Q-), rho(Q+) of (38), p(Q-) and p(Q*+) = rho(Q+) - 1."""
    rho_of_chi = jacobian.qaxis_parametrisation()[2].subs(L, 1)
    out = {}
    for branch, chi2 in CHI2.items():
        out[branch] = {
            "rho_min": sp.simplify(rho_of_chi.subs(chi, chi2)),
            "rho_max": gi.symmetric_limits()["Q+"],
            "p_min": _q_point(chi2),
            "p_star": gi.symmetric_limits()["Q+"] - 1,
        }
    return out


q = sp.Symbol("q", nonnegative=True)  # p_y^2 + p_z^2


@cache
def joint_value() -> sp.Expr:
    """rho_x of eq. (3), branch s = +1, L = 1, in terms of p_x and q = p_y^2 + p_z^2."""
    rho_x = kinematics.inverse_kinematics()[0].subs(dict.fromkeys(kinematics.S, 1)).subs(L, 1)
    return sp.simplify(rho_x.subs(P[1], sp.sqrt(q - P[2] ** 2)))


# --------------------------------------------------------------------------- claims


def _zero(e: sp.Expr) -> bool:
    return sp.simplify(sp.radsimp(sp.simplify(e))) == 0


def claims() -> Iterator[Claim]:
    yield _congruence_claim()
    yield _symmetry_claim()
    yield _scaling_claim()
    yield _largest_cube_claim()


def _congruence_claim() -> Claim:
    w, g = joint_space_gram()
    ik = kinematics.inverse_kinematics().subs(dict.fromkeys(kinematics.S, 1)).subs(L, 1)
    inverse = jacobian.inverse_jacobian().subs(L, 1).subs(dict(zip(RHO, ik)))
    gram = inverse * inverse.T
    congruent = all(_zero(e) for e in (w * gram * w - g))
    unit_diagonal = all(g[i, i] == 1 for i in range(3))
    return verdict_from(
        "certificate-congruence",
        SECTION,
        "W M W = Q Q^T with W = diag(rho_i - p_i): the bounds [mu, 1/mu] as two division-free matrix inequalities",
        "transmission factors in [mu, 1/mu] iff the eigenvalues of M = J^-1 J^-T lie in [mu^2, mu^-2] (Section 4.3)",
        f"Q Q^T = {sp.sstr(g)}",
        holds=congruent and unit_diagonal,
        method="symbolic",
        evidence=(
            "(5) at the inverse kinematics (3), branch s = +1, L = 1; W = diag(w_i), w_i = rho_i - p_i = sqrt(1 - p_j^2 - p_k^2) > 0 "
            "inside the cylinders; sympy.simplify(W M W - Q Q^T) == 0 for Q = W J^-1, and diag(Q Q^T) = 1. A congruence by an "
            "invertible matrix keeps the signs of the eigenvalues (Sylvester's law of inertia), so M - mu^2 I >= 0 iff "
            "Q Q^T - mu^2 W^2 >= 0 and mu^-2 I - M >= 0 iff W^2 - mu^2 Q Q^T >= 0"
        ),
    )


def _symmetry_claim() -> Claim:
    """M, W and Q Q^T are equivariant under permutations of the axes; so are the cubes and the joint box."""
    w, g = joint_space_gram()
    ok = True
    for perm in ((1, 0, 2), (1, 2, 0)):
        swap = dict(zip(P, [P[k] for k in perm]))
        pm = sp.Matrix(3, 3, lambda i, j, perm=perm: 1 if perm[i] == j else 0)
        for m in (w, g):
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
            "sympy.simplify of W(P p) - P W(p) P^T and of (Q Q^T)(P p) - P (Q Q^T)(p) P^T is 0 for the transposition (x y) and "
            "the cycle (x y z), which generate all six permutations; so M = W^-1 Q Q^T W^-1 is equivariant, its eigenvalues "
            "are invariant, and the cube [p_min, p_max]^3 and the joint box [rho_min, rho_max]^3 are permutation-invariant: "
            "every point has a permuted copy with sorted coordinates"
        ),
    )


def _scaling_claim() -> Claim:
    point = _scaled_point()
    scaled = scaled_matrices()
    ok = all(_zero((eps * s - u.subs(point)).subs(eps, 1 - mu)) for side in SIDES for s, u in zip(scaled[side], certificate_matrices()[side]))
    ends, plain = cube_ends(), unscaled_cube_ends()
    rows = []
    for key in ends:
        same = all(_zero((1 - mu) * x - y) for x, y in zip(ends[key], plain[key]))
        ok &= same
        rows.append(f"{key[0]} ({key[1].replace('_', ' ')}): (1 - mu)(a, b) = (p_min, p_max) {'proved' if same else 'FAILS'}")
    # the branches of chi2 = min(1 - mu, (1/mu - 1)/2) switch at mu = 1/2 only
    switch = sp.factor(CHI2["above_half"] - CHI2["below_half"])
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
            "sympy.simplify(eps B~ - B(eps pi)) == 0 for both matrices; "
            + "; ".join(rows)
            + f"; chi2 = min(1 - mu, (1/mu - 1)/2) of (16): (1/mu - 1)/2 - (1 - mu) = {sp.sstr(switch)}, so 1 - mu below mu = 1/2 "
            "and (1/mu - 1)/2 above; p(Q*+) = rho(Q+) - 1 is written (rho(Q+)^2 - 1)/(rho(Q+) + 1), rho(Q+)^2 rational in mu"
        ),
    )


def _largest_cube_claim() -> Claim:
    rows, ok = [], True
    for branch, v in largest_cube().items():
        at_vertex = _zero(joint_value().subs({P[0]: v["p_min"], q: 2 * v["p_min"] ** 2}) - v["rho_min"])
        star = _zero(joint_value().subs({P[0]: v["p_star"], q: 0}) - v["rho_max"])
        ok &= at_vertex and star
        rows.append(f"mu {'<=' if branch == 'below_half' else '>='} 1/2: rho(Q-) = rho_x(p(Q-), 2 p(Q-)^2) {at_vertex}, rho(Q+) = rho_x(p(Q*+), 0) {star}")
    return verdict_from(
        "certificate-largest-cube",
        SECTION,
        "Proposition 2's closed forms: Q- has the joint value rho(Q-), the face point (p(Q*+), 0, 0) the joint value rho(Q+)",
        "p(Q*+) = rho(Q+) - 1 (Proposition 2); rho(Q-) of (38)",
        "; ".join(rows),
        holds=ok,
        method="symbolic",
        evidence=(
            "eq. (3), branch s = +1, L = 1, as rho_x(p_x, q) with q = p_y^2 + p_z^2: sympy.simplify of rho_x(p(Q-), 2 p(Q-)^2) - rho(Q-) "
            "and of rho_x(p(Q*+), 0) - rho(Q+) is 0 on both branches of chi2 (16); these are the equalities the lemma of the "
            "certificate of Proposition 2 uses"
        ),
    )


# --------------------------------------------------------------------------- generated code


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
                f"{'Q Q^T - mu^2 W^2' if side == 'lower' else 'W^2 - mu^2 Q Q^T'} at p = (1 - mu)(a + t (b - a)), divided by 1 - mu.\n\n"
                f"Positive semidefinite iff {'M - mu^2 I' if side == 'lower' else 'mu^-2 I - M'} is, M = J^-1 J^-T (W M W = Q Q^T, L = 1):\n"
                f"the transmission factors are {'at most 1/mu' if side == 'lower' else 'at least mu'} at the point."
            ),
            names,
        )
        for side in SIDES
    ]
    what = {
        ("prop1", "below_half"): "Proposition 1 for mu <= 1/2 (chi2 = 1 - mu)",
        ("prop1", "above_half"): "Proposition 1 for mu >= 1/2 (chi2 = (1/mu - 1)/2)",
        ("corollary", "q_bound"): "the Corollary for mu >= mu* (rho_min the Q- bound of (36b))",
        ("corollary", "r_bound"): "the Corollary for mu <= mu* (rho_min the R- bound of (36b))",
    }
    for (kind, branch), ends in cube_ends().items():
        functions.append(
            Function(
                f"{kind}_cube_{branch}",
                (mu,),
                ends,
                f"(a, b) = (p_min, p_max)/(1 - mu) of the cube of {what[kind, branch]}.",
                ("mu",),
            )
        )
    for branch, values in largest_cube().items():
        functions.append(
            Function(
                f"largest_cube_{branch}",
                (mu,),
                tuple(values.values()),
                f"(rho_min, rho_max, p_min, p_star) of Proposition 2 for mu {'<=' if branch == 'below_half' else '>='} 1/2: the joint limits\n"
                "rho(Q-), rho(Q+) of (38), p(Q-) and p(Q*+) = rho(Q+) - 1.",
                ("mu",),
            )
        )
    lim = gi.symmetric_limits()
    functions.append(
        Function(
            "lower_limit_difference",
            (mu,),
            lim["Q-"] - lim["R-"],
            "Q- bound minus R- bound of (36b): the Corollary's rho_min is the Q- bound where it is >= 0, the R- bound where <= 0.",
            ("mu",),
        )
    )
    functions.append(Function("joint_value", (P[0], q), joint_value(), "rho_x of eq. (3), branch s = +1, L = 1, with q = p_y^2 + p_z^2.", ("px", "q")))
    return Module(
        name="propositions",
        source="propositions",
        doc=(
            "The matrices and closed forms of the certificates of Propositions 1-2 and the Corollary (Section 5.3),\n"
            "for python-flint arb balls and for Taylor models built on them (L = 1)."
        ),
        functions=tuple(functions),
        backend="arb",
    )

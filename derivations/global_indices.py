"""Section 5.2: global transmission indices over the joint-bounded workspace W_rho (eqs. 27-36, mu*).

The closed forms come from the critical points of `critical_points`; statements that the
paper proves by "detailed investigation" (which point is critical where) are checked here
at 30 digits by a one-dimensional search along the symmetric edges and face diagonals of
the joint box (numpy, lambdified from the derivations), and in the test suite by brute force over the whole of W_rho.
L = 1 throughout; mu is the symmetric bound [mu, 1/mu] of (35).
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import cache

import mpmath
import numpy as np
import sympy as sp

from . import critical_points as cp
from . import jacobian, numeric, printed
from .claims import Claim, check_equal, compare, rounds_to, text, verdict_from
from .codegen import Function, Module
from .model import RHO, L, chi

SECTION = "5.2"
r, mu = printed.r, printed.mu
rho_min, rho_max = printed.rho_min, printed.rho_max
DIGITS = 60  # digits of the constants written to generated/constants.py
SQRT_3_2 = sp.sqrt(sp.Rational(3, 2))


# --------------------------------------------------------------------------- chi and mu at the points


@cache
def chi_q() -> sp.Expr:
    """chi at the Q point of joint value r (both Q+ and Q-)."""
    return jacobian.qaxis_chi_of_rho().subs({jacobian.r: r}).subs(L, 1)


@cache
def rho_q_of_chi() -> sp.Expr:
    return jacobian.qaxis_parametrisation()[2].subs(L, 1)


@cache
def rho_r_of_chi() -> sp.Expr:
    """Joint value rho_x of the R point with parameter chi."""
    _, rho = cp.pose("R")
    return sp.simplify(rho[0].subs(cp.a, cp.coordinate_of_chi("R")))


@cache
def chi_r() -> sp.Expr:
    """chi at the R point of joint value r."""
    return jacobian.chi_through_isotropic_point(rho_r_of_chi(), r, sp.sqrt(2 - r**2))


@cache
def point_mu() -> dict[str, sp.Expr]:
    """Closed forms of the transmission factors that (31)-(34) use, from the derived singular values.

    On the Q axis the singular values are 1 + 2chi (along the axis) and 1 - chi; chi > 0 at Q-
    (rho_min < 1), chi < 0 at Q+. At R the smallest singular value is 1 - chi.
    """
    cq_min, cq_max = chi_q().subs(r, rho_min), chi_q().subs(r, rho_max)
    return {
        "Q-": 1 / (1 + 2 * cq_min),  # mu_min at Q-: largest singular value 1 + 2chi (chi > 0)
        "Q+ min": 1 / (1 - cq_max),  # mu_min at Q+: largest singular value 1 - chi (chi < 0)
        "Q+ max": 1 / (1 + 2 * cq_max),  # mu_max at Q+
        "Q- max": 1 / (1 - cq_min),  # mu_max at Q-
        "R- max": 1 / (1 - chi_r().subs(r, rho_min)),  # mu_max at R-: smallest singular value 1 - chi
    }


# --------------------------------------------------------------------------- searches along the symmetric curves


def edge_minimum(r_low: float, r_high: float) -> tuple[float, float]:
    """Lowest transmission factor on the edge rho = (r_low, r_low, t), t in [r_low, r_high]."""
    return numeric.curve_extreme("edge-", r_low, r_high, "min")


def face_diagonal_minimum(r_low: float, r_high: float) -> tuple[float, float]:
    """Lowest transmission factor on the face diagonal rho = (r_low, t, t), t in [r_low, r_high]."""
    return numeric.curve_extreme("face-", r_low, r_high, "min")


# --------------------------------------------------------------------------- the curves and constants


@cache
def qq_curve() -> tuple[sp.Expr, sp.Expr]:
    """(28a): mu_min(Q-) = mu_min(Q+) with chi = chi(Q-) > 0 gives chi(Q+) = -2chi."""
    return rho_q_of_chi(), rho_q_of_chi().subs(chi, -2 * chi)


@cache
def rq_curve() -> tuple[sp.Expr, sp.Expr]:
    """(30a): mu_max(R-) = mu_max(Q+) with chi = chi(Q+) < 0 gives chi(R-) = -2chi."""
    return sp.simplify(rho_r_of_chi().subs(chi, -2 * chi)), rho_q_of_chi()


@cache
def symmetric_limits() -> dict[str, sp.Expr]:
    """Joint limits for the symmetric specification over W_rho, as derived (compare (36a), (36b))."""
    return {
        # Q+: mu_max = 1/(1+2chi) <= 1/mu and mu_min = 1/(1-chi) >= mu; the first binds (see eq36a claim)
        "Q+": sp.simplify(rho_q_of_chi().subs(chi, (mu - 1) / 2)),
        # Q-: mu_min = 1/(1+2chi) >= mu
        "Q-": sp.simplify(rho_q_of_chi().subs(chi, (1 / mu - 1) / 2)),
        # R-: mu_max = 1/(1-chi) <= 1/mu
        "R-": sp.simplify(rho_r_of_chi().subs(chi, 1 - mu)),
    }


@cache
def mu_star_polynomial() -> sp.Poly:
    """The minimal polynomial of mu*: the irreducible factor of (Q- bound)^2 - (R- bound)^2 that vanishes there."""
    lim = symmetric_limits()
    numerator = sp.numer(sp.together(lim["Q-"] ** 2 - lim["R-"] ** 2))
    difference = sp.lambdify(mu, lim["Q-"] - lim["R-"], "mpmath")
    for factor, _ in sp.factor_list(sp.Poly(sp.expand(numerator), mu))[1]:
        if any(z.is_real and 1 / sp.Integer(3) < z < 1 and abs(difference(z)) < 1e-12 for z in sp.Poly(factor, mu).nroots(n=30)):
            return sp.Poly(factor, mu)
    raise ArithmeticError("the Q- and R- bounds of (36b) do not meet in (1/3, 1)")


@cache
def strategy1_threshold() -> sp.Expr:
    """mu at which strategy 1's upper joint limit 1 + p(Q+) reaches sqrt(3/2) (Section 5.3), in closed form."""
    p_of_chi = jacobian.qaxis_parametrisation()[1].subs(L, 1)
    roots = sp.solve(sp.Eq(1 + p_of_chi.subs(chi, (mu - 1) / 2), SQRT_3_2), mu)
    return next(sp.radsimp(e) for e in roots if 0 < sp.N(e) < 1)


@cache
def constants() -> dict[str, tuple[mpmath.mpf, str]]:
    """Every named constant of Sections 5.2-5.3 at DIGITS digits, with the equation it solves."""
    with mpmath.workdps(DIGITS + 15):
        coefficients = [mpmath.mpf(int(c)) for c in mu_star_polynomial().all_coeffs()]
        roots = mpmath.polyroots(coefficients, maxsteps=200, extraprec=200)
        lim = {k: sp.lambdify(mu, v, modules="mpmath") for k, v in symmetric_limits().items()}
        # squaring admits a root where the Q- bound is negative (mu < 1/3): keep the one where the bounds meet unsquared
        star = next(
            mpmath.re(z)
            for z in roots
            if abs(mpmath.im(z)) < mpmath.mpf(10) ** -DIGITS and abs(lim["Q-"](mpmath.re(z)) - lim["R-"](mpmath.re(z))) < mpmath.mpf(10) ** -DIGITS
        )
        s_top, r_top, q_top = (sp.lambdify(r, _largest(kind), modules="mpmath") for kind in ("S", "R", "Q"))
        rho_sr = mpmath.findroot(lambda x: s_top(x) - r_top(x), mpmath.mpf("0.11"))
        rho_rq = mpmath.findroot(lambda x: r_top(x) - q_top(x), mpmath.mpf("0.22"))
        threshold = sp.N(strategy1_threshold(), DIGITS + 15)
        return {
            "mu_star": (star, f"root of {text(mu_star_polynomial().as_expr())} = 0 where the Q- and R- bounds of (36b) meet (not squared)"),
            "rho_SR": (rho_sr, "largest singular value at S- equals that at R- (the point formulas (26), (22))"),
            "rho_RQ": (rho_rq, "largest singular value at R- (22) equals 1 + 2chi at Q- (7)"),
            "mu_min_at_rho_SR": (1 / s_top(rho_sr), "1/lambda_max at S- for rho_min = rho_SR"),
            "mu_min_at_rho_RQ": (1 / r_top(rho_rq), "1/lambda_max at R- for rho_min = rho_RQ"),
            "rho_min_at_mu_star": (lim["R-"](star), "mu*/sqrt(mu*^2 - 2mu* + 2), eq. (36b) at mu*"),
            "rho_max_at_mu_star": (lim["Q+"](star), "(3 - mu*)/sqrt(2mu*^2 - 4mu* + 6), eq. (36a) at mu*"),
            "mu_strategy1_singular": (
                mpmath.mpf(str(threshold)),
                f"{text(strategy1_threshold())}: strategy 1's rho_max = 1 + p(Q+) reaches sqrt(3/2), Section 5.3",
            ),
        }


def _largest(kind: str) -> sp.Expr:
    """The largest singular value at the '-' point of `kind` as a function of r (from the derived spectra)."""
    values = [v.subs(chi, cp.chi_of_limit(kind)) for v in cp.singular_values_in_chi(kind)]
    probe = {v: sp.N(v.subs(r, sp.Rational(1, 5)), 20) for v in values}
    return max(values, key=lambda v: probe[v])


def digits(value: mpmath.mpf, n: int) -> str:
    with mpmath.workdps(n + 10):
        return mpmath.nstr(value, n, min_fixed=-mpmath.inf, max_fixed=mpmath.inf)


# --------------------------------------------------------------------------- claims


def claims() -> Iterator[Claim]:
    yield from _claims_27()
    yield from _curve_claims()
    yield _singular_free_claim()
    yield from _neighbourhood_claims()
    yield from _symmetric_claims()


def _against_printed(printed_values: dict[str, str]) -> tuple[list[str], bool]:
    """Each named constant against its printed rounding: (rows for the record, all agree)."""
    rows, ok = [], True
    for key, printed_value in printed_values.items():
        value, meaning = constants()[key]
        ok &= rounds_to(digits(value, 30), printed_value)
        rows.append(f"{key} = {digits(value, 25)} (printed {printed_value}; {meaning})")
    return rows, ok


def _claims_27() -> Iterator[Claim]:
    # (a) which singular value is critical at Q-/Q+: on (0,1) resp. (1, sqrt(3/2))
    at_minus = sp.N((1 + 2 * chi_q()).subs(r, sp.Rational(1, 2))) > sp.N((1 - chi_q()).subs(r, sp.Rational(1, 2)))
    at_plus = sp.N((1 - chi_q()).subs(r, sp.Rational(6, 5))) > sp.N((1 + 2 * chi_q()).subs(r, sp.Rational(6, 5)))
    # (b) are R- and S- the minimisers on their regions? 1-D searches along the symmetric edge and face diagonal
    rows, worst = [], (0.0, None)
    for lo in (0.05, 0.15, 0.2):
        hi = 1.2
        at_s = float(1 / sp.N(_largest("S").subs(r, sp.Float(lo, 30)), 30))
        at_r = float(1 / sp.N(_largest("R").subs(r, sp.Float(lo, 30)), 30))
        edge, t_edge = edge_minimum(lo, hi)
        face, t_face = face_diagonal_minimum(lo, hi)
        rows.append(
            f"rho_min={lo}: S- {at_s:.8f}, R- {at_r:.8f}; edge (r,r,{t_edge:.6f}) {edge:.8f}, "
            f"face diagonal (r,{t_face:.6f},{t_face:.6f}) {face:.8f}"
        )
    # the largest shortfall of the point formulas over rho_min, and where the true minimiser joins Q-
    q_top = sp.lambdify(r, _largest("Q"), "numpy")
    s_top, r_top = (sp.lambdify(r, _largest(k), "numpy") for k in ("S", "R"))
    joins = switch = None
    for lo in np.linspace(0.01, 0.3, 30):
        edge, face = edge_minimum(lo, 1.2)[0], face_diagonal_minimum(lo, 1.2)[0]
        best = min(edge, face)
        if switch is None and edge < face:
            switch = round(float(lo), 3)
        point = 1 / max(s_top(lo), r_top(lo), q_top(lo))
        if point - best > worst[0]:
            worst = (float(point - best), round(float(lo), 4))
        if joins is None and best >= 1 / q_top(lo) - 1e-12:
            joins = round(float(lo), 3)
    rows.append(f"scan of rho_min in [0.01, 0.3] (step 0.01): the minimum over W_rho is the vertex Q- from rho_min ~ {joins} "
                f"(not rho_RQ), and the face-diagonal minimum gives way to the edge minimum from rho_min ~ {switch} (not rho_SR); see tests")
    points_are_minima = worst[0] < 1e-10
    holds = at_minus == (printed.EQ27_SUBSCRIPTS["Q-"] == 1) and at_plus == (printed.EQ27_SUBSCRIPTS["Q+"] == 2) and points_are_minima
    yield verdict_from(
        "eq27",
        SECTION,
        "Global mu_min over W_rho: piecewise over the critical points S-, R-, Q-, Q+",
        "; ".join(f"1/lambda_{printed.EQ27_SUBSCRIPTS[k]}({k}) on rho_min in {v}" for k, v in printed.EQ27_REGIONS.items()),
        "mu_min = 1/(1+2chi) at Q- (lambda_1), 1/(1-chi) at Q+ (lambda_2); below rho_RQ the minimum lies on the edge "
        "rho_i = rho_j = rho_min or the face diagonal rho_i = rho_min, rho_j = rho_k, not at R-, S-",
        holds=holds,
        method="numeric",
        corrected=(
            "Q- row: 1/lambda_1(Q-) (lambda_1 = 1 + 2chi is the largest singular value there, chi > 0); Q+ row: 1/lambda_2(Q+) "
            "(1 - chi is the largest, chi < 0). S- and R- rows: the minimum is attained on the face diagonal through S- "
            "and on the edge through R-, at points off the paper's S- and R- (largest shortfall "
            f"{worst[0]:.4g} at rho_min = {worst[1]})"
        ),
        evidence=(
            f"at Q- (r = 1/2) 1 + 2chi > 1 - chi is {at_minus}; at Q+ (r = 6/5) 1 - chi > 1 + 2chi is {at_plus}: the printed "
            "subscripts of the Q rows are swapped (as is the 'respectively' in the text defining phi_QQ; (28a) itself uses the "
            "right pairing). Search (dense scan + golden section, double precision) along the symmetric curves of the joint box (rho_max = 1.2): "
            + "; ".join(rows)
            + f". Singular values at Q in chi: {text(cp.singular_values_in_chi('Q'))}"
        ),
    )
    rows, ok = _against_printed(printed.EQ27_CONSTANTS)
    yield verdict_from(
        "eq27-constants",
        SECTION,
        "The separating constants rho_SR, rho_RQ and mu_min at them",
        ", ".join(f"{k} = {v}" for k, v in printed.EQ27_CONSTANTS.items()),
        "; ".join(rows),
        holds=ok,
        method="numeric",
        evidence=(
            "mpmath.findroot at 75 digits on the derived point formulas; each printed value is the rounding of the computed one. "
            "They are crossings of the point formulas, which by eq27 are not the exact minima below rho_RQ"
        ),
    )


def _explicit_curve_claim(id, title, printed_explicit, curve, explicit, domain, chi_ends, printed_ends, printed_mu, how) -> Claim:
    """An explicit form of phi_QQ / phi_RQ: elimination of chi, end points, and the range of mu along the curve."""
    check = check_equal(printed_explicit, explicit, domain)
    ends = [tuple(sp.simplify(e.subs(chi, c)) for e in curve) for c in chi_ends]
    mu_ends = [sp.limit(printed_mu[0], chi, c, "+" if c < 0 else "-") for c in chi_ends]
    ends_ok = all(sp.simplify(a - b) == 0 for e, f in zip(ends, printed_ends) for a, b in zip(e, f))
    return verdict_from(
        id,
        SECTION,
        title,
        printed_explicit,
        explicit,
        holds=check.equal and ends_ok and tuple(mu_ends) == printed_mu[1],
        method=check.method,
        evidence=f"elimination: {how}: {check.evidence}; end points at chi = {text(list(chi_ends))}: {text(ends)}; mu along the curve runs {text(mu_ends)}",
    )


def _curve_claims() -> Iterator[Claim]:
    lo_q, hi_q = qq_curve()
    c28a = compare(
        "eq28a",
        SECTION,
        "phi_QQ in parametric form (mu_min at Q- equals mu_min at Q+)",
        sp.Matrix([printed.EQ28A[0], printed.EQ28A[1]]),
        sp.Matrix([lo_q, hi_q]),
        derivation="1/(1+2chi(Q-)) = 1/(1-chi(Q+)) gives chi(Q+) = -2chi(Q-); rho = rho(chi) of Section 3.2",
        domain={chi: (0, sp.Rational(1, 4))},
    )
    yield c28a
    yield _explicit_curve_claim(
        "eq28b", "phi_QQ in explicit form, rho_min in (sqrt(0.5), 1), end points and mu along it", printed.EQ28B,
        (lo_q, hi_q), hi_q.subs(chi, chi_q().subs(r, rho_min)) ** 2, {rho_min: (sp.Rational(72, 100), sp.Rational(99, 100))},
        printed.EQ28A[2], printed.EQ28_ENDS, printed.EQ28_MU, "chi = chi(Q-) as a function of rho_min substituted into rho_max(chi)^2 of (28a)",
    )
    lo_r, hi_r = rq_curve()
    yield compare(
        "eq30a",
        SECTION,
        "phi_RQ in parametric form (mu_max at R- equals mu_max at Q+)",
        sp.Matrix([printed.EQ30A[0], printed.EQ30A[1]]),
        sp.Matrix([lo_r, hi_r]),
        derivation="1/(1-chi(R-)) = 1/(1+2chi(Q+)) gives chi(R-) = -2chi(Q+); rho_R(chi), rho_Q(chi) from the poses",
        domain={chi: (-sp.Rational(1, 2), 0)},
    )
    yield _explicit_curve_claim(
        "eq30b", "phi_RQ in explicit form, rho_max in (1, sqrt(3/2)), end points and mu along it", printed.EQ30B,
        (lo_r, hi_r), lo_r.subs(chi, chi_q().subs(r, rho_max)) ** 2, {rho_max: (sp.Rational(101, 100), sp.Rational(122, 100))},
        tuple(reversed(printed.EQ30A[2])), printed.EQ30_ENDS, printed.EQ30_MU,
        "chi = chi(Q+) as a function of rho_max substituted into rho_min(chi)^2 of (30a)",
    )
    # (29): mu_max is attained at R- or Q+: compare the closed forms with a search along all symmetric curves
    rows, worst = [], 0.0
    for lo, hi in ((0.2, 1.05), (0.5, 1.15), (0.8, 1.1), (0.3, 1.2)):
        closed = max(float(sp.N(point_mu()["R- max"].subs(rho_min, lo), 30)), float(sp.N(point_mu()["Q+ max"].subs(rho_max, hi), 30)))
        found = max(numeric.curve_extreme(name, lo, hi, "max")[0] for name in numeric.CURVES)
        worst = max(worst, (found - closed) / closed)
        rows.append(f"({lo}, {hi}): closed form {closed:.10f}, search {found:.10f}")
    yield verdict_from(
        "eq29",
        SECTION,
        "Global mu_max over W_rho: 1/lambda_1 at R- below phi_RQ, at Q+ above",
        "mu_max = 1/lambda_1(R-) for rho_max in ]1, phi_RQ(rho_min)], 1/lambda_1(Q+) above",
        "max(1/(1 - chi(R-)), 1/(1 + 2chi(Q+)))",
        holds=worst < 1e-10,
        method="numeric",
        evidence=(
            "search (double precision) along the symmetric edges, face diagonals and the mixed edge (rho_min, rho_max, t) of the "
            "joint box never exceeds the larger of the two closed forms: " + "; ".join(rows) + f" (largest relative excess {worst:.3g}); "
            "the whole of W_rho is searched by brute force in tests/test_indices.py"
        ),
    )


def _singular_free_claim() -> Claim:
    """W_rho is free of the parallel singularity iff rho_max < sqrt(3/2) (for rho_min <= 1 <= rho_max)."""
    u = sp.symbols("u1:4", positive=True)  # u_i = rho_i^2
    c2 = sp.symbols("c2", positive=True)  # rho_max^2
    G = (sum(u) - 4) * sum(1 / v for v in u)  # the existence region R_L is G <= 1, eq4-region
    region_ok = sp.simplify(printed.EQ4_REGION.subs(L, 1) - G.subs({v: rho**2 for v, rho in zip(u, RHO)})) == 0
    slope = sp.simplify(sp.diff(G, u[0]) - (sum(1 / v for v in u) - (sum(u) - 4) / u[0] ** 2)) == 0
    corner = sp.simplify(G.subs(dict.fromkeys(u, c2)))
    threshold = sp.solve(sp.Eq(corner, 1), c2)
    # on {sum u >= 4} inside (0, 3/2]^3 every u_i >= 1, so dG/du_i >= 3/(3/2) - (3*3/2 - 4)/1 = 3/2 > 0
    slope_floor = sp.Rational(3, 1) / sp.Rational(3, 2) - (3 * sp.Rational(3, 2) - 4)
    holds = threshold == [sp.Rational(3, 2)] and slope_floor > 0 and region_ok and slope
    return verdict_from(
        "sec5.2-singular-free",
        SECTION,
        "The joint-limit rectangle [0, 1] x [1, sqrt(1.5)] gives singularity-free W_rho",
        "allowable joint limits (rho_min, rho_max) in [0, 1] x [1, sqrt(1.5)] for a singularity-free workspace",
        f"W_rho meets the parallel singularity iff rho_max >= sqrt(3/2): G = {text(G)} (u_i = rho_i^2) is largest at the corner, G = {text(corner)}",
        holds=holds,
        method="symbolic",
        evidence=(
            "R_L of eq. (4) is G <= 1 with G = (sum u - 4) sum 1/u. G > 0 needs sum u > 4, which inside u_i <= 3/2 forces "
            f"every u_i >= 1; there dG/du_i = sum 1/u - (sum u - 4)/u_i^2 >= 2 - 1/2 = {text(slope_floor)} > 0, so G increases "
            f"in each coordinate and is largest at u = (c2, c2, c2), where G = {text(corner)} = 1 exactly at c2 = {text(threshold)}. "
            "So the box [rho_min, rho_max]^3 (rho_max <= sqrt(3/2)) meets G = 1 only if rho_max = sqrt(3/2), on the Q-axis point P2"
        ),
    )


def _inverts_above_one(back: sp.Expr) -> bool:
    """Does `back`, a formula for mu_max evaluated at a joint bound for mu, equal mu for every mu > 1 (mu = 1 + x, x > 0)?"""
    x = sp.Symbol("x", positive=True)

    def factored(e: sp.Expr) -> sp.Expr:
        return e.replace(lambda z: z.is_Pow and z.exp.is_Rational and z.exp.q == 2, lambda z: sp.factor(z.base) ** z.exp)

    return bool(sp.simplify(factored(sp.simplify(factored(back.subs(mu, 1 + x)))) - (1 + x)) == 0)


def _neighbourhood_claims() -> Iterator[Claim]:
    chis = {"chi_Q": (printed.CHI_Q, chi_q()), "chi_R": (printed.CHI_R, chi_r())}
    for name, (paper, derived) in chis.items():
        domain = {r: (sp.Rational(3, 10), sp.Rational(95, 100))}
        same, negated = check_equal(paper, derived, domain), check_equal(paper, -derived, domain)
        yield verdict_from(
            f"eq31-{name}",
            SECTION,
            f"{name}: the auxiliary chi as a function of the joint value (text before (31), (33))",
            paper,
            derived,
            holds=same.equal,
            method=same.method if same.equal else negated.method,
            corrected=f"{name} = {text(derived)} = -(printed form)" if negated.equal else f"{name} = {text(derived)}",
            evidence=(
                "root of rho(chi)^2 = rho^2 through chi = 0 at rho = 1, regularised by the conjugate; "
                f"printed vs derived: {same.evidence}; printed vs minus derived: {negated.evidence}. "
                "The neighbourhood formulas (31), (33) are nevertheless right (claims eq31, eq33)"
            ),
        )
    mus = point_mu()
    for eq, printed_forms, derived in (
        ("31", printed.EQ31, {"Q-": mus["Q-"], "Q+": mus["Q+ min"]}),
        ("33", printed.EQ33, {"Q+": mus["Q+ max"], "R-": mus["R- max"]}),
    ):
        domain = {rho_min: (sp.Rational(1, 10), sp.Rational(95, 100)), rho_max: (sp.Rational(101, 100), sp.Rational(122, 100))}
        yield compare(
            f"eq{eq}",
            SECTION,
            f"Neighbourhood formulas ({eq}) for mu_{'min' if eq == '31' else 'max'} at " + " and ".join(printed_forms),
            sp.Matrix([printed_forms[k] for k in printed_forms]),
            sp.Matrix([derived[k] for k in printed_forms]),
            derivation="1/(singular value) at the point with chi = chi(rho) of the point (derived, not the printed chi_Q, chi_R)",
            domain=domain,
        )
    # the condition of (31): which of Q-, Q+ is smaller on either side of phi_QQ
    phi = sp.lambdify(rho_min, sp.sqrt(printed.EQ28B), "mpmath")
    samples = []
    for lo, hi in ((sp.Rational(9, 10), sp.Rational(105, 100)), (sp.Rational(9, 10), sp.Rational(12, 10)), (sp.Rational(8, 10), sp.Rational(11, 10))):
        q_minus = sp.N(mus["Q-"].subs(rho_min, lo))
        q_plus = sp.N(mus["Q+ min"].subs(rho_max, hi))
        samples.append((lo, hi, q_minus < q_plus, bool(hi < phi(lo))))
    consistent = all(a == b for _, _, a, b in samples)
    yield verdict_from(
        "eq31-condition",
        SECTION,
        "The branch condition of (31)",
        "first line if rho_max >= phi_QQ(rho_max), second otherwise",
        "first line (Q-) iff rho_min <= phi_QQ(rho_max), as in (27)",
        holds=False,
        corrected=(
            "first line (Q-) if rho_min <= phi_QQ(rho_max) (equivalently rho_max below the curve (28b) at rho_min), second (Q+) otherwise"
            if consistent
            else None
        ),
        method="numeric",
        evidence=(
            "the printed condition compares rho_max with a function of itself; sampled (rho_min, rho_max): Q- gives the smaller "
            "mu_min exactly when rho_max lies below the curve (28b), i.e. rho_min <= phi_QQ(rho_max) as in (27): "
            + "; ".join(f"({text(a)}, {text(b)}): Q- < Q+ {c}, below curve {d}" for a, b, c, d in samples)
            + f" (consistent: {consistent})"
        ),
    )
    # (32), (34): inverses, with their domains
    inverses = {
        "32": {"Q-": (mus["Q-"], rho_min), "Q+": (mus["Q+ min"], rho_max)},
        "34": {"R-": (mus["R- max"], rho_min), "Q+": (mus["Q+ max"], rho_max)},
    }
    forms = {"32": printed.EQ32, "34": printed.EQ34}
    for eq, parts in inverses.items():
        rows, restricted = [], []
        for key, (expr, var) in parts.items():
            bound = forms[eq][key]
            # the bound is right where the formula for mu, evaluated at the printed bound, gives back mu
            back = sp.lambdify(mu, expr.subs(var, bound), "mpmath")
            grid = [sp.Rational(k, 100) for k in (range(35, 100, 5) if eq == "32" else range(105, 400, 15))]
            with mpmath.workdps(30):
                good = [g for g in grid if abs(back(mpmath.mpf(g.p) / g.q) - mpmath.mpf(g.p) / g.q) < mpmath.mpf(10) ** -25]
            bad = [g for g in grid if g not in good]
            rows.append(f"{key}: {len(good)}/{len(grid)} grid values of mu reproduced")
            if bad:
                with mpmath.workdps(30):
                    got = back(mpmath.mpf(bad[0].p) / bad[0].q)
                restricted.append(
                    f"{key} holds for mu in [{text(min(good))}, {text(max(good))}] of the grid, not below "
                    f"(mu = {text(bad[0])} gives {mpmath.nstr(got, 8)}: a root of the squared equation)"
                    if good and min(good) > max(bad)
                    else f"{key} fails at mu = {text(bad[0])} (gives {mpmath.nstr(got, 8)})"
                )
        proved = eq == "34" and all(_inverts_above_one(expr.subs(var, forms[eq][key])) for key, (expr, var) in parts.items())
        if proved:
            rows.append("symbolic: with mu = 1 + x, x > 0, each formula at its printed bound simplifies to mu (roots of squares factored)")
        yield verdict_from(
            f"eq{eq}",
            SECTION,
            f"Joint limits from (3{'1' if eq == '32' else '3'}) inverted for the bound on mu_{'min' if eq == '32' else 'max'}",
            sp.Matrix([forms[eq][k] for k in parts]),
            "; ".join(rows),
            holds=not restricted,
            holds_on="; ".join(restricted) or None,
            method="symbolic" if proved else "numeric",
            evidence=(
                "the derived point formula for mu evaluated at the printed joint bound, on a grid of mu, 30 digits: "
                + "; ".join(rows + restricted)
                + (". For Q+ in (32): inverting mu = 2/3 + sqrt(3-2rho^2)/(3rho) squares 3mu - 2, so the formula needs "
                   "mu >= 2/3; below 2/3 the Q+ vertex never limits mu_min (mu_min(Q+) > 2/3 on the whole Q-axis)" if eq == "32" else "")
            ),
        )


def _symmetric_claims() -> Iterator[Claim]:
    yield verdict_from(
        "eq35",
        SECTION,
        "The symmetric specification min over W_rho of {mu_min, 1/mu_max} >= mu",
        "min_{p in W_rho} {mu_min(p), 1/mu_max(p)} >= mu, mu in [0, 1]",
        "(15) with lambda_min = mu, lambda_max = 1/mu",
        holds=True,
        method="symbolic",
        evidence="a definition: mu_min >= mu and 1/mu_max >= mu is (15) with the bounds [mu, 1/mu]",
    )
    lim = symmetric_limits()
    # which of the two Q+ conditions binds: chi >= (mu-1)/2 vs chi >= 1 - 1/mu
    gap = sp.factor((mu - 1) / 2 - (1 - 1 / mu))
    yield compare(
        "eq36a",
        SECTION,
        "Symmetric design: upper joint limit from Q+",
        printed.EQ36A,
        lim["Q+"],
        derivation=(
            f"at Q+ mu_max = 1/(1+2chi) <= 1/mu gives chi >= (mu-1)/2, mu_min = 1/(1-chi) >= mu gives chi >= 1 - 1/mu; "
            f"(mu-1)/2 - (1-1/mu) = {text(gap)} > 0 on (0,1), so the first binds; rho_max = rho_Q((mu-1)/2)"
        ),
        domain={mu: (sp.Rational(1, 10), sp.Rational(95, 100))},
    )
    yield compare(
        "eq36b",
        SECTION,
        "Symmetric design: lower joint limit from Q- (mu >= mu*) or R- (mu < mu*)",
        sp.Matrix([printed.EQ36B["Q-"], printed.EQ36B["R-"]]),
        sp.Matrix([lim["Q-"], lim["R-"]]),
        derivation="Q-: mu_min = 1/(1+2chi) >= mu gives chi <= (1/mu - 1)/2; R-: mu_max = 1/(1-chi) <= 1/mu gives chi <= 1 - mu",
        domain={mu: (sp.Rational(1, 10), sp.Rational(95, 100))},
    )
    rows, ok = _against_printed(printed.MU_STAR)
    poly = mu_star_polynomial().as_expr()
    yield verdict_from(
        "mu-star",
        SECTION,
        "mu* ~ 0.5387 where the critical pair switches from (Q+, Q-) to (Q+, R-), with rho_min(mu*), rho_max(mu*)",
        ", ".join(f"{k} = {v}" for k, v in printed.MU_STAR.items()),
        f"minimal polynomial {text(poly)}; " + "; ".join(rows),
        holds=ok,
        method="symbolic",
        evidence=(
            "the Q- and R- bounds of (36b) squared and equated; the numerator factorises over Q as "
            f"{text(sp.factor(sp.numer(sp.together(lim['Q-'] ** 2 - lim['R-'] ** 2))))}; mu* is the root in (0, 1) of the "
            f"irreducible factor vanishing where the unsquared bounds meet (sympy.factor_list; its other root in (0, 1) is spurious, "
            f"the Q- bound being negative there), computed at {DIGITS + 15} digits"
        ),
    )


# --------------------------------------------------------------------------- code


def module() -> Module:
    lim = symmetric_limits()
    lo_q, hi_q = qq_curve()
    lo_r, hi_r = rq_curve()
    values = constants()
    return Module(
        name="global_indices",
        source="global_indices",
        doc=(
            "Global transmission indices over W_rho (L = 1): the named constants of Sections 5.2-5.3 as\n"
            f"{DIGITS}-digit decimal strings with the equation each solves, the symmetric joint limits (36)\n"
            "and the curves phi_QQ, phi_RQ (28), (30)."
        ),
        constants=tuple((name, repr(digits(value, DIGITS)), meaning) for name, (value, meaning) in values.items())
        + (("CONSTANTS", repr(tuple(values)), "the names above, in the order of the paper"),),
        functions=(
            Function("symmetric_rho_max", (mu,), lim["Q+"], "Upper joint limit for the symmetric bounds [mu, 1/mu] over W_rho, eq. (36a).", ("mu",)),
            Function(
                "symmetric_rho_min",
                (mu,),
                sp.Max(lim["Q-"], lim["R-"]),
                "Lower joint limit for the symmetric bounds [mu, 1/mu] over W_rho, eq. (36b):\nthe Q- bound for mu >= mu*, the R- bound below.",
                ("mu",),
            ),
            Function("qq_curve", (chi,), (lo_q, hi_q), "(rho_min, rho_max) on phi_QQ, chi in (0, 1/4), eq. (28a).", ("chi",)),
            Function("rq_curve", (chi,), (lo_r, hi_r), "(rho_min, rho_max) on phi_RQ, chi in (-1/2, 0), eq. (30a).", ("chi",)),
        ),
    )

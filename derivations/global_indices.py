"""Section 5.2: global transmission indices over the joint-bounded workspace W_rho (eqs. 27-36, mu*).

The closed forms come from the critical points of `critical_points`, whose singular values are
ordered there on each side (`singular_values_on`): (31)-(34) take 1/largest and 1/smallest of
them, the pairings of (28a), (30a) equate them. The symmetric limits (36) are derived from every
singular value of every critical point (each gives a necessary limit; the binding ones are found
on a grid of mu), and what the paper proves by "detailed investigation" (which point is critical
where, and that the binding points suffice) is checked by searches over the whole joint box
(`ranges`, lambdified from the derivations) and in the test suite by brute force. L = 1
throughout; mu is the symmetric bound [mu, 1/mu] of (35).
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import cache

import mpmath
import numpy as np
import sympy as sp

from . import critical_points as cp
from . import cube, dexterity, jacobian, kinematics, numeric, printed, ranges
from .claims import Claim, check_equal, compare, definition, rounds_to, text, verdict_from
from .codegen import Function, Module
from .model import RHO, L, chi
from .typeset import Prose

SECTION = "5.2"
r, mu = printed.r, printed.mu
rho_min, rho_max = printed.rho_min, printed.rho_max
lam_min, lam_max = printed.lam_min, printed.lam_max
DIGITS = 60  # digits of the constants written to generated/constants.py
UNIT_INTERVAL = sp.Interval.open(0, 1)  # 0 < mu < 1
# the grid of mu on which the points binding the symmetric joint limits are found (mu* ~ 0.5387 lies between two nodes)
SYMMETRIC_MU = tuple(sp.Rational(k, 40) for k in range(2, 39))
POINTS = tuple(f"{kind}{side}" for side in "-+" for kind in cp.KINDS)  # Q-, R-, S- at rho_min; Q+, R+, S+ at rho_max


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
    return cp.joint_of_chi("R")


@cache
def chi_r() -> sp.Expr:
    """chi at the R point of joint value r."""
    return jacobian.chi_through_isotropic_point(rho_r_of_chi(), r, sp.sqrt(2 - r**2))


@cache
def point_mu() -> dict[str, sp.Expr]:
    """The transmission factors that (31)-(34) use: 1/(largest or smallest singular value) at Q-, Q+, R-.

    The singular values are the derived spectra of `critical_points` ordered on each side
    (`critical_points.singular_values_on`), at chi = chi(rho) of the point.
    """
    cq_min, cq_max, cr_min = chi_q().subs(r, rho_min), chi_q().subs(r, rho_max), chi_r().subs(r, rho_min)
    return {
        "Q-": 1 / cp.largest_singular_value("Q", "-").subs(chi, cq_min),  # mu_min at Q-
        "Q+ min": 1 / cp.largest_singular_value("Q", "+").subs(chi, cq_max),  # mu_min at Q+
        "Q+ max": 1 / cp.smallest_singular_value("Q", "+").subs(chi, cq_max),  # mu_max at Q+
        "R- max": 1 / cp.smallest_singular_value("R", "-").subs(chi, cr_min),  # mu_max at R-
    }


# --------------------------------------------------------------------------- searches along the symmetric curves


def edge_minimum(r_low: float, r_high: float) -> tuple[float, float]:
    """Lowest transmission factor on the edge rho = (r_low, r_low, t), t in [r_low, r_high]."""
    return numeric.curve_extreme("edge-", r_low, r_high, "min")


def face_diagonal_minimum(r_low: float, r_high: float) -> tuple[float, float]:
    """Lowest transmission factor on the face diagonal rho = (r_low, t, t), t in [r_low, r_high]."""
    return numeric.curve_extreme("face-", r_low, r_high, "min")


# --------------------------------------------------------------------------- the curves and constants

_c = sp.Symbol("c", real=True)  # the chi of the other point of a pair


@cache
def qq_pairing() -> sp.Expr:
    """chi(Q+) as a function of chi = chi(Q-) where mu_min(Q-) = mu_min(Q+): the largest singular values equated and solved."""
    plus, = sp.solve(sp.Eq(cp.largest_singular_value("Q", "+").subs(chi, _c), cp.largest_singular_value("Q", "-")), _c)
    return plus


@cache
def rq_pairing() -> sp.Expr:
    """chi(R-) as a function of chi = chi(Q+) where mu_max(R-) = mu_max(Q+): the smallest singular values equated and solved."""
    minus, = sp.solve(sp.Eq(cp.smallest_singular_value("R", "-").subs(chi, _c), cp.smallest_singular_value("Q", "+")), _c)
    return minus


@cache
def qq_curve() -> tuple[sp.Expr, sp.Expr]:
    """(28a): (rho(Q-), rho(Q+)) along mu_min(Q-) = mu_min(Q+), chi = chi(Q-)."""
    return rho_q_of_chi(), rho_q_of_chi().subs(chi, qq_pairing())


@cache
def rq_curve() -> tuple[sp.Expr, sp.Expr]:
    """(30a): (rho(R-), rho(Q+)) along mu_max(R-) = mu_max(Q+), chi = chi(Q+)."""
    return sp.simplify(rho_r_of_chi().subs(chi, rq_pairing())), rho_q_of_chi()


def _resolved(expr: sp.Expr) -> sp.Expr:
    """A Max or Min of two expressions in mu, written for 0 < mu < 1: the one that wins there, or a Piecewise split
    at the zeros of their difference (exact root isolation; one probe on each side)."""
    if not isinstance(expr, (sp.Max, sp.Min)):
        return expr
    first, second = expr.args
    cuts = sorted(cp.zeros_inside(first - second, UNIT_INTERVAL, mu))
    ends = [sp.Integer(0), *cuts, sp.Integer(1)]
    pieces = []
    for lo, hi in zip(ends, ends[1:]):
        probe = {mu: (lo + hi) / 2}
        first_wins = (first.subs(probe) > second.subs(probe)) == isinstance(expr, sp.Max)
        pieces.append((sp.simplify(first if first_wins else second), mu <= hi if hi != 1 else True))
    return pieces[0][0] if len(pieces) == 1 else sp.Piecewise(*pieces)


@cache
def symmetric_chi_range() -> tuple[sp.Expr, sp.Expr]:
    """The Q-axis technique for the bounds [mu, 1/mu]: the derived (16) at lambda_min = mu, lambda_max = 1/mu, on 0 < mu < 1."""
    symmetric = {lam_min: mu, lam_max: 1 / mu}
    chi1, chi2 = (e.subs(symmetric) for e in dexterity.transmission_chi_range())
    return _resolved(chi1), _resolved(chi2)


def _numeric_limit(point: str, index: int, grid: np.ndarray) -> np.ndarray:
    """The joint limit r nearest the isotropic r = 1 at which the singular value `index` of `point` leaves [mu, 1/mu],
    for each mu of `grid` (its far end of `critical_points.limits` where it never does): a scan, then bisection."""
    kind, side = point[0], point[1]
    far = float(cp.limits(side)[0 if side == "-" else 1])
    value = sp.lambdify(r, cp.singular_values_on(kind, side)[index].subs(chi, cp.chi_of_limit(kind)), "numpy")

    def outside(t: np.ndarray, m: np.ndarray) -> np.ndarray:
        v = np.broadcast_to(value(1 + (far - 1) * t), np.shape(t))
        return (v < m) | (v > 1 / m)

    t = np.linspace(0, 1, 1001)[1:-1]
    hits = outside(t[:, None], grid[None, :])
    limits = np.full(len(grid), far)
    for j in np.flatnonzero(hits.any(axis=0)):
        k = int(hits[:, j].argmax())
        a, b = (t[k - 1] if k else 0.0), t[k]
        for _ in range(60):
            a, b = (a, (a + b) / 2) if outside(np.array([(a + b) / 2]), grid[j : j + 1])[0] else ((a + b) / 2, b)
        limits[j] = 1 + (far - 1) * b
    return limits


@cache
def symmetric_candidates() -> dict[tuple[str, int], np.ndarray]:
    """Necessary joint limits for [mu, 1/mu] over W_rho, one per singular value of each critical point, on SYMMETRIC_MU.

    Every point Q-, R-, S- (Q+, R+, S+) lies in W_rho, so each of its singular values must stay in
    [mu, 1/mu]: that bounds rho_min from below (rho_max from above). A search over the whole W_rho
    then shows that the binding ones suffice (claims eq36a, eq36b, corollary).
    """
    grid = np.array([float(m) for m in SYMMETRIC_MU])
    return {(point, k): _numeric_limit(point, k, grid) for point in POINTS for k in range(len(cp.singular_values_on(point[0], point[1])))}


@cache
def symmetric_binding() -> dict[str, tuple[tuple[str, int], ...]]:
    """For rho_min ('-') and rho_max ('+'), the candidate of `symmetric_candidates` that binds at each mu of SYMMETRIC_MU."""
    candidates = symmetric_candidates()
    binding = {}
    for side, pick in (("-", np.argmax), ("+", np.argmin)):
        keys = [k for k in candidates if k[0][1] == side]
        table = np.stack([candidates[k] for k in keys])
        binding[side] = tuple(keys[int(j)] for j in pick(table, axis=0))
    return binding


def _closed_limit(point: str, index: int) -> sp.Expr:
    """The candidate joint limit of `point`'s singular value `index` in closed form: at Q from the ends of the derived (16),
    elsewhere the root of value(chi) = mu (a value below 1) or 1/mu (above 1) in the point's chi interval; then rho of the point."""
    kind, side = point[0], point[1]
    value = cp.singular_values_on(kind, side)[index]
    interval = cp.side_interval(kind, side)
    if kind == "Q":
        factor, lower, upper = next(e for e in dexterity.transmission_chi_ends() if sp.simplify(e[0] * value - 1) == 0)
        ends = [(upper if side == "-" else lower).subs({lam_min: mu, lam_max: 1 / mu})]
    else:
        bound = mu if value.subs(chi, cp.probe(interval)) < 1 else 1 / mu
        ends = sp.solve(sp.Eq(value, bound), chi)
    grid = [m for m, key in zip(SYMMETRIC_MU, symmetric_binding()[side]) if key == (point, index)]
    at = {mu: grid[len(grid) // 2]}
    end = next(e for e in ends if interval.start < e.subs(at) < interval.end)
    return sp.simplify(cp.joint_of_chi(kind).subs(chi, end))


@cache
def symmetric_limits() -> dict[str, sp.Expr]:
    """The joint limits for [mu, 1/mu] over W_rho in closed form, one per point that binds somewhere on SYMMETRIC_MU
    (compare (36a), (36b)); each agrees with its numeric candidate at the nodes where it binds."""
    limits, values = {}, symmetric_candidates()
    for side in "-+":
        for point, index in dict.fromkeys(symmetric_binding()[side]):
            if point in limits:
                raise ArithmeticError(f"two singular values of {point} bind the symmetric limits")
            limits[point] = _closed_limit(point, index)
            f = sp.lambdify(mu, limits[point], "numpy")
            nodes = [j for j, key in enumerate(symmetric_binding()[side]) if key == (point, index)]
            if any(abs(f(float(SYMMETRIC_MU[j])) - values[(point, index)][j]) > 1e-9 for j in nodes):
                raise ArithmeticError(f"the closed form of the {point} limit misses its numeric candidate")
    return limits


def symmetric_rho_bounds() -> tuple[sp.Expr, sp.Expr]:
    """(rho_min, rho_max) for [mu, 1/mu] over W_rho: the largest lower and the smallest upper limit of `symmetric_limits`."""
    lim = symmetric_limits()
    return sp.Max(*(v for k, v in lim.items() if k[1] == "-")), sp.Min(*(v for k, v in lim.items() if k[1] == "+"))


@cache
def mu_star_polynomial() -> sp.Poly:
    """The minimal polynomial of mu*: the irreducible factor of (first bound)^2 - (second bound)^2 of the two binding
    rho_min limits that vanishes where they meet unsquared."""
    first, second = (v for k, v in symmetric_limits().items() if k[1] == "-")
    numerator = sp.numer(sp.together(first**2 - second**2))
    difference = sp.lambdify(mu, first - second, "mpmath")
    for factor, _ in sp.factor_list(sp.Poly(sp.expand(numerator), mu))[1]:
        if any(z.is_real and 0 < z < 1 and abs(difference(z)) < 1e-12 for z in sp.Poly(factor, mu).nroots(n=30)):
            return sp.Poly(factor, mu)
    raise ArithmeticError("the binding rho_min limits of (36b) do not meet in (0, 1)")


@cache
def regular_rho_max() -> sp.Expr:
    """W_rho = [rho_min, rho_max]^3 (rho_min <= 1) is singularity-free iff rho_max is below this (claim sec5.2-singular-free):
    the root c2 of G(c2, c2, c2) = 1, G the existence function of the region R_L of (4), u_i = rho_i^2."""
    return sp.sqrt(_singular_free_corner()[2][0])


@cache
def _singular_free_corner() -> tuple[sp.Expr, sp.Expr, list[sp.Expr]]:
    """(G in u_i = rho_i^2, G at the corner u = (c2, c2, c2), the roots c2 of G = 1 there)."""
    u = sp.symbols("u1:4", positive=True)
    c2 = sp.Symbol("c2", positive=True)
    margin = sp.together(kinematics.existence_margin().subs(L, 1).subs({rho: sp.sqrt(v) for rho, v in zip(RHO, u)}))
    G = sp.factor(1 - margin)  # R_L is G <= 1, eq4-region
    corner = sp.simplify(G.subs(dict.fromkeys(u, c2)))
    return G, corner, sp.solve(sp.Eq(corner, 1), c2)


@cache
def strategy1_threshold() -> sp.Expr:
    """mu at which strategy 1's upper joint limit, the cube's upper joint end at p(Q+) (eq. 39), reaches `regular_rho_max`."""
    chi1, _ = symmetric_chi_range()
    p_plus = jacobian.qaxis_parametrisation()[1].subs(L, 1).subs(chi, chi1)
    roots = sp.solve(sp.Eq(cube.joint_range()[1].subs(cube.p_hi, p_plus), regular_rho_max()), mu)
    return next(sp.radsimp(e) for e in roots if 0 < sp.N(e) < 1)


@cache
def constants() -> dict[str, tuple[mpmath.mpf, str]]:
    """Every named constant of Sections 5.2-5.3 at DIGITS digits, with the equation it solves."""
    low, high = symmetric_rho_bounds()
    first, second = (v for k, v in symmetric_limits().items() if k[1] == "-")
    with mpmath.workdps(DIGITS + 15):
        coefficients = [mpmath.mpf(int(c)) for c in mu_star_polynomial().all_coeffs()]
        roots = mpmath.polyroots(coefficients, maxsteps=200, extraprec=200)
        a, b, lower, upper = (sp.lambdify(mu, v, modules="mpmath") for v in (first, second, low, high))
        # squaring admits a root where one bound is negative: keep the one where the bounds meet unsquared
        star = next(
            mpmath.re(z)
            for z in roots
            if abs(mpmath.im(z)) < mpmath.mpf(10) ** -DIGITS and abs(a(mpmath.re(z)) - b(mpmath.re(z))) < mpmath.mpf(10) ** -DIGITS
        )
        s_top, r_top, q_top = (sp.lambdify(r, _largest(kind), modules="mpmath") for kind in ("S", "R", "Q"))
        rho_sr = mpmath.findroot(lambda x: s_top(x) - r_top(x), mpmath.mpf("0.11"))
        rho_rq = mpmath.findroot(lambda x: r_top(x) - q_top(x), mpmath.mpf("0.22"))
        threshold = sp.N(strategy1_threshold(), DIGITS + 15)
        meet = " and ".join(k for k in symmetric_limits() if k[1] == "-")
        return {
            "mu_star": (star, f"root of {text(mu_star_polynomial().as_expr())} = 0 where the {meet} bounds of (36b) meet (not squared)"),
            "rho_SR": (rho_sr, "largest singular value at S- equals that at R- (the point formulas (26), (22))"),
            "rho_RQ": (rho_rq, "largest singular value at R- (22) equals that at Q- (7)"),
            "mu_min_at_rho_SR": (1 / s_top(rho_sr), "1/lambda_max at S- for rho_min = rho_SR"),
            "mu_min_at_rho_RQ": (1 / r_top(rho_rq), "1/lambda_max at R- for rho_min = rho_RQ"),
            "rho_min_at_mu_star": (lower(star), f"{text(low)}, eq. (36b) at mu*"),
            "rho_max_at_mu_star": (upper(star), f"{text(high)}, eq. (36a) at mu*"),
            "mu_strategy1_singular": (
                mpmath.mpf(str(threshold)),
                f"{text(strategy1_threshold())}: strategy 1's rho_max = 1 + p(Q+) reaches {text(regular_rho_max())}, Section 5.3",
            ),
        }


def _largest(kind: str) -> sp.Expr:
    """The largest singular value at the '-' point of `kind` as a function of r (from the derived, ordered spectra)."""
    return cp.largest_singular_value(kind, "-").subs(chi, cp.chi_of_limit(kind))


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
    # (a) which singular value is critical at Q-/Q+: the largest on each side, numbered as the paper numbers the
    # eigenvalues of Section 4.2 (lambda_1 = 1 + 2chi, lambda_2 = 1 - chi)
    numbering = printed.EQ12_EIGENVALUES
    largest = {point: cp.largest_singular_value("Q", point[1]) for point in ("Q-", "Q+")}
    subscripts = {point: next(k + 1 for k, e in enumerate(numbering) if sp.simplify(e - v) == 0) for point, v in largest.items()}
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
    holds = all(subscripts[k] == printed.EQ27_SUBSCRIPTS[k] for k in subscripts) and points_are_minima
    yield verdict_from(
        "eq27",
        SECTION,
        "Global mu_min over W_rho: piecewise over the critical points S-, R-, Q-, Q+",
        "; ".join(f"1/lambda_{printed.EQ27_SUBSCRIPTS[k]}({k}) on rho_min in {v}" for k, v in printed.EQ27_REGIONS.items()),
        "; ".join(f"mu_min = 1/({text(v)}) at {k} (lambda_{subscripts[k]})" for k, v in largest.items())
        + "; below rho_RQ the minimum lies on the edge rho_i = rho_j = rho_min or the face diagonal rho_i = rho_min, "
        "rho_j = rho_k, not at R-, S-",
        holds=holds,
        method="numeric",
        corrected=(
            "; ".join(f"{k} row: 1/lambda_{subscripts[k]}({k}) (lambda_{subscripts[k]} = {text(v)} is the largest singular value there)"
                      for k, v in largest.items())
            + ". S- and R- rows: the minimum is attained on the face diagonal through S- "
            "and on the edge through R-, at points off the paper's S- and R- (largest shortfall "
            f"{worst[0]:.4g} at rho_min = {worst[1]})"
        ),
        evidence=(
            "the derived singular values at Q, ordered on chi in (0, 1) (Q-) and (-1/2, 0) (Q+): "
            + "; ".join(f"{k}: {text(cp.singular_values_on('Q', k[1]))}, largest lambda_{subscripts[k]}" for k in largest)
            + " (numbered as Section 4.2 numbers the eigenvalues); printed subscripts "
            + ", ".join(f"{k}: {printed.EQ27_SUBSCRIPTS[k]}" for k in largest)
            + (" (as is the 'respectively' in the text defining phi_QQ; (28a) itself uses the "
            "right pairing)" if any(subscripts[k] != printed.EQ27_SUBSCRIPTS[k] for k in largest) else "")
            + ". Search (dense scan + golden section, double precision) along the symmetric curves of the joint box (rho_max = 1.2): "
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
        derivation=(
            f"the largest singular values {text(cp.largest_singular_value('Q', '-'))} at Q- (chi > 0) and "
            f"{text(cp.largest_singular_value('Q', '+'))} at Q+ equated and solved: chi(Q+) = {text(sp.simplify(qq_pairing()))}; "
            "rho = rho(chi) of Section 3.2"
        ),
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
        derivation=(
            f"the smallest singular values {text(cp.smallest_singular_value('R', '-'))} at R- and "
            f"{text(cp.smallest_singular_value('Q', '+'))} at Q+ (chi < 0) equated and solved: chi(R-) = {text(rq_pairing())}; "
            "rho_R(chi), rho_Q(chi) from the poses"
        ),
        domain={chi: (-sp.Rational(1, 2), 0)},
    )
    yield _explicit_curve_claim(
        "eq30b", "phi_RQ in explicit form, rho_max in (1, sqrt(3/2)), end points and mu along it", printed.EQ30B,
        (lo_r, hi_r), lo_r.subs(chi, chi_q().subs(r, rho_max)) ** 2, {rho_max: (sp.Rational(101, 100), sp.Rational(122, 100))},
        tuple(reversed(printed.EQ30A[2])), printed.EQ30_ENDS, printed.EQ30_MU,
        "chi = chi(Q+) as a function of rho_max substituted into rho_min(chi)^2 of (30a)",
    )
    # (29): mu_max is attained at R- or Q+: compare the closed forms with a search over the whole joint box
    rows, worst = [], 0.0
    mus = point_mu()
    for lo, hi in ((0.2, 1.05), (0.5, 1.15), (0.8, 1.1), (0.3, 1.2)):
        closed = max(float(sp.N(mus["R- max"].subs(rho_min, lo), 30)), float(sp.N(mus["Q+ max"].subs(rho_max, hi), 30)))
        found = ranges.transmission(numeric.Box(lo, hi)).high
        worst = max(worst, abs(float(found) - closed) / closed)
        rows.append(f"({lo}, {hi}): closed form {closed:.10f}, whole box {float(found):.10f} at {tuple(round(v, 6) for v in found.where)}")
    yield verdict_from(
        "eq29",
        SECTION,
        "Global mu_max over W_rho: 1/lambda_1 at R- below phi_RQ, at Q+ above",
        "mu_max = 1/lambda_1(R-) for rho_max in ]1, phi_RQ(rho_min)], 1/lambda_1(Q+) above",
        f"max({text(mus['R- max'])}, {text(mus['Q+ max'])})",
        holds=worst < 1e-9,
        method="numeric",
        evidence=(
            f"{ranges.SEARCH} agrees with the larger of the two closed forms (1/smallest singular value at R-, Q+): "
            + "; ".join(rows) + f" (largest relative difference {worst:.3g}); brute force over W_rho in tests/test_indices.py. "
            "Not certified over the whole (rho_min, rho_max) plane, only at grid points (claim eq29-condition-certified: certified "
            "global maxima through the switch region): the maximum over each W_rho is attained at R- or Q+, where it is tight, so "
            "the plane needs expansions from those points in five variables (two limits, three joints)"
        ),
    )


def _singular_free_claim() -> Claim:
    """W_rho is free of the parallel singularity iff rho_max < sqrt(3/2) (for rho_min <= 1 <= rho_max)."""
    G, corner, threshold = _singular_free_corner()
    u = sorted(G.free_symbols, key=lambda s: s.name)  # u_i = rho_i^2
    region_ok = sp.simplify(printed.EQ4_REGION.subs(L, 1) - G.subs({v: rho**2 for v, rho in zip(u, RHO)})) == 0
    slope = sp.simplify(sp.diff(G, u[0]) - (sum(1 / v for v in u) - (sum(u) - 4) / u[0] ** 2)) == 0
    c2 = threshold[0] if len(threshold) == 1 else None
    # on {sum u >= 4} inside (0, c2]^3 every u_i >= 4 - 2 c2, so dG/du_i >= 3/c2 - (3 c2 - 4)/(4 - 2 c2)^2
    slope_floor = 3 / c2 - (3 * c2 - 4) / (4 - 2 * c2) ** 2 if c2 is not None else sp.Integer(-1)
    on_axis = c2 is not None and sp.simplify(sp.sqrt(c2) - jacobian.qaxis_regular_rho_max()) == 0
    holds = c2 == sp.Rational(3, 2) and slope_floor > 0 and region_ok and slope and on_axis
    return verdict_from(
        "sec5.2-singular-free",
        SECTION,
        "The joint-limit rectangle [0, 1] x [1, sqrt(1.5)] gives singularity-free W_rho",
        "allowable joint limits (rho_min, rho_max) in [0, 1] x [1, sqrt(1.5)] for a singularity-free workspace",
        f"W_rho meets the parallel singularity iff rho_max >= {text(regular_rho_max())}: G = {text(G)} (u_i = rho_i^2) is largest "
        f"at the corner, G = {text(corner)}",
        holds=holds,
        method="symbolic",
        evidence=(
            "R_L of eq. (4) is G <= 1 with G = 1 - (B^2 - 4AC)/B^2 from the derived (4) "
            f"(= the printed region form: {region_ok}). G > 0 needs sum u > 4, which inside u_i <= c2 forces every u_i >= 4 - 2 c2; "
            f"there dG/du_i = sum 1/u - (sum u - 4)/u_i^2 ({slope}) >= {text(slope_floor)} > 0, so G increases in each coordinate "
            f"and is largest at u = (c2, c2, c2), where G = {text(corner)} = 1 exactly at c2 = {text(threshold)}. So the box "
            f"[rho_min, rho_max]^3 (rho_max <= sqrt(c2)) meets G = 1 only if rho_max = sqrt(c2), on the Q-axis point P2 "
            f"(rho(P2) = {text(jacobian.qaxis_regular_rho_max())} from the singular root of det J^-1 along the Q-axis: {on_axis})"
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
            corrected=Prose(sp.Symbol(name), " = ", derived, " = -(printed form)" if negated.equal else ""),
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
            derivation=(
                "1/(largest singular value) at Q-, Q+ for mu_min, 1/(smallest) at Q+, R- for mu_max, from the derived spectra "
                "ordered on each side (critical_points.singular_values_on), at chi = chi(rho) of the point (derived, not the "
                "printed chi_Q, chi_R)"
            ),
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


@cache
def symmetric_sufficiency() -> tuple[bool, list[str]]:
    """Does W_rho with the limits of `symmetric_rho_bounds` meet [mu, 1/mu], one bound reached, over the whole box?
    (every fourth mu of SYMMETRIC_MU; `ranges.transmission`)."""
    low, high = (sp.lambdify(mu, e, "numpy") for e in symmetric_rho_bounds())
    ok, rows = True, []
    for m in (float(v) for v in SYMMETRIC_MU[::4]):
        found = ranges.transmission(numeric.Box(float(low(m)), float(high(m))))
        lo, hi = float(found.low), float(found.high)
        inside = lo >= m * (1 - 1e-9) and hi <= (1 / m) * (1 + 1e-9)
        tight = abs(lo - m) <= 1e-9 * m or abs(hi - 1 / m) <= 1e-9 / m
        ok &= inside and tight
        rows.append(f"mu = {m:g}: [{lo:.9f}, {hi:.9f}]")
    return ok, rows


def _binding_rows(side: str) -> list[str]:
    """The binding point on each run of SYMMETRIC_MU, e.g. 'R- (1 - chi) for mu in [0.05, 0.525]'."""
    runs: list[list] = []
    for m, key in zip(SYMMETRIC_MU, symmetric_binding()[side]):
        if runs and runs[-1][0] == key:
            runs[-1][2] = m
        else:
            runs.append([key, m, m])
    return [f"{p} ({text(cp.singular_values_on(p[0], p[1])[k])}) for mu in [{text(a)}, {text(b)}]" for (p, k), a, b in runs]


def _symmetric_claims() -> Iterator[Claim]:
    yield definition(
        "eq35",
        SECTION,
        "The symmetric specification min over W_rho of {mu_min, 1/mu_max} >= mu",
        "min_{p in W_rho} {mu_min(p), 1/mu_max(p)} >= mu, mu in [0, 1]",
        "(15) with lambda_min = mu, lambda_max = 1/mu over W_rho",
        evidence="defines the feasible joint limits for the symmetric bounds; the derivation of (36) starts from it",
    )
    lim = symmetric_limits()
    sufficient, rows = symmetric_sufficiency()
    candidates = ", ".join(POINTS)
    how = (
        f"necessary limits from every singular value of every critical point ({candidates}: each lies in W_rho, so each value "
        "must stay in [mu, 1/mu]; at Q the ends of the derived (16) at lambda_min = mu, lambda_max = 1/mu, elsewhere the root of "
        f"value = mu or 1/mu), compared on mu = {text(SYMMETRIC_MU[0])}, {text(SYMMETRIC_MU[1])}, ..., {text(SYMMETRIC_MU[-1])}; "
        "the binding ones: {binding}. Sufficient: " + f"{ranges.SEARCH} of W_rho at these limits: " + "; ".join(rows)
        + f" (within the bounds, one reached: {sufficient})"
    )
    upper = [k for k in lim if k[1] == "+"]
    check = check_equal(printed.EQ36A, lim["Q+"], {mu: (sp.Rational(1, 10), sp.Rational(95, 100))}) if upper == ["Q+"] else None
    yield verdict_from(
        "eq36a",
        SECTION,
        "Symmetric design: upper joint limit from Q+",
        printed.EQ36A,
        symmetric_rho_bounds()[1],
        holds=check is not None and check.equal and sufficient,
        method="numeric",
        corrected=f"rho_max <= {text(symmetric_rho_bounds()[1])} (binding: {'; '.join(_binding_rows('+'))})",
        evidence=how.replace("{binding}", "; ".join(_binding_rows("+"))) + (f". Printed vs derived Q+ limit: {check.evidence}" if check else ""),
    )
    lower = [k for k in lim if k[1] == "-"]
    star = float(constants()["mu_star"][0])
    checks = (
        [check_equal(printed.EQ36B["Q-"], lim["Q-"], {mu: (sp.Rational(55, 100), sp.Rational(95, 100))}),
         check_equal(printed.EQ36B["R-"], lim["R-"], {mu: (sp.Rational(1, 10), sp.Rational(53, 100))})]
        if lower == ["R-", "Q-"]
        else []
    )
    switch = [(float(a), float(b)) for a, b, k, n in zip(SYMMETRIC_MU, SYMMETRIC_MU[1:], symmetric_binding()["-"], symmetric_binding()["-"][1:]) if k != n]
    brackets_star = len(switch) == 1 and switch[0][0] < star < switch[0][1]
    yield verdict_from(
        "eq36b",
        SECTION,
        "Symmetric design: lower joint limit from Q- (mu >= mu*) or R- (mu < mu*)",
        sp.Matrix([printed.EQ36B["Q-"], printed.EQ36B["R-"]]),
        sp.Matrix([lim[k] for k in lower]),
        holds=bool(checks) and all(c.equal for c in checks) and brackets_star and sufficient,
        method="numeric",
        corrected=f"rho_min >= {text(symmetric_rho_bounds()[0])} (binding: {'; '.join(_binding_rows('-'))})",
        evidence=how.replace("{binding}", "; ".join(_binding_rows("-")))
        + f". The binding point changes once, between mu = {switch}, around mu* = {star:.10f} (claim mu-star)"
        + (f". Printed vs derived, Q- on mu >= mu*: {checks[0].evidence}; R- on mu < mu*: {checks[1].evidence}" if checks else ""),
    )
    rows, ok = _against_printed(printed.MU_STAR)
    poly = mu_star_polynomial().as_expr()
    first, second = (lim[k] for k in lower)
    yield verdict_from(
        "mu-star",
        SECTION,
        "mu* ~ 0.5387 where the critical pair switches from (Q+, Q-) to (Q+, R-), with rho_min(mu*), rho_max(mu*)",
        ", ".join(f"{k} = {v}" for k, v in printed.MU_STAR.items()),
        f"minimal polynomial {text(poly)}; " + "; ".join(rows),
        holds=ok,
        method="symbolic",
        evidence=(
            f"the two binding rho_min limits of (36b) ({', '.join(lower)}, claim eq36b) squared and equated; the numerator factorises "
            f"over Q as {text(sp.factor(sp.numer(sp.together(first**2 - second**2))))}; mu* is the root in (0, 1) of the "
            "irreducible factor vanishing where the unsquared bounds meet (sympy.factor_list; a root of another factor makes one "
            f"bound negative), computed at {DIGITS + 15} digits"
        ),
    )


# --------------------------------------------------------------------------- code


def module() -> Module:
    lower, upper = symmetric_rho_bounds()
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
        + (("CONSTANTS", repr(tuple(values)), "the names above, in the order of the paper"),
           ("RHO_MAX_REGULAR", repr(float(regular_rho_max())),
            f"{text(regular_rho_max())}: W_rho (rho_min <= 1) meets the parallel singularity iff rho_max >= this (sec5.2-singular-free)")),
        functions=(
            Function(
                "symmetric_rho_max",
                (mu,),
                upper,
                "Upper joint limit for the symmetric bounds [mu, 1/mu] over W_rho, eq. (36a).",
                ("mu",),
                ("the lower bound mu of the transmission factors, 0 < mu < 1",),
                "rho_max, in units of L",
            ),
            Function(
                "symmetric_rho_min",
                (mu,),
                lower,
                "Lower joint limit for the symmetric bounds [mu, 1/mu] over W_rho, eq. (36b):\nthe Q- bound for mu >= mu*, the R- bound below.",
                ("mu",),
                ("the lower bound mu of the transmission factors, 0 < mu < 1",),
                "rho_min, in units of L",
            ),
            Function(
                "qq_curve",
                (chi,),
                (lo_q, hi_q),
                "(rho_min, rho_max) on phi_QQ, chi in (0, 1/4), eq. (28a).",
                ("chi",),
                ("the curve's parameter chi",),
                "(rho_min, rho_max), in units of L",
            ),
            Function(
                "rq_curve",
                (chi,),
                (lo_r, hi_r),
                "(rho_min, rho_max) on phi_RQ, chi in (-1/2, 0), eq. (30a).",
                ("chi",),
                ("the curve's parameter chi",),
                "(rho_min, rho_max), in units of L",
            ),
        ),
    )

"""Proofs by rigorous enclosure (issue 8): ball arithmetic with python-flint's `arb`.

Sampled checks find counterexamples and prove nothing; every number here is an `arb` ball
certified to contain the true value, so a comparison that is True is a proof.

* Constants (Sections 5.2-5.3): each is the root of the equation it solves, enclosed by the
  interval Newton operator N(X) = m - f(m)/f'(X) (f' enclosed over X by `arb_series`
  automatic differentiation): 0 not in f'(X) and N(X) inside X prove a unique root in X,
  and it lies in N(X). Derived constants are the defining formula evaluated on that ball.
* Proposition 1 and the Corollary: branch and bound over boxes of (mu, t), p = p_min(mu) +
  t (p_max(mu) - p_min(mu)), t in [0, 1]^3. A box is certified when M - mu^2 I and
  mu^-2 I - M, M = J^-1 J^-T, have positive leading principal minors (Sylvester) for every
  point of the box: the singular values of J^-1, hence the transmission factors (their
  reciprocals), lie in (mu, 1/mu). The bounds are attained at the vertices Q+ (and Q- for
  Prop. 1, Q- for the Corollary when mu >= mu*), so boxes touching those vertices cannot be
  decided strictly; at the smallest size they are tried with the bounds relaxed by a factor
  (1 - eps) and reported as such, never counted as proofs of the exact statement.
  The cube, the vertices and the factors are symmetric under permutations of the axes
  (M(P p) = P M(p) P^T), so only boxes meeting t_x <= t_y <= t_z are processed.

L = 1 throughout. python-flint is an optional dependency (extra `certify`): the rest of the
runtime imports without it.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from .errors import InputError, OrthoglideError
from .generated import global_indices as _gi
from .validate import callback, exact, integer, one_of

__all__ = [
    "enclose_constants",
    "certify_transmission",
    "certify_singularity_free",
    "prototype_singularity",
    "Enclosure",
    "BoxReport",
    "SingularityReport",
    "FlintMissingError",
    "KINDS",
]

PREC = 256  # bits for the constants (77 digits)
BOX_PREC = 53  # bits for the boxes: rigour does not depend on it, only tightness
NEWTON_RADIUS = "1e-6"  # uniqueness is proved in [c - 1e-6, c + 1e-6] around the stored value c
WIDTH_GOAL = Fraction(1, 10**45)
DECIMALS = 70  # decimals of the outward-rounded bounds
KINDS = ("prop1", "corollary")


class FlintMissingError(OrthoglideError):
    """python-flint is not installed."""


def _flint() -> Any:
    try:
        import flint
    except ImportError:
        raise FlintMissingError("certification needs python-flint: pip install 'orthoglide-sym[certify]'") from None
    return flint


# --------------------------------------------------------------------------------- decimal output


def _fraction(x: Any) -> Fraction:
    man, exp = (int(v) for v in x.man_exp())
    return Fraction(man) * Fraction(2) ** exp


def bounds(x: Any) -> tuple[Fraction, Fraction]:
    """Exact (lower, upper) end points of the ball x."""
    mid, rad = _fraction(x.mid()), _fraction(x.rad())
    return mid - rad, mid + rad


def decimal(value: Fraction, upward: bool) -> str:
    """value rounded outward (down or up) to DECIMALS decimals."""
    scaled = value * 10**DECIMALS
    n = -((-scaled.numerator) // scaled.denominator) if upward else scaled.numerator // scaled.denominator
    sign, n = ("-" if n < 0 else ""), abs(n)
    whole, frac = divmod(n, 10**DECIMALS)
    return f"{sign}{whole}.{frac:0{DECIMALS}d}"


# --------------------------------------------------------------------------------- the equations

def _sqrt(x: Any) -> Any:
    return x.sqrt()


def r_minus_bound(m: Any) -> Any:
    """Lower joint limit from R- for [mu, 1/mu], eq. (36b): mu / sqrt((mu - 1)^2 + 1)."""
    return m / _sqrt((m - 1) * (m - 1) + 1)


def q_minus_bound(m: Any) -> Any:
    """Lower joint limit from Q- for [mu, 1/mu], eq. (36b): (3mu - 1) / sqrt(2((mu - 1)^2 + 2mu^2))."""
    return (3 * m - 1) / _sqrt(2 * ((m - 1) * (m - 1) + 2 * m * m))


def q_plus_bound(m: Any) -> Any:
    """Upper joint limit from Q+ for [mu, 1/mu], eq. (36a): (3 - mu) / sqrt(2mu^2 - 4mu + 6)."""
    return (3 - m) / _sqrt(2 * m * m - 4 * m + 6)


def s_largest(r: Any) -> Any:
    """Largest singular value of J^-1 at S- = (a, 0, 0), a = r - 1 (eq. 26), for r < 1.

    J^-1 = [[1,0,0],[-s,1,0],[-s,0,1]], s = a/sqrt(1 - a^2) < 0; on span(e1, e2 + e3) J^-1 J^-T
    is [[1, -sqrt2 s], [-sqrt2 s, 1 + 2s^2]], largest eigenvalue 1 + s^2 + |s| sqrt(2 + s^2).
    """
    a = r - 1
    s = a / _sqrt(1 - a * a)
    return _sqrt(1 + s * s - s * _sqrt(2 + s * s))


def r_largest(r: Any) -> Any:
    """Largest singular value of J^-1 at R- = (a, a, 0), a = (r - sqrt(2 - r^2))/2 (eq. 22).

    J^-1 = [[1,-t,0],[-t,1,0],[-u,-u,1]], t = a/sqrt(1 - a^2), u = a/sqrt(1 - 2a^2); on
    e1 - e2 the singular value is |1 + t| <= 1, on span(e1 + e2, e3) J^-T J^-1 has trace
    T = (1 - t)^2 + 2u^2 + 1 and determinant (1 - t)^2: largest eigenvalue (T + sqrt(T^2 - 4(1 - t)^2))/2.
    """
    a = (r - _sqrt(2 - r * r)) / 2
    t = a / _sqrt(1 - a * a)
    u = a / _sqrt(1 - 2 * a * a)
    d = (1 - t) * (1 - t)
    trace = d + 2 * u * u + 1
    return _sqrt((trace + _sqrt(trace * trace - 4 * d)) / 2)


def q_largest(r: Any) -> Any:
    """Largest singular value 1 + 2chi of J^-1 at Q- = (a, a, a), 3a = r - sqrt(3 - 2r^2) (eq. 7, 17)."""
    x = r - _sqrt(3 - 2 * r * r)
    return 1 - 2 * x / _sqrt(9 - 2 * x * x)


def strategy1_excess(m: Any) -> Any:
    """1 + p(Q+) - sqrt(3/2), chi = (mu - 1)/2, p(chi) = -chi/sqrt(1 + 2chi^2) (Section 5.3)."""
    c = (m - 1) / 2
    return 1 - c / _sqrt(1 + 2 * c * c) - (_flint().arb(3) / 2).sqrt()


# name -> (function whose root it is, equation) for the roots; derived: name -> (root name, formula, text)
ROOTS: dict[str, tuple[Callable[[Any], Any], str]] = {
    "mu_star": (lambda m: q_minus_bound(m) - r_minus_bound(m), "Q- bound (36b) = R- bound (36b)"),
    "rho_SR": (lambda r: s_largest(r) - r_largest(r), "largest singular value at S- (26) = at R- (22)"),
    "rho_RQ": (lambda r: r_largest(r) - q_largest(r), "largest singular value at R- (22) = 1 + 2chi at Q- (7)"),
    "mu_strategy1_singular": (strategy1_excess, "1 + p(Q+) = sqrt(3/2), chi(Q+) = (mu - 1)/2"),
}
DERIVED: dict[str, tuple[str, Callable[[Any], Any], str]] = {
    "mu_min_at_rho_SR": ("rho_SR", lambda r: 1 / s_largest(r), "1/(largest singular value at S-) at rho_SR"),
    "mu_min_at_rho_RQ": ("rho_RQ", lambda r: 1 / r_largest(r), "1/(largest singular value at R-) at rho_RQ"),
    "rho_min_at_mu_star": ("mu_star", r_minus_bound, "R- bound (36b) at mu*"),
    "rho_max_at_mu_star": ("mu_star", q_plus_bound, "Q+ bound (36a) at mu*"),
}


@dataclass(frozen=True)
class Enclosure:
    """A ball certified to contain the constant, as outward-rounded decimal end points."""

    name: str
    lower: str
    upper: str
    width: Fraction
    method: str

    def as_dict(self) -> dict[str, str]:
        return {"lower": self.lower, "upper": self.upper}


def _newton(f: Callable[[Any], Any], center: str) -> tuple[Any, str]:
    """Enclosure of the unique root of f in [center +- NEWTON_RADIUS] by interval Newton."""
    flint = _flint()
    x = flint.arb(center) + flint.arb(0, flint.arb(NEWTON_RADIUS))
    first = True
    for step in range(20):
        slope = f(flint.arb_series([x, 1], prec=2)).coeffs()[1]
        if slope.contains(0):
            raise ArithmeticError(f"f' encloses 0 on {x}: uniqueness not proved")
        m = x.mid()
        n = m - f(m) / slope
        if not x.contains_interior(n):
            raise ArithmeticError(f"N(X) = {n} not inside X = {x}: no root proved")
        if first:
            evidence = f"interval Newton on [c +- {NEWTON_RADIUS}]: f' in {slope.str(5, radius=True)} excludes 0, N(X) inside X"
            first = False
        x = n
        lo, hi = bounds(x)
        if hi - lo < WIDTH_GOAL:
            return x, f"{evidence}; {step + 1} steps"
    raise ArithmeticError("interval Newton did not reach the width goal")


def enclose_constants() -> dict[str, Enclosure]:
    """Certified enclosures of the named constants, keyed as in `orthoglide constants`."""
    flint = _flint()
    old = flint.ctx.prec
    flint.ctx.prec = PREC
    try:
        balls, methods = {}, {}
        for name, (f, equation) in ROOTS.items():
            balls[name], how = _newton(f, getattr(_gi, name))
            methods[name] = f"unique root of {equation}; {how}"
        for name, (root, f, formula) in DERIVED.items():
            balls[name] = f(balls[root])
            methods[name] = f"{formula}, evaluated on the enclosure of {root}"
        # the largest singular value at R- is the symmetric-block one: |1 + t| < it at rho_SR, rho_RQ
        for root in ("rho_SR", "rho_RQ"):
            r = balls[root]
            a = (r - (2 - r * r).sqrt()) / 2
            if not abs(1 + a / (1 - a * a).sqrt()) < r_largest(r):
                raise ArithmeticError(f"|1 + t| is not below the symmetric-block singular value at {root}")
        out = {}
        for name in _gi.CONSTANTS:
            lo, hi = bounds(balls[name])
            lower, upper = decimal(lo, False), decimal(hi, True)
            out[name] = Enclosure(name, lower, upper, Fraction(upper) - Fraction(lower), methods[name])
        return out
    finally:
        flint.ctx.prec = old


# --------------------------------------------------------------------------------- branch and bound

MU_RANGE = (Fraction(3, 10), Fraction(19, 20))
MU_CELLS = 13  # initial cells of the mu range (cut at mu = 1/2 where chi2 changes branch)
MAX_DEPTH = 12  # bisections below a cell: the smallest box allowed
MAX_DEPTH_LIMIT, MAX_CELLS = 24, 1000  # accepted max_depth and cells (the work grows like 2^depth per cell)
EPSILON = Fraction(1, 20)  # relaxation (1 - eps) tried on the undecided boxes at the smallest size


def _ball(lo: Fraction, hi: Fraction) -> Any:
    """A ball containing the interval [lo, hi]."""
    flint = _flint()
    mid, rad = (lo + hi) / 2, (hi - lo) / 2
    return flint.arb(flint.fmpq(mid.numerator, mid.denominator)) + flint.arb(0, flint.arb(flint.fmpq(rad.numerator, rad.denominator)))


def _sqr(x: Any) -> Any:
    """x^2; for a ball, clipped at 0 (x * x of a ball around 0 is not)."""
    y = x * x
    return y.nonnegative_part() if isinstance(y, _flint().arb) else y


def _value(x: Any) -> Any:
    """The ball of x, or the constant coefficient of a power series."""
    return x if isinstance(x, _flint().arb) else x.coeffs()[0]


def _p_of_chi(c: Any) -> Any:
    """Q-axis coordinate of the point with parameter chi, p = -chi/sqrt(1 + 2chi^2) (Section 3.2)."""
    return -c / (1 + 2 * _sqr(c)).sqrt()


def cube(kind: str, m: Any, branch: str) -> tuple[Any, Any]:
    """(p_min, p_max) of the cube for the symmetric bounds [mu, 1/mu], mu in the ball m.

    prop1: vertices Q+, Q- of the Q-axis technique, chi1 = (mu - 1)/2, chi2 = min(1 - mu, (1/mu - 1)/2)
    (`branch` "upper" for mu >= 1/2, else "lower"). corollary: vertices Q*+, Q- of strategy 3, p_max =
    rho(Q+) - 1 (eq. 36a), p_min = the Q coordinate at rho_min = max(Q- bound, R- bound) of (36b)
    (`branch` "Q-" for mu >= mu*, "R-" below, "max" on the sliver enclosing mu*).
    """
    if kind == "prop1":
        chi2 = (1 / m - 1) / 2 if branch == "upper" else 1 - m
        return _p_of_chi(chi2), _p_of_chi((m - 1) / 2)
    rho_min = {"Q-": q_minus_bound, "R-": r_minus_bound}[branch](m) if branch != "max" else q_minus_bound(m).max(r_minus_bound(m))
    return (rho_min - (3 - 2 * _sqr(rho_min)).sqrt()) / 3, q_plus_bound(m) - 1


def gram(p: tuple[Any, Any, Any]) -> list[list[Any]] | None:
    """M = J^-1 J^-T at p (L = 1, joints rho_i = p_i + w_i, w_i = sqrt(1 - p_j^2 - p_k^2)), or None on a serial singularity.

    Rows of J^-1 are (p - rho_i e_i)/(p_i - rho_i) (eq. 1): 1 on the diagonal, -p_j/w_i off it, so
    M_ii = 1/w_i^2 and M_ij = -p_i/w_j - p_j/w_i + p_k^2/(w_i w_j).
    """
    sq = [_sqr(v) for v in p]
    w2 = [1 - sq[1] - sq[2], 1 - sq[0] - sq[2], 1 - sq[0] - sq[1]]
    if not all(_value(v) > 0 for v in w2):
        return None
    w = [v.sqrt() for v in w2]
    m = [[None] * 3 for _ in range(3)]
    for i in range(3):
        m[i][i] = 1 / w2[i]
        for j in range(i + 1, 3):
            k = 3 - i - j
            m[i][j] = m[j][i] = -p[i] / w[j] - p[j] / w[i] + sq[k] / (w[i] * w[j])
    return m


def _minors(b: list[list[Any]]) -> tuple[Any, Any, Any]:
    """Leading principal minors of the symmetric 3x3 b."""
    d2 = b[0][0] * b[1][1] - b[0][1] * b[0][1]
    d3 = (
        b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[1][2])
        - b[0][1] * (b[0][1] * b[2][2] - b[1][2] * b[0][2])
        + b[0][2] * (b[0][1] * b[1][2] - b[1][1] * b[0][2])
    )
    return b[0][0], d2, d3


def _shifted(m: list[list[Any]], c: Any, sign: int) -> list[list[Any]]:
    """sign (M - c I)."""
    return [[sign * (m[i][j] - (c if i == j else 0)) for j in range(3)] for i in range(3)]


def within(m: list[list[Any]], low: Any, high: Any) -> str:
    """'yes' if all singular values of J^-1 lie in (low, high) for every matrix of the ball matrix M (Sylvester on
    M - low^2 I and high^2 I - M), 'no' if some leading minor is certainly negative (not for a box: only for a point), else '?'."""
    lo_minors = _minors(_shifted(m, low * low, 1))
    hi_minors = _minors(_shifted(m, high * high, -1))
    if all(d > 0 for d in lo_minors + hi_minors):
        return "yes"
    if any(d < 0 for d in lo_minors + hi_minors):
        return "no"
    return "?"


@dataclass
class BoxReport:
    """Outcome of a branch and bound over (mu, t) boxes."""

    kind: str
    mu_range: tuple[Fraction, Fraction]
    factor: Fraction  # the bounds checked are [factor mu, 1/(factor mu)]: 1 for the statement itself
    max_depth: int
    certified: int = 0
    relaxed: list[list[str]] = field(default_factory=list)  # boxes certified only with the bounds relaxed by (1 - eps)
    undecided: list[list[str]] = field(default_factory=list)
    refuted: list[list[str]] = field(default_factory=list)  # boxes whose centre violates the bounds
    processed: int = 0
    deepest: int = 0
    seconds: float = 0.0
    near: dict[str, int] = field(default_factory=dict)  # boxes not certified at the smallest size, by the nearest cube vertex in t

    @property
    def holds(self) -> bool:
        return not (self.relaxed or self.undecided or self.refuted)

    def summary(self) -> str:
        lo, hi = self.mu_range
        return (
            f"{self.kind}: mu in [{lo}, {hi}], bounds [{self.factor} mu, 1/({self.factor} mu)]: {self.processed} boxes processed, "
            f"depth {self.deepest} (max {self.max_depth}), {self.certified} certified, {len(self.relaxed)} certified only with eps = {EPSILON}, "
            f"{len(self.undecided)} undecided, {len(self.refuted)} refuted; not certified by nearest vertex (t) "
            f"{self.near}; {self.seconds:.1f} s"
        )

    def as_dict(self) -> dict[str, Any]:
        """Deterministic content (no timing)."""
        return {
            "kind": self.kind,
            "mu_range": [str(v) for v in self.mu_range],
            "factor": str(self.factor),
            "epsilon": str(EPSILON),
            "max_depth": self.max_depth,
            "mu_cells": MU_CELLS,
            "boxes_processed": self.processed,
            "depth": self.deepest,
            "certified": self.certified,
            "relaxed": self.relaxed,
            "undecided": self.undecided,
            "refuted": self.refuted,
            "uncertified_by_nearest_vertex": self.near,
            "holds": self.holds,
        }


Box = tuple[Fraction, Fraction, tuple[Fraction, ...], tuple[Fraction, ...]]


def _describe(box: Box) -> list[str]:
    mlo, mhi, tlo, thi = box
    return [f"mu [{float(mlo):.6g}, {float(mhi):.6g}]"] + [f"t [{float(a):.4g}, {float(b):.4g}]" for a, b in zip(tlo, thi)]


def _minors_at(kind: str, m: Any, t: tuple[Any, Any, Any], factor: Any, branch: str) -> tuple[Any, ...] | None:
    """Leading minors of M - (factor mu)^2 I and (factor mu)^-2 I - M at mu = m (a ball or a series in mu), p of t."""
    p_min, p_max = cube(kind, m, branch)
    g = gram(tuple(p_min + v * (p_max - p_min) for v in t))
    if g is None:
        return None
    low = m * factor
    return _minors(_shifted(g, low * low, 1)) + _minors(_shifted(g, 1 / (low * low), -1))


def _evaluate(kind: str, box: Box, factor: Fraction, branch: str) -> str:
    """'yes' if every minor is certainly positive over the box.

    Centred form in mu: d(mu, t) in d(mu_c, T) + d'(Mu, T) [-h, h] (d' by series), which keeps the
    correlation between the cube's mu and the bound's mu that plain interval evaluation loses; the
    plain enclosure d(Mu, T) is intersected with it.
    """
    flint = _flint()
    mlo, mhi, tlo, thi = box
    f = flint.arb(flint.fmpq(factor.numerator, factor.denominator))
    t = tuple(_ball(a, b) for a, b in zip(tlo, thi))
    mu = _ball(mlo, mhi)
    plain = _minors_at(kind, mu, t, f, branch)
    if plain is None:
        return "?"
    if all(d > 0 for d in plain):
        return "yes"
    if branch == "max":
        return "?"
    centre = (mlo + mhi) / 2
    at_centre = _minors_at(kind, _ball(centre, centre), t, f, branch)
    try:
        slopes = _minors_at(kind, flint.arb_series([mu, 1], prec=2), t, f, branch)
    except ValueError:  # flint: a series denominator whose enclosure holds 0 (wide boxes, found at small mu)
        return "?"
    if at_centre is None or slopes is None:
        return "?"
    h = _ball(-(mhi - mlo) / 2, (mhi - mlo) / 2)
    return "yes" if all(c + s.coeffs()[1] * h > 0 for c, s in zip(at_centre, slopes)) else "?"


def _refuted(kind: str, box: Box, factor: Fraction, branch: str) -> bool:
    """Does the centre of the box (or a vertex Q+, Q- it touches), at the box's middle mu, certainly violate the bounds?"""
    flint = _flint()
    mlo, mhi, tlo, thi = box
    mid = (mlo + mhi) / 2
    f = flint.arb(flint.fmpq(factor.numerator, factor.denominator))
    points = [tuple((a + b) / 2 for a, b in zip(tlo, thi))] + [c for c in ((0, 0, 0), (1, 1, 1)) if all(a <= v <= b for v, a, b in zip(c, tlo, thi))]
    for t in points:
        minors = _minors_at(kind, _ball(mid, mid), tuple(_ball(Fraction(v), Fraction(v)) for v in t), f, branch)
        if minors is not None and any(d < 0 for d in minors):
            return True
    return False


def _nearest_vertex(box: Box) -> str:
    """The cube vertex nearest the box centre, as t = (0/1, 0/1, 0/1): "111" is Q+, "000" is Q-."""
    _, _, tlo, thi = box
    return "".join("1" if a + b > 1 else "0" for a, b in zip(tlo, thi))


def _split(box: Box) -> tuple[Box, Box]:
    """Bisect the widest side (mu counted four times its width: p moves fast with mu)."""
    mlo, mhi, tlo, thi = box
    widths = [4 * (mhi - mlo)] + [b - a for a, b in zip(tlo, thi)]
    k = max(range(4), key=lambda i: widths[i])
    if k == 0:
        mid = (mlo + mhi) / 2
        return (mlo, mid, tlo, thi), (mid, mhi, tlo, thi)
    i = k - 1
    mid = (tlo[i] + thi[i]) / 2
    return (mlo, mhi, tlo, thi[:i] + (mid,) + thi[i + 1 :]), (mlo, mhi, tlo[:i] + (mid,) + tlo[i + 1 :], thi)


def _fundamental(box: Box) -> bool:
    """Does the box meet t_x <= t_y <= t_z (the permutation-symmetric cube's fundamental domain)?"""
    _, _, tlo, thi = box
    return tlo[0] <= thi[1] and tlo[1] <= thi[2]


def _cells(kind: str, mu_range: tuple[Fraction, Fraction], cells: int) -> list[tuple[Fraction, Fraction, str]]:
    """Cells (a, b, branch) of the mu range: equal parts, cut where the cube's formula changes branch
    (mu = 1/2 for prop1; the certified enclosure of mu* for the corollary, whose sliver uses the plain max)."""
    lo, hi = mu_range
    cuts = {lo + (hi - lo) * k / cells for k in range(cells + 1)}
    if kind == "prop1":
        cuts |= {Fraction(1, 2)} & {c for c in [Fraction(1, 2)] if lo < c < hi}
        return [(a, b, "upper" if a >= Fraction(1, 2) else "lower") for a, b in _pairs(sorted(cuts))]
    star = enclose_constants()["mu_star"]
    s_lo, s_hi = Fraction(star.lower), Fraction(star.upper)
    cuts |= {c for c in (s_lo, s_hi) if lo < c < hi}
    return [(a, b, "Q-" if a >= s_hi else "R-" if b <= s_lo else "max") for a, b in _pairs(sorted(cuts))]


def _pairs(cuts: list[Fraction]) -> list[tuple[Fraction, Fraction]]:
    return list(zip(cuts, cuts[1:]))


def certify_transmission(
    kind: str,
    mu_range: tuple[Fraction, Fraction] = MU_RANGE,
    *,
    factor: Fraction = Fraction(1),
    max_depth: int = MAX_DEPTH,
    cells: int = MU_CELLS,
    progress: Callable[[float, int], None] | None = None,
) -> BoxReport:
    """Branch and bound: transmission factors within [factor mu, 1/(factor mu)] over the cube of `kind` for mu in mu_range.

    Boxes undecided at `max_depth` are tried with the bounds relaxed by (1 - EPSILON); those that
    still fail, and boxes whose centre violates the bounds (refuted), are listed.
    """
    one_of("kind", kind, KINDS)
    if not isinstance(mu_range, (tuple, list)) or len(mu_range) != 2:
        raise InputError(f"mu_range must be a pair (mu_min, mu_max), got {mu_range!r}")
    lo, hi = exact("mu_range[0]", mu_range[0]), exact("mu_range[1]", mu_range[1])
    if not 0 < lo < hi < 1:
        raise InputError(f"mu_range must satisfy 0 < mu_min < mu_max < 1, got [{lo}, {hi}]")
    mu_range = (lo, hi)
    factor = exact("factor", factor)
    if not 0 < factor * hi < 1:
        raise InputError(f"factor must be positive with factor * mu_max < 1, got {factor}")
    max_depth = integer("max_depth", max_depth, 0, MAX_DEPTH_LIMIT)
    cells = integer("cells", cells, 1, MAX_CELLS)
    progress = callback("progress", progress)
    flint = _flint()
    old = flint.ctx.prec
    flint.ctx.prec = BOX_PREC
    report = BoxReport(kind, mu_range, factor, max_depth)
    start = time.perf_counter()
    try:
        parts = _cells(kind, mu_range, cells)
        total = hi - lo
        done = Fraction(0)
        for a, b, branch in parts:
            stack: list[tuple[Box, int]] = [((a, b, (Fraction(0),) * 3, (Fraction(1),) * 3), 0)]
            while stack:
                box, depth = stack.pop()
                report.processed += 1
                report.deepest = max(report.deepest, depth)
                outcome = _evaluate(kind, box, factor, branch)
                if outcome == "yes":
                    report.certified += 1
                elif _refuted(kind, box, factor, branch):
                    report.refuted.append(_describe(box))
                elif depth >= max_depth:
                    vertex = _nearest_vertex(box)
                    report.near[vertex] = report.near.get(vertex, 0) + 1
                    relaxed = _evaluate(kind, box, factor * (1 - EPSILON), branch) == "yes"
                    (report.relaxed if relaxed else report.undecided).append(_describe(box))
                else:
                    stack.extend((half, depth + 1) for half in _split(box) if _fundamental(half))
            done += b - a
            if progress is not None:
                progress(float(done / total), report.processed)
    finally:
        flint.ctx.prec = old
    report.seconds = time.perf_counter() - start
    return report


# --------------------------------------------------------------------------------- singularity-freeness

SINGULARITY_DEPTH = 18  # bisections of the joint box (longest side first) before a box is left undecided


@dataclass
class SingularityReport:
    """Branch and bound over the joint box (cut by rho_x + rho_y + rho_z <= rho_sum_max): is G < 1 throughout?

    G = (sum rho_i^2 - 4)(sum rho_i^-2) is the left side of the region R_L of eq. (4) (L = 1): the
    workspace has an assembly with det J^-1 != 0 exactly where G < 1 (claim eq4-region).
    """

    label: str
    rho_min: Fraction
    rho_max: Fraction
    rho_sum_max: Fraction | None
    certified: int = 0  # boxes with sup G < 1
    outside: int = 0  # boxes beyond the software limit
    undecided: int = 0
    singular_point: list[str] | None = None  # a joint vector of the set with G > 1, proved
    processed: int = 0

    @property
    def regular(self) -> bool:
        return self.singular_point is None and self.undecided == 0

    def as_dict(self) -> dict[str, Any]:
        return {
            "label": self.label,
            "rho_min": str(self.rho_min),
            "rho_max": str(self.rho_max),
            "rho_sum_max": None if self.rho_sum_max is None else str(self.rho_sum_max),
            "max_depth": SINGULARITY_DEPTH,
            "boxes_processed": self.processed,
            "certified": self.certified,
            "outside": self.outside,
            "undecided": self.undecided,
            "singular_point": self.singular_point,
            "regular": self.regular,
        }


def _assembly_excess(box: tuple[tuple[Fraction, Fraction], ...]) -> Any:
    """G - 1 over the box, as a ball."""
    u = [_sqr(_ball(lo, hi)) for lo, hi in box]
    return (u[0] + u[1] + u[2] - 4) * (1 / u[0] + 1 / u[1] + 1 / u[2]) - 1


def _witness(box: tuple[tuple[Fraction, Fraction], ...], rho_sum_max: Fraction | None) -> tuple[Fraction, ...] | None:
    """The box's largest corner, slid along (-1, -1, -1) onto the software limit if beyond it (None if that leaves the box).

    G grows with every joint value near the flat singularity, so this is where a singular point shows first.
    """
    corner = tuple(hi for _, hi in box)
    if rho_sum_max is None or sum(corner) <= rho_sum_max:
        return corner
    shift = (sum(corner) - rho_sum_max) / 3
    point = tuple(v - shift for v in corner)
    return point if all(lo <= v for (lo, _), v in zip(box, point)) else None


def certify_singularity_free(label: str, rho_min: Fraction, rho_max: Fraction, rho_sum_max: Fraction | None = None) -> SingularityReport:
    """Prove G < 1 on [rho_min, rho_max]^3 (with the optional sum limit), or exhibit a point of it with G > 1.

    0 < rho_min < rho_max <= 2 (unit joint limits, eq. 2); rho_sum_max, when given, is positive.
    """
    if not isinstance(label, str):
        raise InputError(f"label must be a string, got {type(label).__name__}")
    rho_min, rho_max = exact("rho_min", rho_min), exact("rho_max", rho_max)
    if not 0 < rho_min < rho_max <= 2:
        raise InputError(f"rho_min and rho_max must satisfy 0 < rho_min < rho_max <= 2 (eq. 2, L = 1), got [{rho_min}, {rho_max}]")
    if rho_sum_max is not None:
        rho_sum_max = exact("rho_sum_max", rho_sum_max)
        if rho_sum_max <= 0:
            raise InputError(f"rho_sum_max must be positive, got {rho_sum_max}")
    report = SingularityReport(label, rho_min, rho_max, rho_sum_max)
    stack: list[tuple[tuple[tuple[Fraction, Fraction], ...], int]] = [(((rho_min, rho_max),) * 3, 0)]
    while stack:
        box, depth = stack.pop()
        report.processed += 1
        if rho_sum_max is not None and sum(lo for lo, _ in box) > rho_sum_max:
            report.outside += 1
            continue
        excess = _assembly_excess(box)
        if excess < 0:
            report.certified += 1
            continue
        witness = _witness(box, rho_sum_max)
        if witness is not None and _assembly_excess(tuple((v, v) for v in witness)) > 0:
            report.singular_point = [str(v) for v in witness]  # a point of the set beyond R_L: proved singular
            return report
        if depth >= SINGULARITY_DEPTH:
            report.undecided += 1
            continue
        k = max(range(3), key=lambda i: box[i][1] - box[i][0])
        lo, hi = box[k]
        mid = (lo + hi) / 2
        for half in ((lo, mid), (mid, hi)):
            stack.append((box[:k] + (half,) + box[k + 1 :], depth + 1))
    return report


def prototype_singularity() -> list[SingularityReport]:
    """Each strategy's W_rho of the prototype (Section 6: mu = 1/2, unit joint limits), and strategy 1's with
    its software limit rho_x + rho_y + rho_z <= 3 rho(Q+). Rational end points just outside the floats, so the
    certified set contains the design's."""
    from .design import criterion, unit_limits  # local: design imports the runtime's numerics, not needed above

    spec = criterion(mu=0.5)
    reports = []
    for strategy in (1, 2, 3):
        lo, hi, _, _, sum_max = unit_limits(strategy, spec)
        outward = Fraction(1, 10**12)
        rlo, rhi = Fraction(lo) - outward, Fraction(hi) + outward
        reports.append(certify_singularity_free(f"strategy {strategy}", rlo, rhi))
        if sum_max is not None:
            reports.append(certify_singularity_free(f"strategy {strategy}, software limit", rlo, rhi, Fraction(sum_max) + outward))
    return reports

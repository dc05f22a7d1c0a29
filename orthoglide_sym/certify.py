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
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Callable

from .errors import InputError, OrthoglideError
from .generated import global_indices as _gi

PREC = 256  # bits for the constants (77 digits)
BOX_PREC = 53  # bits for the boxes: rigour does not depend on it, only tightness
NEWTON_RADIUS = "1e-6"  # uniqueness is proved in [c - 1e-6, c + 1e-6] around the stored value c
WIDTH_GOAL = Fraction(1, 10**45)
DECIMALS = 60  # decimals of the outward-rounded bounds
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

"""Certified enclosures of the named constants of Sections 5.2-5.3 by interval Newton."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from ..generated import global_indices as _gi
from .balls import bounds, decimal, load_flint
from .formulas import q_largest, q_minus_bound, q_plus_bound, r_antisymmetric, r_largest, r_minus_bound, s_largest, strategy1_excess

PREC = 256  # bits for the constants (77 digits)
NEWTON_RADIUS = "1e-6"  # uniqueness is proved in [c - 1e-6, c + 1e-6] around the stored value c
WIDTH_GOAL = Fraction(1, 10**45)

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
    flint = load_flint()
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
    flint = load_flint()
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
            if not r_antisymmetric(r) < r_largest(r):
                raise ArithmeticError(f"|1 + t| is not below the symmetric-block singular value at {root}")
        out = {}
        for name in _gi.CONSTANTS:
            lo, hi = bounds(balls[name])
            lower, upper = decimal(lo, False), decimal(hi, True)
            out[name] = Enclosure(name, lower, upper, Fraction(upper) - Fraction(lower), methods[name])
        return out
    finally:
        flint.ctx.prec = old

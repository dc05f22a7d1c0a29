"""Certified enclosures of the named constants of Sections 5.2-5.3 by interval Newton."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from ..generated import global_indices as _gi
from .balls import DECIMALS, bounds, decimal, load_flint
from .matrices import generated

PREC = 256  # bits for the constants (77 digits)
NEWTON_RADIUS = "1e-6"  # uniqueness is proved in [c - 1e-6, c + 1e-6] around the stored value c
WIDTH_GOAL = Fraction(1, 10**45)

# name -> (generated function whose root it is, equation); derived: name -> (root name, generated formula, text)
ROOTS: dict[str, tuple[str, str]] = {
    "mu_star": ("mu_star_equation", "Q- bound (36b) = R- bound (36b)"),
    "rho_SR": ("rho_sr_equation", "largest singular value at S- (26) = at R- (22)"),
    "rho_RQ": ("rho_rq_equation", "largest singular value at R- (22) = 1 + 2chi at Q- (7)"),
    "mu_strategy1_singular": ("strategy1_equation", "1 + p(Q+) = sqrt(3/2), chi(Q+) = (mu - 1)/2"),
}
DERIVED: dict[str, tuple[str, str, str]] = {
    "mu_min_at_rho_SR": ("rho_SR", "s_point_smallest_factor", "1/(largest singular value at S-) at rho_SR"),
    "mu_min_at_rho_RQ": ("rho_RQ", "r_point_smallest_factor", "1/(largest singular value at R-) at rho_RQ"),
    "rho_min_at_mu_star": ("mu_star", "symmetric_rho_min_r", "R- bound (36b) at mu*"),
    "rho_max_at_mu_star": ("mu_star", "symmetric_rho_max", "Q+ bound (36a) at mu*"),
}
# the equations of rho_SR and rho_RQ compare the largest singular values at two points: at each root, that value
# (generated *_point_largest_singular_value) is checked to be the largest of the point's three
LARGEST_AT = {"rho_SR": ("s", "r"), "rho_RQ": ("r", "q")}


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


def _largest_checked(root: str, r: Any) -> None:
    """At the enclosure r of rho_SR or rho_RQ, each point's chosen singular value is certainly its largest."""
    g = generated()
    for kind in LARGEST_AT[root]:
        chosen = getattr(g, f"{kind}_point_largest_singular_value")(r)
        values = getattr(g, f"{kind}_point_singular_values")(r)
        if sum(not v < chosen for v in values) != 1:
            raise ArithmeticError(f"the largest singular value at {kind.upper()}- is not the one chosen, at {root}")


def enclose_constants() -> dict[str, Enclosure]:
    """Certified enclosures of the named constants, keyed as in `orthoglide constants`."""
    flint = load_flint()
    g = generated()
    old = flint.ctx.prec
    flint.ctx.prec = PREC
    try:
        balls, methods = {}, {}
        for name, (function, equation) in ROOTS.items():
            balls[name], how = _newton(getattr(g, function), getattr(_gi, name))
            methods[name] = f"unique root of {equation} (generated {function}); {how}"
        for name, (root, function, formula) in DERIVED.items():
            balls[name] = getattr(g, function)(balls[root])
            methods[name] = f"{formula} (generated {function}), evaluated on the enclosure of {root}"
        for root in LARGEST_AT:
            _largest_checked(root, balls[root])
        out = {}
        for name in _gi.CONSTANTS:
            lo, hi = bounds(balls[name])
            lower, upper = decimal(lo, False), decimal(hi, True)
            out[name] = Enclosure(name, lower, upper, Fraction(upper) - Fraction(lower), methods[name])
        return out
    finally:
        flint.ctx.prec = old


__all__ = ["DECIMALS", "Enclosure", "enclose_constants"]

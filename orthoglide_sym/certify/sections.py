"""The certified extremes that settle Section 5.2: where the global minimiser of (27) switches, how far the
point formula falls short, which branch of (27), (29), (31), (33) gives the extreme where, and the
symmetric limits (36); recorded by `orthoglide certify --record` and judged by derivations/certified.py.

* grid: certified mu_min and mu_max over W_rho on a grid of joint limits (L = 1), each with the hull of the
  boxes that may hold the extreme and the family it lies in (`family`);
* switches: enclosures [a, b] of the joint limit rho_min (at rho_max = 6/5) where the global minimiser of
  the smallest factor leaves the face family (through S-) for the edge family (through R-), the edge
  family for the vertex Q-, and Q- for Q+: at rho_min = a it is certified in the first family, at b in the
  second (bisection on certified runs), so a switch lies in [a, b];
* shortfall: an enclosure of the largest shortfall of the point formula P(rho_min) = min(factor at S-, R-,
  Q-, Q+) over mu_min(rho_min) for rho_min in SHORTFALL_RANGE: on each cell [r1, r2] of a partition,
  P(r) - mu_min(r) <= max of P over the cell - mu_min(r1), since W_rho shrinks as rho_min grows
  (mu_min is non-decreasing); cells are split where that bound is largest;
* symmetric: at sample mu, the limits of (36) and the certified mu_min, mu_max over their W_rho.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction
from typing import Any

from . import matrices as mx
from .balls import bounds, exact_ball, precision
from .boxes import DIMENSION, cube
from .extremes import CertifiedExtreme, certified_extreme
from .taylor import Taylor, variables

F = Fraction
RHO_MAX = F(6, 5)  # the switch points of (27) and the shortfall are taken at this rho_max (as in claim eq27)
NEAR = F(1, 1000)  # a hull coordinate within this of a joint limit is "at" it
GRID_WIDTH = F(1, 10**9)
SWITCH_WIDTH = F(1, 10**12)  # the runs that classify a family near a switch resolve the extreme this finely
SWITCH_STEPS = 24
SWITCH_GOAL = F(1, 10**6)  # enclosures of the switch points at most this wide
# around rho_RQ, where the shortfall peaks (the grid's shortfall is smaller at its points below), to past the edge- -> Q- switch;
# the whole face and edge region would take hundreds of runs: the cell bound grows with the rise of mu_min across a cell
SHORTFALL_RANGE = (F(2239, 10000), F(6, 25))
SHORTFALL_GOAL = F(2, 10**5)
SHORTFALL_WIDTH = F(1, 10**7)
SHORTFALL_RUNS = 48
BOXES = 200_000
RHO_MIN_27 = ("1/10", "11/100", "57/500", "23/200", "29/250", "3/25", "3/20", "1/5", "28/125", "599/2500", "2397/10000", "1199/5000",
              "2399/10000", "6/25", "3/10", "1/2", "4/5", "41/50", "83/100", "9/10", "47/50", "19/20", "97/100", "49/50")
EXTRA = ((F(3, 25), F(21, 20)), (F(6, 25), F(21, 20)), (F(1, 2), F(21, 20)), (F(22, 25), F(21, 20)), (F(89, 100), F(21, 20)),
         (F(9, 10), F(21, 20)), (F(97, 100), F(21, 20)), (F(49, 50), F(21, 20)),
         (F(3, 25), F(23, 20)), (F(6, 25), F(23, 20)), (F(57, 100), F(23, 20)), (F(29, 50), F(23, 20)), (F(89, 100), F(23, 20)),
         (F(9, 10), F(23, 20)), (F(8, 25), F(6, 5)), (F(33, 100), F(6, 5)))
SYMMETRIC_MU = ("3/10", "2/5", "1/2", "53/100", "11/20", "3/5", "4/5")
STRATEGY2_MU = ("1/2", "53/100", "107/200", "27/50", "11/20")  # around mu* = 0.5387: strategy 2's W_rho meets [mu, 1/mu] iff mu >= mu*
CONSTANT_OFFSET = F(1, 10**12)  # mu_min at rho_SR, rho_RQ: enclosed between certified runs at the constant -+ this


def grid_points() -> list[tuple[Fraction, Fraction]]:
    """The joint limits of the grid: the regions and switches of (27) at rho_max = 6/5, those of (27) and (29) at 21/20, 23/20."""
    return [(F(r), RHO_MAX) for r in RHO_MIN_27] + list(EXTRA)


def family(e: CertifiedExtreme) -> str:
    """Where the extreme lies, from the hull of the boxes that may hold it (coordinates within NEAR of a limit are at it):
    "Q-"/"Q+" (every extremal point within NEAR of that vertex; `attained_at_vertex` says when it is exactly there),
    "edge-"/"edge+" (two joints at rho_min/rho_max, the third strictly between), "face-"/"face+" (one joint at a limit,
    the others strictly between), "mixed" otherwise."""
    lo, hi = e.lo, e.hi
    q_minus, q_plus = cube(lo, lo).corners().__next__(), cube(hi, hi).corners().__next__()
    if e.attained_at_vertex and e.where in (q_minus, q_plus):
        return "Q-" if e.where == q_minus else "Q+"
    if e.box is None:
        return "mixed"
    at_lo = [k for k, (a, b) in enumerate(e.box.bounds) if b <= lo + NEAR]
    at_hi = [k for k, (a, b) in enumerate(e.box.bounds) if a >= hi - NEAR]
    inner = [k for k, (a, b) in enumerate(e.box.bounds) if a > lo + NEAR and b < hi - NEAR]
    if len(at_lo) == DIMENSION or len(at_hi) == DIMENSION:
        return "Q-" if len(at_lo) == DIMENSION else "Q+"
    for pinned, sign in ((at_lo, "-"), (at_hi, "+")):
        if len(pinned) == 2 and len(inner) == 1 and not (at_lo and at_hi):
            return "edge" + sign
        if len(pinned) == 1 and len(inner) == 2 and not (at_lo and at_hi):
            return "face" + sign
    return "mixed"


def _entry(e: CertifiedExtreme) -> dict[str, Any]:
    return {**e.as_dict(), "family": family(e)}


def certify_point(rho_min: Fraction, rho_max: Fraction, width: Fraction = GRID_WIDTH) -> dict[str, Any]:
    """Certified mu_min and mu_max over W_rho(rho_min, rho_max), with their families."""
    low = certified_extreme("transmission", "min", "joint", rho_min, rho_max, None, width, BOXES)
    high = certified_extreme("transmission", "max", "joint", rho_min, rho_max, None, width, BOXES)
    return {"rho_min": str(rho_min), "rho_max": str(rho_max), "mu_min": _entry(low), "mu_max": _entry(high)}


def minimiser_family(rho_min: Fraction, rho_max: Fraction = RHO_MAX) -> tuple[str, CertifiedExtreme]:
    e = certified_extreme("transmission", "min", "joint", rho_min, rho_max, None, SWITCH_WIDTH, BOXES)
    return family(e), e


def switch(below: str, above: str, a: Fraction, b: Fraction, rho_max: Fraction = RHO_MAX) -> dict[str, Any]:
    """An enclosure [a, b] of a switch of the global minimiser from family `below` to `above` (module docstring)."""
    fa, ea = minimiser_family(a, rho_max)
    fb, eb = minimiser_family(b, rho_max)
    if (fa, fb) != (below, above):
        raise ArithmeticError(f"the bracket [{a}, {b}] of the switch {below} -> {above} certifies {fa} -> {fb}")
    for _ in range(SWITCH_STEPS):
        if b - a <= SWITCH_GOAL:
            break
        mid = (a + b) / 2
        fm, em = minimiser_family(mid, rho_max)
        if fm == below:
            a, ea = mid, em
        elif fm == above:
            b, eb = mid, em
        else:
            break  # a third family, or undecided: stop with the bracket proved so far
    return {
        "below": below, "above": above, "rho_max": str(rho_max), "lower": str(a), "upper": str(b),
        "at_lower": _entry(ea), "at_upper": _entry(eb),
    }


def point_formula_over(r1: Fraction, r2: Fraction, rho_max: Fraction = RHO_MAX) -> Any:
    """A ball containing, for every rho_min in [r1, r2], P(rho_min) = min(factor at S-, R-, Q-; factor at Q+ of rho_max), i.e.
    the smallest factor over the paper's critical points (generated *_point_smallest_factor, Q-axis closed forms)."""
    g = mx.generated()
    (r,) = variables(((r1 + r2) / 2,), ((r2 - r1) / 2,))
    values = [getattr(g, f"{kind}_point_smallest_factor")(r) for kind in ("s", "r", "q")]
    balls = [v.enclosure() if isinstance(v, Taylor) else v for v in values]
    top = g.qaxis_singular_values_from_rho(exact_ball(rho_max))
    balls.append(1 / top[0].max(top[1]))
    out = balls[0]
    for v in balls[1:]:
        out = out.min(v)
    return out


def shortfall(progress: Callable[[float, float, str], None] | None = None) -> dict[str, Any]:
    """An enclosure of max over SHORTFALL_RANGE of P(rho_min) - mu_min(rho_min), at rho_max = 6/5 (module docstring)."""
    lo, hi = SHORTFALL_RANGE
    mu: dict[Fraction, CertifiedExtreme] = {}

    def at(r: Fraction) -> CertifiedExtreme:
        if r not in mu:
            mu[r] = certified_extreme("transmission", "min", "joint", r, RHO_MAX, None, SHORTFALL_WIDTH, BOXES)
        return mu[r]

    cuts = [lo + (hi - lo) * F(k, 16) for k in range(17)]
    best_lower, best_at = None, None
    for _ in range(SHORTFALL_RUNS):
        cells = []
        for r1, r2 in zip(cuts, cuts[1:]):
            p = point_formula_over(r1, r2)
            upper = bounds(p)[1] - at(r1).lower
            cells.append((upper, r1, r2))
        for r in cuts:  # attained: P(r) - mu_min(r) >= P(r) - (upper end of its enclosure)
            value = bounds(point_formula_over(r, r))[0] - at(r).upper  # type: ignore[operator]
            if best_lower is None or value > best_lower:
                best_lower, best_at = value, r
        upper, r1, r2 = max(cells)
        if progress is not None:
            progress(float(SHORTFALL_GOAL), float(max(upper - best_lower, SHORTFALL_GOAL)), f"{len(mu)} runs")  # type: ignore[operator]
        if upper - best_lower <= SHORTFALL_GOAL:  # type: ignore[operator]
            break
        cuts = sorted(set(cuts) | {(r1 + r2) / 2})
    return {
        "rho_max": str(RHO_MAX), "range": [str(lo), str(hi)], "lower": str(best_lower), "upper": str(upper), "at": str(best_at),
        "cells": len(cuts) - 1, "complete": upper - best_lower <= SHORTFALL_GOAL,  # type: ignore[operator]
    }


def symmetric(mu: Fraction) -> dict[str, Any]:
    """The joint limits of (36) for [mu, 1/mu] (generated symmetric_rho_min_q/_r, symmetric_rho_max) taken inward to exact
    rationals, and the certified mu_min, mu_max over their W_rho."""
    g = mx.generated()
    m = exact_ball(mu)
    rho_min_ball = g.symmetric_rho_min_q(m).max(g.symmetric_rho_min_r(m))
    rho_max_ball = g.symmetric_rho_max(m)
    lo, hi = bounds(rho_min_ball)[1], bounds(rho_max_ball)[0]  # inward: W_rho of these limits lies inside the exact one
    point = certify_point(lo, hi)
    return {"mu": str(mu), **point}


def strategy2(mu: Fraction) -> dict[str, Any]:
    """Strategy 2's unit joint limits (the Q-axis technique, `design.unit_limits`) for [mu, 1/mu], exactly as computed
    in binary64, and the certified extremes over their W_rho."""
    from ..design import criterion, unit_limits

    lo, hi, *_ = unit_limits(2, criterion(mu=float(mu)))
    return {"mu": str(mu), **certify_point(F(lo), F(hi))}


def at_constant(name: str, rho_max: Fraction = RHO_MAX) -> dict[str, Any]:
    """An enclosure of mu_min at rho_min = the named constant (rho_SR or rho_RQ): mu_min is non-decreasing in rho_min, so
    it lies between the certified values at rationals just below and above the constant's enclosure."""
    from .constants import enclose_constants

    e = enclose_constants()[name]
    below, above = F(e.lower) - CONSTANT_OFFSET, F(e.upper) + CONSTANT_OFFSET
    low = certified_extreme("transmission", "min", "joint", below, rho_max, None, GRID_WIDTH, BOXES)
    high = certified_extreme("transmission", "min", "joint", above, rho_max, None, GRID_WIDTH, BOXES)
    return {"name": name, "rho_max": str(rho_max), "below": str(below), "above": str(above), "lower": str(low.lower), "upper": str(high.upper)}


def record_sections(progress: Callable[[float, float, str], None] | None = None) -> dict[str, Any]:
    """The "sections" entry of the certificate record."""
    with precision(128):
        points = grid_points()
        grid = []
        for k, (a, b) in enumerate(points):
            grid.append(certify_point(a, b))
            if progress is not None:
                progress(k + 1, len(points), "grid")
        switches = [
            switch("face-", "edge-", F(11, 100), F(3, 25)),
            switch("edge-", "Q-", F(1199, 5000), F(6, 25)),
            switch("Q-", "Q+", F(41, 50), F(83, 100)),
        ]
        return {
            "sections": {
                "grid": grid,
                "switches": switches,
                "shortfall": shortfall(),
                "at_constants": [at_constant(name) for name in ("rho_SR", "rho_RQ")],
                "symmetric": [symmetric(F(m)) for m in SYMMETRIC_MU],
                "strategy2": [strategy2(F(m)) for m in STRATEGY2_MU],
            }
        }


def describe(sections: dict[str, Any]) -> list[str]:
    """Prose for `orthoglide certify`."""
    lines = []
    for s in sections["switches"]:
        lines.append(
            f"At rho_max = {s['rho_max']} the global minimiser of the smallest factor moves from {s['below']} to {s['above']} for "
            f"rho_min in [{float(F(s['lower'])):.7f}, {float(F(s['upper'])):.7f}] (certified in each family at the two ends)."
        )
    f = sections["shortfall"]
    lines.append(
        f"The point formula (27) exceeds the true mu_min by at most [{float(F(f['lower'])):.6g}, {float(F(f['upper'])):.6g}] for rho_min in "
        f"[{F(f['range'][0])}, {F(f['range'][1])}], rho_max = {f['rho_max']} ({f['cells']} cells)."
    )
    lines.append(f"Certified mu_min and mu_max over {len(sections['grid'])} joint boxes, and at the symmetric limits (36) for "
                 f"{len(sections['symmetric'])} values of mu.")
    return lines




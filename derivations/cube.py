"""Section 5.3: the cube W_p = [p_min, p_max]^3 and the joint box [rho_min, rho_max]^3, from the inverse kinematics (3).

Two geometric facts that Table 3 and Proposition 2 rest on, derived here rather than read off the
critical points the paper names (L = 1, branch s = +1, cubes containing the isotropic point,
p_min <= 0 <= p_max):

- the joint range a cube spans (eq. 39, generalised). rho_x = p_x + sqrt(1 - p_y^2 - p_z^2) increases
  with p_x and decreases with |p_y|, |p_z| (`monotonicity`), so over the cube it is smallest at
  p_x = p_min, |p_y| = |p_z| = max(|p_min|, p_max) and largest at p_x = p_max, p_y = p_z = 0 (rho_y,
  rho_z alike, by symmetry);
- the largest cube inside a joint box (Proposition 2). The cube fits iff its joint range does; the
  upper end p_max + 1 fixes p_max, and the lower end is the smaller of its two branch expressions,
  each increasing in p_min, so the smallest p_min is the larger of their two roots.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from . import jacobian, kinematics
from .claims import text
from .model import L, px, py, pz

p_lo, p_hi = sp.symbols("p_min p_max", real=True)
r_lo, r_hi = sp.symbols("rho_min rho_max", positive=True)


@cache
def joint_x() -> sp.Expr:
    """rho_x on the branch s = +1 of (3), L = 1."""
    return kinematics.inverse_kinematics().subs(dict.fromkeys(kinematics.S, 1)).subs(L, 1)[0]


@cache
def monotonicity() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(d rho_x/d p_x, p_y d rho_x/d p_y, p_z d rho_x/d p_z): 1, and two non-positive terms (each -p^2 over a root)."""
    rho = joint_x()
    return tuple(sp.simplify(e) for e in (sp.diff(rho, px), py * sp.diff(rho, py), pz * sp.diff(rho, pz)))


@cache
def monotone() -> bool:
    """Is rho_x increasing in p_x and non-increasing in |p_y|, |p_z| inside the cylinders (radicand w > 0)?"""
    d_x, d_y, d_z = monotonicity()
    w = sp.Symbol("w", positive=True)
    radical = next(a for a in joint_x().atoms(sp.Pow) if a.exp == sp.Rational(1, 2))
    return d_x == 1 and all(bool(e.subs(radical, w).is_nonpositive) for e in (d_y, d_z))


@cache
def joint_range() -> tuple[sp.Expr, sp.Expr]:
    """(lowest, highest) joint value over the cube [p_min, p_max]^3 with p_min <= 0 <= p_max (eq. 39 generalised)."""
    rho = joint_x()
    widest = sp.sqrt(sp.Max(p_lo**2, p_hi**2))  # the largest |p_y| = |p_z| on the cube
    return rho.subs({px: p_lo, py: widest, pz: widest}), rho.subs({px: p_hi, py: 0, pz: 0})


@cache
def lower_end_branches() -> tuple[sp.Expr, sp.Expr]:
    """The lower end of `joint_range` as the smaller of two expressions: (vertex branch, |p_y| = |p_min|; edge branch, |p_y| = p_max)."""
    rho = joint_x()
    return rho.subs({px: p_lo, py: p_lo, pz: p_lo}), rho.subs({px: p_lo, py: p_hi, pz: p_hi})


@cache
def largest_cube() -> tuple[sp.Expr, sp.Expr]:
    """(p_min, p_max) of the largest cube [p_min, p_max]^3 inside [rho_min, rho_max]^3 (Proposition 2).

    p_max solves upper end = rho_max; p_min is the larger of the roots of the two branches of the lower
    end = rho_min (each branch increasing in p_min), the vertex branch's root being the one through the
    isotropic point (p_min = 0 at rho_min = 1), i.e. the Q coordinate of eq. (17).
    """
    _, high = joint_range()
    p_max, = sp.solve(sp.Eq(high, r_hi), p_hi)
    vertex, edge = lower_end_branches()
    roots = sp.solve(sp.Eq(vertex, r_lo), p_lo)
    at_vertex = next(e for e in roots if sp.simplify(e.subs(r_lo, 1)) == 0)
    at_edge, = sp.solve(sp.Eq(edge.subs(p_hi, p_max), r_lo), p_lo)
    return sp.Max(sp.simplify(at_vertex), sp.simplify(at_edge)), p_max


@cache
def largest_cube_conditions() -> tuple[bool, str]:
    """What `largest_cube` rests on, checked: each branch of the lower end increases with p_min (p_min in (-1/sqrt(3), 0)),
    and the edge p_max - p_min grows with p_max while p_max < 1/sqrt(6), which holds for every regular joint box."""
    vertex, edge = lower_end_branches()
    slopes = [sp.simplify(sp.diff(e, p_lo)) for e in (vertex, edge)]
    negative = sp.Interval.open(-1 / sp.sqrt(3), 0)
    increasing = all(negative.is_subset(sp.solve_univariate_inequality(d > 0, p_lo, relational=False)) for d in slopes)
    at_edge, = sp.solve(sp.Eq(edge, r_lo), p_lo)
    growth = sp.simplify(sp.diff(p_hi - at_edge, p_hi))
    grows = sp.Interval.Ropen(0, 1 / sp.sqrt(6)).is_subset(sp.solve_univariate_inequality(growth > 0, p_hi, relational=False))
    top = jacobian.qaxis_regular_rho_max()  # the largest rho_max of a regular joint box
    room = bool(top - 1 < 1 / sp.sqrt(6))
    return increasing and grows and room, (
        f"d(lower end)/dp_min on the two branches = {text(slopes)} > 0 on (-1/sqrt(3), 0): {increasing}; "
        f"d(edge)/dp_max = {text(growth)} > 0 on [0, 1/sqrt(6)): {grows}; rho_max - 1 <= {text(top)} - 1 < 1/sqrt(6): {room}"
    )

"""Eq. (1), the only input of every derivation, and the symbols shared by all modules.

Names: p = (px, py, pz) the tool point, rho = (rx, ry, rz) the prismatic joint values,
L the parallelogram link length, chi the Q-axis parameter of Section 3.2.
"""

from __future__ import annotations

import sympy as sp

px, py, pz = sp.symbols("px py pz", real=True)
rx, ry, rz = sp.symbols("rx ry rz", positive=True)
L = sp.symbols("L", positive=True)
chi = sp.symbols("chi", real=True)

P = sp.Matrix([px, py, pz])
RHO = sp.Matrix([rx, ry, rz])
AXES = ("x", "y", "z")


def constraint_equations(p: sp.Matrix = P, rho: sp.Matrix = RHO, length: sp.Expr = L) -> sp.Matrix:
    """Eq. (1): |p - rho_i e_i|^2 - L^2 = 0 for i = x, y, z (bar i joins joint i to p)."""
    return sp.Matrix(
        [sum(((p[j] - rho[i]) if j == i else p[j]) ** 2 for j in range(3)) - length**2 for i in range(3)]
    )


def bar(i: int, p: sp.Matrix = P, rho: sp.Matrix = RHO) -> sp.Matrix:
    """The bar vector of leg i, from its prismatic joint (rho_i e_i) to the tool point."""
    return p - rho[i] * sp.eye(3)[:, i]


# Assumption-free copies, for the checked programs of the code generator: there a requirement such as
# rho_x > 0 must stay a comparison to be printed, where SymPy would evaluate it to True for positive rx.
PLAIN = {s: sp.Symbol(s.name) for s in (px, py, pz, rx, ry, rz, L)}


def plain(e: sp.Basic) -> sp.Basic:
    """`e` in the assumption-free symbols (PLAIN)."""
    return e.xreplace(PLAIN)

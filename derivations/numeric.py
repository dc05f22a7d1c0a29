"""Double-precision numpy versions of the derived kinematics, for the numeric checks of the claims.

Lambdified from the derived expressions (never from the runtime or the printed forms); unit L.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache

import numpy as np
import sympy as sp

from . import jacobian, kinematics, printed
from .model import RHO, L, P


@cache
def model():
    """(ik, dk, margin, J^-1 entries) as numpy functions: IK branch s = +1, DK mode m = -1."""
    ik = sp.lambdify((*P,), list(kinematics.inverse_kinematics().subs(dict.fromkeys(kinematics.S, 1)).subs(L, 1)), "numpy")
    dk = sp.lambdify((*RHO,), list(kinematics.direct_kinematics().subs(printed.m, -1).subs(L, 1)), "numpy")
    margin = sp.lambdify((*RHO,), kinematics.existence_margin().subs(L, 1), "numpy")
    entries = sp.lambdify((*P, *RHO), list(jacobian.inverse_jacobian()), "numpy")
    return ik, dk, margin, entries


def factors(p: np.ndarray, rho: np.ndarray) -> np.ndarray:
    """Transmission factors (ascending, shape (n, 3)) at poses p, rho of shape (n, 3)."""
    entries = model()[3]
    jinv = np.stack(np.broadcast_arrays(*entries(*p.T, *rho.T)), -1).reshape(-1, 3, 3)
    return np.sort(1.0 / np.linalg.svd(jinv, compute_uv=False), axis=-1)


def factors_at_joints(rho: np.ndarray) -> np.ndarray:
    p = np.stack(np.broadcast_arrays(*model()[1](*rho.T)), -1)
    return factors(p, rho)


# the symmetric curves of the joint box [lo, hi]^3, as joint vectors of the parameter t in [lo, hi]
CURVES: dict[str, Callable[[float, float, np.ndarray], tuple]] = {
    "edge-": lambda lo, hi, t: (lo, lo, t),
    "edge+": lambda lo, hi, t: (hi, hi, t),
    "face-": lambda lo, hi, t: (lo, t, t),
    "face+": lambda lo, hi, t: (hi, t, t),
    "edge-mixed": lambda lo, hi, t: (lo, hi, t),
}


def curve_extreme(name: str, lo: float, hi: float, pick: str, samples: int = 129) -> tuple[float, float]:
    """Extreme of the smallest (pick='min') or largest (pick='max') factor along the curve `name` of the joint box.

    Dense scan, then golden-section refinement of the best bracket to ~1e-13. Returns (value, t).
    """

    def curve(t: np.ndarray) -> np.ndarray:
        return np.stack(np.broadcast_arrays(*CURVES[name](lo, hi, t)), -1)

    column = 0 if pick == "min" else -1
    sign = 1.0 if pick == "min" else -1.0

    def f(t: np.ndarray) -> np.ndarray:
        return sign * factors_at_joints(curve(np.atleast_1d(t)))[:, column]

    grid = np.linspace(lo, hi, samples)
    scanned = f(grid)
    k = int(np.argmin(scanned))
    a, b = grid[max(k - 1, 0)], grid[min(k + 1, samples - 1)]
    g = (np.sqrt(5.0) - 1.0) / 2.0
    for _ in range(60):
        c, d = b - g * (b - a), a + g * (b - a)
        fc, fd = f(np.array([c, d]))
        a, b = (a, d) if fc < fd else (c, b)
    t = (a + b) / 2
    best = min((float(f(t)[0]), t), (float(scanned[k]), float(grid[k])))
    return sign * best[0], best[1]

"""Double-precision numpy versions of the derived kinematics, for the numeric checks of the claims.

Lambdified from the derived expressions (never from the runtime or the printed forms); unit L.
`search` finds the extremes of a quantity over a whole box (the joint box of W_rho, possibly cut
by rho_x + rho_y + rho_z <= sum_max, or the Cartesian cube W_p): a grid on the faces x = lo and
x = hi (the others follow by the permutation symmetry of the model and of the box), an interior
grid and, with the cut, a grid on its plane; then a pattern search (coordinate and face-diagonal
directions, step halving to 1e-12) from the best samples, kept inside the set.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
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


FACE_GRID, INTERIOR_GRID, STARTS, SMALLEST_STEP = 41, 11, 6, 1e-12
DIRECTIONS = np.array([s * e for e in (*np.eye(3), *(np.eye(3)[i] - np.eye(3)[j] for i, j in ((0, 1), (0, 2), (1, 2)))) for s in (1.0, -1.0)])


@dataclass(frozen=True)
class Box:
    """[lo, hi]^3 in joint coordinates ("joint", optionally cut by rho_x + rho_y + rho_z <= sum_max) or Cartesian ones."""

    lo: float
    hi: float
    coordinates: str = "joint"
    sum_max: float | None = None


@dataclass(frozen=True)
class Found:
    """The extreme found by `search` and where: (value, point of the box)."""

    value: float
    where: tuple[float, float, float]


def quantity(box: Box, name: str, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(part to minimise, part to maximise) of `name` at the points x (n, 3) of the box; NaN where not defined.

    "transmission": the smallest and largest transmission factor (unreachable joint values: NaN);
    "joints" (cubes): the smallest and largest joint value by (3); "margin" (joint boxes): the assembly margin of (4).
    """
    ik, dk, margin, _ = model()
    if box.coordinates == "cartesian":
        rho = np.stack(np.broadcast_arrays(*ik(*x.T)), -1)
        if name == "joints":
            return rho.min(axis=1), rho.max(axis=1)
        f = factors(x, rho)
        return f[:, 0], f[:, -1]
    m = np.broadcast_to(margin(*x.T), x.shape[:1]).astype(float)
    if name == "margin":
        return m, m
    low, high = np.full(len(x), np.nan), np.full(len(x), np.nan)
    reachable = m > 0
    if reachable.any():
        f = factors_at_joints(x[reachable])
        low[reachable], high[reachable] = f[:, 0], f[:, -1]
    return low, high


def _samples(box: Box) -> np.ndarray:
    u = np.linspace(box.lo, box.hi, FACE_GRID)
    a, b = (m.ravel() for m in np.meshgrid(u, u))
    faces = [np.stack([np.full_like(a, fixed), a, b], -1) for fixed in (box.lo, box.hi)]
    v = np.linspace(box.lo, box.hi, INTERIOR_GRID)
    points = np.concatenate([*faces, np.stack(np.meshgrid(v, v, v), -1).reshape(-1, 3)])
    if box.sum_max is None:
        return points
    c = box.sum_max - a - b
    plane = np.stack([a, b, c], -1)[(c >= box.lo) & (c <= box.hi)]
    return np.concatenate([points[points.sum(axis=1) <= box.sum_max], plane])


def _inside(box: Box, x: np.ndarray) -> np.ndarray:
    """x clipped to the box, NaN rows where it breaks the cut."""
    x = np.clip(x, box.lo, box.hi)
    if box.sum_max is not None:
        x[x.sum(axis=-1) > box.sum_max * (1 + 1e-15)] = np.nan
    return x


def _refine(box: Box, f: Callable[[np.ndarray], np.ndarray], starts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pattern search minimising f from each start, all starts at once; returns (points, values)."""
    x, fx = starts.copy(), f(starts)
    step = np.full(len(x), (box.hi - box.lo) / (FACE_GRID - 1))
    while np.any(step > SMALLEST_STEP):
        trial = _inside(box, x[:, None, :] + step[:, None, None] * DIRECTIONS[None])
        values = f(trial.reshape(-1, 3)).reshape(len(x), len(DIRECTIONS))
        values = np.where(np.isnan(values), np.inf, values)
        best = np.argmin(values, axis=1)
        better = values[np.arange(len(x)), best] < fx
        x[better] = trial[better, best[better]]
        fx[better] = values[better, best[better]]
        step[~better] /= 2
    return x, fx


def search(box: Box, name: str) -> tuple[Found, Found]:
    """(smallest of the low part, largest of the high part) of `quantity` over the whole box."""
    points = _samples(box)
    return _extreme(box, name, points, 0, 1.0), _extreme(box, name, points, 1, -1.0)


def _extreme(box: Box, name: str, points: np.ndarray, column: int, sign: float) -> Found:
    """The smallest of sign * (part `column` of `quantity`): the best samples, refined."""

    def f(x: np.ndarray) -> np.ndarray:
        with np.errstate(all="ignore"):
            v = sign * quantity(box, name, np.nan_to_num(x, nan=box.lo))[column]
        return np.where(np.isnan(x).any(axis=1) | np.isnan(v), np.inf, v)

    order = np.argsort(f(points))[:STARTS]
    x, fx = _refine(box, f, points[order])
    k = int(np.argmin(fx))
    return Found(float(sign * fx[k]), (float(x[k, 0]), float(x[k, 1]), float(x[k, 2])))

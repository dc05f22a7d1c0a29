"""Extremes of a dexterity index over a box: the joint box of W_rho or the Cartesian cube W_p.

Both sets are boxes [lo, hi]^3 in some coordinates (joint values through the direct
kinematics, or Cartesian ones through the inverse kinematics); the joint box may be cut by
the software constraint rho_x + rho_y + rho_z <= rho_sum_max (Section 6). The search runs
(1) along the box's symmetric curves, where the paper's critical points lie (edges with two
coordinates at a limit, face diagonals, mixed edges), by a scan and golden-section
refinement, and (2) over a grid on every face (and on the constraint plane), refining the
best face sample by a compass search. The better of the two is returned, with where it was
found. Unit link length; the indices are dimensionless.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .generated import jacobian as _gj
from .generated import kinematics as _gk

Array = NDArray[np.floating[Any]]
Point = tuple[float, float, float]
Index = Callable[[Array, Array], tuple[Array, Array]]  # (coordinates, J^-1) -> (part to minimise, part to maximise)

CURVES: dict[str, Callable[[Any, Any, Any], tuple[Any, Any, Any]]] = {
    "edge-": lambda lo, hi, t: (lo, lo, t),
    "edge+": lambda lo, hi, t: (hi, hi, t),
    "face-": lambda lo, hi, t: (lo, t, t),
    "face+": lambda lo, hi, t: (hi, t, t),
    "edge-mixed": lambda lo, hi, t: (lo, hi, t),
}
INTERIOR = {"edge-": "R-", "edge+": "R+", "face-": "S-", "face+": "S+", "edge-mixed": "edge-mixed"}
SAMPLES, GOLDEN_STEPS, FACE_GRID, COMPASS_STEPS = 33, 48, 25, 60
FACE_STARTS = 8  # local minima of the face grids refined by a compass search, lowest first


def transmission(x: Array, jinv: Array) -> tuple[Array, Array]:
    """(smallest, largest) velocity transmission factor: 1/sigma_max(J^-1), 1/sigma_min(J^-1) (Section 4.3)."""
    sigma = np.linalg.svd(jinv, compute_uv=False)
    with np.errstate(divide="ignore"):
        return 1.0 / sigma[..., 0], 1.0 / sigma[..., -1]


def manipulability(x: Array, jinv: Array) -> tuple[Array, Array]:
    """w = |det J^-1| (eq. 8), both to be minimised and maximised."""
    w = np.abs(np.linalg.det(jinv))
    return w, w


def condition(x: Array, jinv: Array) -> tuple[Array, Array]:
    """cond(J^-1) = sigma_max/sigma_min (eq. 13)."""
    sigma = np.linalg.svd(jinv, compute_uv=False)
    with np.errstate(divide="ignore"):
        c = sigma[..., 0] / sigma[..., -1]
    return c, c


def assembly_margin(x: Array, jinv: Array) -> tuple[Array, Array]:
    """(B^2 - 4AC)/B^2 of eq. (4) at joint values x: its minimum <= 0 iff the set meets the parallel singularity."""
    with np.errstate(invalid="ignore", divide="ignore"):
        margin = _gk.direct_kinematics_margin(*np.moveaxis(x, -1, 0), 1.0)
    return margin, margin


INDICES: dict[str, Index] = {
    "transmission": transmission,
    "manipulability": manipulability,
    "condition": condition,
    "assembly_margin": assembly_margin,
}


@dataclass(frozen=True)
class Box:
    """[lo, hi]^3 in joint coordinates ("joint", with optional rho_sum_max) or Cartesian ones ("cartesian")."""

    lo: float
    hi: float
    coordinates: str = "joint"
    rho_sum_max: float | None = None

    def jinv(self, x: Array) -> tuple[Array, Array]:
        """(J^-1 (..., 3, 3), feasible (...)) at coordinates x (..., 3); infeasible entries hold the identity."""
        with np.errstate(invalid="ignore", divide="ignore"):
            if self.coordinates == "joint":
                rho = x
                feasible = _gk.direct_kinematics_margin(*np.moveaxis(rho, -1, 0), 1.0) > 0
                p = np.stack(_gk.direct_kinematics(*np.moveaxis(rho, -1, 0), 1.0, -1), axis=-1)
                if self.rho_sum_max is not None:
                    feasible &= rho.sum(axis=-1) <= self.rho_sum_max * (1 + 1e-12)
            else:
                p = x
                radicand = 1.0 - (np.sum(p**2, axis=-1, keepdims=True) - p**2)
                feasible = np.all(radicand > 0, axis=-1)
                rho = np.stack(_gk.inverse_kinematics(*np.moveaxis(p, -1, 0), 1.0, 1, 1, 1), axis=-1)
            jinv = _gj.inverse_jacobian(*np.moveaxis(p, -1, 0), *np.moveaxis(rho, -1, 0))
        feasible &= np.all(np.isfinite(jinv), axis=(-2, -1))
        jinv[~feasible] = np.eye(3)
        return jinv, feasible


@dataclass(frozen=True)
class Extreme:
    value: float
    where: Point  # coordinates of the box (joint or Cartesian, unit L)
    kind: str  # Q-, Q+, R-, R+, S-, S+, vertex, edge-mixed, face


def _objective(box: Box, index: Index, pick: str) -> Callable[[Array], Array]:
    sign = 1.0 if pick == "min" else -1.0

    def f(x: Array) -> Array:
        jinv, feasible = box.jinv(x)
        if index is assembly_margin:  # defined beyond the reachable set: only the software constraint applies
            feasible = x.sum(axis=-1) <= box.rho_sum_max * (1 + 1e-12) if box.rho_sum_max is not None else np.ones(x.shape[:-1], bool)
        low, high = index(x, jinv)
        value = sign * (low if pick == "min" else high)
        return np.where(feasible & ~np.isnan(value), value, np.inf)

    return f


def _golden(f: Callable[[Array], Array], build: Callable[[Array], Array], a: Array, b: Array) -> tuple[Array, Array]:
    g = (np.sqrt(5.0) - 1.0) / 2.0
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = f(build(c)), f(build(d))
    for _ in range(GOLDEN_STEPS):
        left = fc < fd
        a, b = np.where(left, a, c), np.where(left, d, b)
        c, d = np.where(left, b - g * (b - a), d), np.where(left, c, a + g * (b - a))
        fresh = f(build(np.where(left, c, d)))
        fc, fd = np.where(left, fresh, fd), np.where(left, fc, fresh)
    return np.where(fc < fd, fc, fd), np.where(fc < fd, c, d)


def _curves(box: Box, f: Callable[[Array], Array]) -> tuple[float, tuple[float, float, float], str]:
    best: tuple[float, Point, str] = (np.inf, (np.nan, np.nan, np.nan), "")
    lo, hi = np.float64(box.lo), np.float64(box.hi)
    for name, curve in CURVES.items():

        def build(t: Array, curve: Callable[[Any, Any, Any], tuple[Any, Any, Any]] = curve) -> Array:
            return np.stack(np.broadcast_arrays(*curve(lo, hi, t)), axis=-1)

        grid = np.linspace(lo, hi, SAMPLES)
        scanned = f(build(grid))
        k = _local_minima(scanned)  # every dip of the scan is refined, not only the lowest sample
        refined, at = _golden(f, build, grid[np.maximum(k - 1, 0)], grid[np.minimum(k + 1, SAMPLES - 1)])
        values, ts = np.concatenate([refined, scanned[k]]), np.concatenate([at, grid[k]])
        j = int(np.argmin(values))
        if values[j] < best[0]:
            best = (float(values[j]), _point(build(np.array(ts[j]))), _kind(name, float(ts[j]), box))
    return best


def _local_minima(values: Array) -> NDArray[np.intp]:
    """Indices of the samples no larger than their neighbours (finite ones; the first sample if none is finite)."""
    padded = np.concatenate([[np.inf], values, [np.inf]])
    k = np.flatnonzero((values <= padded[:-2]) & (values <= padded[2:]) & np.isfinite(values))
    return k if len(k) else np.array([int(np.argmin(values))])


def _point(x: Array) -> Point:
    return (float(x[0]), float(x[1]), float(x[2]))


def _kind(curve: str, t: float, box: Box) -> str:
    rho = CURVES[curve](np.float64(box.lo), np.float64(box.hi), np.float64(t))
    tol = 1e-7 * (box.hi - box.lo)
    if abs(t - box.lo) > tol and abs(t - box.hi) > tol:
        return INTERIOR[curve]
    if np.allclose(rho, box.lo, atol=tol):
        return "Q-"
    if np.allclose(rho, box.hi, atol=tol):
        return "Q+"
    return "vertex"


def _faces(box: Box) -> Array:
    """Grid points on the six faces (and on the plane rho_x + rho_y + rho_z = rho_sum_max inside the box)."""
    u = np.linspace(box.lo, box.hi, FACE_GRID)
    a, b = (m.ravel() for m in np.meshgrid(u, u))
    points = []
    for axis in range(3):
        for fixed in (box.lo, box.hi):
            cols = [a, b]
            cols.insert(axis, np.full_like(a, fixed))
            points.append(np.stack(cols, axis=-1))
    if box.rho_sum_max is not None:
        c = box.rho_sum_max - a - b
        inside = (c >= box.lo) & (c <= box.hi)
        points.append(np.stack([a[inside], b[inside], c[inside]], axis=-1))
    return np.concatenate(points)


def _project(box: Box, x: Array) -> Array:
    """Clip into the box and, for the constrained joint box, back onto rho_x + rho_y + rho_z <= rho_sum_max."""
    x = np.clip(x, box.lo, box.hi)
    if box.rho_sum_max is not None:
        excess = np.maximum(x.sum(axis=-1, keepdims=True) - box.rho_sum_max, 0.0)
        x = np.clip(x - excess / 3.0, box.lo, box.hi)
    return x


def _compass(box: Box, f: Callable[[Array], Array], x: Array, fx: float) -> tuple[float, Array]:
    """Compass search from x on the boundary face it lies on (coordinates at a limit stay there)."""
    free = ~(np.isclose(x, box.lo) | np.isclose(x, box.hi))
    step = (box.hi - box.lo) / (FACE_GRID - 1)
    directions = np.concatenate([np.eye(3), -np.eye(3)])
    if box.rho_sum_max is not None and np.isclose(x.sum(), box.rho_sum_max):
        directions = np.array([[1, -1, 0], [1, 0, -1], [0, 1, -1], [-1, 1, 0], [-1, 0, 1], [0, -1, 1]], dtype=float)
    directions = directions[np.all((directions == 0) | free, axis=1)] if free.any() else directions[:0]
    for _ in range(COMPASS_STEPS):
        if not len(directions):
            break
        trials = _project(box, x + step * directions)
        values = f(trials)
        k = int(np.argmin(values))
        if values[k] < fx:
            x, fx = trials[k], float(values[k])
        else:
            step /= 2
    return fx, x


def extreme(box: Box, index: str, pick: str) -> Extreme:
    """The minimum (pick="min") of the index's lower part or the maximum (pick="max") of its upper part over the box."""
    sign = 1.0 if pick == "min" else -1.0
    f = _objective(box, INDICES[index], pick)
    value, where, kind = _curves(box, f)
    points = _faces(box)
    values = f(points)
    for k in _face_minima(values)[:FACE_STARTS]:  # the lowest local minima of the face grids, each refined
        if not values[k] < value - 1e-12 * max(1.0, abs(value)):
            break
        face_value, x = _compass(box, f, points[k], float(values[k]))
        if face_value < value - 1e-12 * max(1.0, abs(value)):
            value, where, kind = face_value, _point(x), "face"
    return Extreme(sign * value, where, kind)


def _face_minima(values: Array) -> NDArray[np.intp]:
    """Indices (into the face points) of the grid samples no larger than their grid neighbours, lowest first."""
    n = FACE_GRID * FACE_GRID
    faces = values[: 6 * n].reshape(6, FACE_GRID, FACE_GRID)
    padded = np.pad(faces, ((0, 0), (1, 1), (1, 1)), constant_values=np.inf)
    centre = padded[:, 1:-1, 1:-1]
    local = np.isfinite(centre)
    for di, dj in ((0, 1), (2, 1), (1, 0), (1, 2)):
        local &= centre <= padded[:, di : di + FACE_GRID, dj : dj + FACE_GRID]
    k = np.flatnonzero(local.ravel())
    rest = np.arange(6 * n, len(values))  # the points on the constraint plane: only the lowest of them
    if len(rest) and np.isfinite(values[rest]).any():
        k = np.append(k, rest[int(np.argmin(values[rest]))])
    if not len(k):
        k = np.array([int(np.argmin(values))])
    return k[np.argsort(values[k], kind="stable")]

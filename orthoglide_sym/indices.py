"""Global velocity-transmission indices over the joint-bounded workspace W_rho (Section 5.2).

W_rho is the image of the joint box [rho_min, rho_max]^3 under the direct kinematics (mode
m = -1). The paper's critical points Q, R, S (eqs. 17-26) sit on the box's symmetric
curves: the edges rho_i = rho_j = limit and the face diagonals rho_i = limit, rho_j = rho_k.
The derivations found (claim eq27) that below rho_RQ the minimum lies on those curves but
off the printed points R-, S-; so the extremes are found by a vectorised search along the
curves (plus the mixed edges rho_i = rho_min, rho_j = rho_max), and the paper's point
formulas are kept for comparison (`point_formula_indices`). The test suite checks both
against a brute-force search over all of W_rho.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

import numpy as np
from numpy.typing import NDArray

from .errors import InputError
from .generated import critical_points as _cp
from .generated import jacobian as _gj
from .generated import kinematics as _gk
from .validate import positive, real

Array = NDArray[np.float64]
SQRT_3_2 = float(np.sqrt(1.5))

# joint vector on each symmetric curve of the box [lo, hi]^3, as a function of the parameter t in [lo, hi]
CURVES: dict[str, Callable[[Array, Array, Array], tuple[Array, Array, Array]]] = {
    "edge-": lambda lo, hi, t: (lo, lo, t),
    "edge+": lambda lo, hi, t: (hi, hi, t),
    "face-": lambda lo, hi, t: (lo, t, t),
    "face+": lambda lo, hi, t: (hi, t, t),
    "edge-mixed": lambda lo, hi, t: (lo, hi, t),
}
# what the paper calls a point found at the interior of each curve
INTERIOR = {"edge-": "R-", "edge+": "R+", "face-": "S-", "face+": "S+", "edge-mixed": "edge-mixed"}
SAMPLES, GOLDEN_STEPS = 33, 48


def transmission_factors_at_joints(rx: Array, ry: Array, rz: Array) -> tuple[Array, Array]:
    """(smallest, largest) transmission factor at joint values rho (unit L, mode m = -1); NaN where no assembly."""
    rx, ry, rz = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (rx, ry, rz)))
    with np.errstate(invalid="ignore", divide="ignore"):
        reachable = _gk.direct_kinematics_margin(rx, ry, rz, 1.0) > 0
        p = _gk.direct_kinematics(rx, ry, rz, 1.0, -1)
        jinv = _gj.inverse_jacobian(*p, rx, ry, rz)
    jinv[~reachable] = np.eye(3)
    sigma = np.linalg.svd(jinv, compute_uv=False)
    with np.errstate(divide="ignore"):
        low, high = 1.0 / sigma[..., 0], 1.0 / sigma[..., -1]
    low[~reachable] = np.nan
    high[~reachable] = np.nan
    return low, high


def _curve_search(lo: Array, hi: Array, curve: str, pick: str) -> tuple[Array, Array]:
    """Best value of the smallest (pick='min') or largest (pick='max') factor along `curve`, and its t."""
    build = CURVES[curve]
    sign = 1.0 if pick == "min" else -1.0

    def f(t: Array) -> Array:
        low, high = transmission_factors_at_joints(*build(lo[..., None] + 0 * t, hi[..., None] + 0 * t, t))
        value = sign * (low if pick == "min" else high)
        return np.where(np.isnan(value), np.inf, value)

    grid = lo[..., None] + (hi - lo)[..., None] * np.linspace(0.0, 1.0, SAMPLES)
    scanned = f(grid)
    k = np.argmin(scanned, axis=-1)
    a = np.take_along_axis(grid, np.maximum(k - 1, 0)[..., None], -1)
    b = np.take_along_axis(grid, np.minimum(k + 1, SAMPLES - 1)[..., None], -1)
    g = (np.sqrt(5.0) - 1.0) / 2.0
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = f(c), f(d)
    for _ in range(GOLDEN_STEPS):
        left = fc < fd
        a, b = np.where(left, a, c), np.where(left, d, b)
        c, d = np.where(left, b - g * (b - a), d), np.where(left, c, a + g * (b - a))
        fresh = f(np.where(left, c, d))
        fc, fd = np.where(left, fresh, fd), np.where(left, fc, fresh)
    candidates = np.concatenate([scanned, fc, fd], axis=-1)
    ts = np.concatenate([grid, c, d], axis=-1)
    best = np.argmin(candidates, axis=-1)[..., None]
    return sign * np.take_along_axis(candidates, best, -1)[..., 0], np.take_along_axis(ts, best, -1)[..., 0]


def _label(curve: str, t: float, lo: float, hi: float) -> str:
    rho = CURVES[curve](np.float64(lo), np.float64(hi), np.float64(t))
    tol = 1e-7 * (hi - lo)
    if abs(t - lo) > tol and abs(t - hi) > tol:
        return INTERIOR[curve]
    if np.allclose(rho, lo, atol=tol):
        return "Q-"
    if np.allclose(rho, hi, atol=tol):
        return "Q+"
    return "vertex"


@dataclass(frozen=True)
class GlobalIndices:
    """Extreme transmission factors over W_rho: mu_min = min over W_rho of the smallest factor, mu_max the largest.

    `critical_min`/`critical_max` name the kind of point where each is attained (Q-, Q+: the vertices on
    the Q-axis; R-, R+: edge points with two joints at the limit; S-, S+: face points; 'vertex': another
    vertex); `where_min`/`where_max` are the joint values there. When W_rho holds a parallel singularity
    (rho_max >= sqrt(3/2) L, claim sec5.2-singular), mu_max is None.
    """

    rho_min: float
    rho_max: float
    L: float
    mu_min: float
    mu_max: float | None
    critical_min: str
    critical_max: str | None
    where_min: tuple[float, float, float]
    where_max: tuple[float, float, float] | None
    singular: bool


def check_joint_limits(rho_min: Any, rho_max: Any, L: Any) -> tuple[float, float, float]:
    """Validated (rho_min, rho_max, L): 0 < rho_min <= L <= rho_max <= 2L."""
    L = positive("L", L)
    lo, hi = real("rho_min", rho_min), real("rho_max", rho_max)
    if lo <= 0:
        raise InputError(f"rho_min must be positive (eq. 2), got {lo:g}")
    if hi > 2 * L:
        raise InputError(f"rho_max must be at most 2L = {2 * L:g} (eq. 2), got {hi:g}")
    if lo >= hi:
        raise InputError(f"rho_min must be smaller than rho_max, got {lo:g} >= {hi:g}")
    if not lo <= L <= hi:
        raise InputError(f"the joint range [{lo:g}, {hi:g}] must contain the isotropic value L = {L:g}")
    return lo, hi, L


def global_indices(rho_min: Any, rho_max: Any, L: Any = 1.0) -> GlobalIndices:
    """mu_min and mu_max over W_rho for the joint limits [rho_min, rho_max] (Section 5.2)."""
    lo, hi, L = check_joint_limits(rho_min, rho_max, L)
    found = extreme_arrays(np.array([lo / L]), np.array([hi / L]))
    singular = bool(found["singular"][0])

    def where(curve: str, t: float) -> tuple[float, float, float]:
        return tuple(float(v) * L for v in CURVES[curve](np.float64(lo / L), np.float64(hi / L), np.float64(t)))

    cmin, tmin = found["curve_min"][0], found["t_min"][0]
    cmax, tmax = found["curve_max"][0], found["t_max"][0]
    return GlobalIndices(
        rho_min=lo,
        rho_max=hi,
        L=L,
        mu_min=float(found["mu_min"][0]),
        mu_max=None if singular else float(found["mu_max"][0]),
        critical_min=_label(cmin, tmin, lo / L, hi / L),
        critical_max=None if singular else _label(cmax, tmax, lo / L, hi / L),
        where_min=where(cmin, tmin),
        where_max=None if singular else where(cmax, tmax),
        singular=singular,
    )


def extreme_arrays(rho_min: Array, rho_max: Array) -> dict[str, Any]:
    """Vectorised core of `global_indices` for unit joint limits (arrays of the same shape).

    Returns arrays mu_min, mu_max (inf where singular), singular, and for each extreme the curve
    name and parameter t where it is attained.
    """
    lo, hi = np.broadcast_arrays(np.asarray(rho_min, dtype=float), np.asarray(rho_max, dtype=float))
    names = list(CURVES)
    mins = [_curve_search(lo, hi, c, "min") for c in names]
    maxs = [_curve_search(lo, hi, c, "max") for c in names]
    min_values = np.stack([v for v, _ in mins])
    max_values = np.stack([v for v, _ in maxs])
    i_min, i_max = np.argmin(min_values, axis=0), np.argmax(max_values, axis=0)
    singular = hi >= SQRT_3_2
    mu_max = np.where(singular, np.inf, np.take_along_axis(max_values, i_max[None], 0)[0])
    return {
        "mu_min": np.take_along_axis(min_values, i_min[None], 0)[0],
        "mu_max": mu_max,
        "singular": singular,
        "curve_min": np.array(names)[i_min],
        "t_min": np.take_along_axis(np.stack([t for _, t in mins]), i_min[None], 0)[0],
        "curve_max": np.array(names)[i_max],
        "t_max": np.take_along_axis(np.stack([t for _, t in maxs]), i_max[None], 0)[0],
    }


def point_formula_indices(rho_min: Any, rho_max: Any) -> tuple[Array, Array]:
    """The paper's estimate: extremes over the points Q+-, R+-, S+- only (eqs. 17-26), unit joint limits.

    Exact for mu_max and for mu_min above rho_RQ; an over-estimate of mu_min below it (claim eq27).
    """
    lo, hi = np.broadcast_arrays(np.asarray(rho_min, dtype=float), np.asarray(rho_max, dtype=float))
    sigmas = [
        np.stack(np.broadcast_arrays(*f(r)), axis=-1)
        for f in (_cp.q_point_singular_values, _cp.r_point_singular_values, _cp.s_point_singular_values)
        for r in (lo, hi)
    ]
    largest = np.max(np.stack([s.max(axis=-1) for s in sigmas]), axis=0)
    smallest = np.min(np.stack([s.min(axis=-1) for s in sigmas]), axis=0)
    return 1.0 / largest, 1.0 / smallest

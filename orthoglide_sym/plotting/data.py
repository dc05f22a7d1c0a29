"""The data behind the paper's figures, from the generated functions and the runtime (numpy only).

Each function returns the arrays one figure draws (`figures` draws them with matplotlib); the
tests check these numbers, not pixels. Grids are parameters: coarse under test, finer by default.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..constants import value
from ..design import SPEC_TOLERANCE
from ..extremes import Box, extreme, search
from ..generated import dexterity as _dex
from ..generated import global_indices as _gi
from ..generated import jacobian as _gj
from ..generated import kinematics as _gk
from ..indices import point_formula_indices
from ..qaxis import qaxis_limits

Array = NDArray[np.float64]
SQRT_3_2 = _gi.RHO_MAX_REGULAR  # the flat singularity P2 on the Q-axis: W_rho is regular below it
# the paper's figures, in its order, with the captions of the report
CAPTIONS = {
    "fig3": "Fig. 3: the singularity-free workspace W₀, two plane sections through the Q-axis",
    "fig5": "Fig. 5: joint limits from the manipulability along the Q-axis",
    "fig6": "Fig. 6: joint limits from the condition number along the Q-axis",
    "fig7": "Fig. 7: joint limits from the transmission factors along the Q-axis",
    "fig9a": "Fig. 9a: μ_min over the joint-limit rectangle, its regions and the symmetric designs",
    "fig9b": "Fig. 9b: μ_max over the joint-limit rectangle, its regions and the symmetric designs",
    "fig10": "Fig. 10: joint limits for one-sided bounds on the transmission factors",
    "fig11a": "Fig. 11a: symmetric bounds [μ, 1/μ] on the (ρ_min, ρ_max) plane",
    "fig11b": "Fig. 11b: joint limits against μ for symmetric bounds",
}
EDGE = 1e-3  # distance kept from the singular ends of the Q-axis and of the joint-limit rectangle
EXACT_TOLERANCE = 1e-6  # point formula vs exact search: 'off' beyond this (claim eq27)
# From here up the point formula (27) gives the exact mu_min (the tests check it on the figures' grids against the
# search); below it mu_min is searched over W_rho. The exact minimum leaves the edge through R- for Q- at
# `point_formula_switch()`, a little above the paper's rho_RQ, where the point values of R- and Q- cross.
POINT_FORMULA_EXACT_FROM = 0.3


# ---------------------------------------------------------------------------- Fig. 3


def workspace_margin(p: Array) -> Array:
    """A continuous margin of W0 at points p (..., 3) of the unit manipulator: positive inside W0, zero on its border.

    W0 is the part of the ball |p| < L on the isotropic side (mode m = -1) of the flat singularity (Section 3.1):
    the margin is the smaller of 1 - |p|^2 and minus the numerator of det J^-1 (eq. 6), whose sign is the mode,
    with the joint values of branch (+,+,+), eq. (3). Outside the cylinders C_L only the first term counts.
    """
    ball = _gk.sphere_margin(*np.moveaxis(p, -1, 0), 1.0)
    with np.errstate(invalid="ignore"):
        rho = _gk.inverse_kinematics(*np.moveaxis(p, -1, 0), 1.0, 1, 1, 1)
        numerator = _gj.parallel_singularity_numerator(*np.moveaxis(p, -1, 0), *rho)  # eq. (6)
    return np.asarray(np.fmin(ball, -numerator), dtype=float)


def in_singularity_free_workspace(p: Array) -> NDArray[np.bool_]:
    """Is each point p (..., 3) of the unit manipulator in W0 (`workspace_margin` > 0)?"""
    return np.asarray(workspace_margin(p) > 0, dtype=bool)


@dataclass(frozen=True)
class WorkspaceSlice:
    """W0 on a plane through the Q-axis spanned by the unit vectors u, v: margin[i, j] at s[j] u + t[i] v.

    `margin` is `workspace_margin` (W0 where it is positive; its zero contour is the border); `points`
    are Table 1's P1, O, P2 in the plane's coordinates (s, t).
    """

    name: str
    u: tuple[float, float, float]
    v: tuple[float, float, float]
    s: Array
    t: Array
    margin: Array
    points: dict[str, tuple[float, float]]

    @property
    def mask(self) -> NDArray[np.bool_]:
        return np.asarray(self.margin > 0, dtype=bool)


def _unit(v: tuple[float, float, float]) -> tuple[float, float, float]:
    a, b, c = np.asarray(v) / np.linalg.norm(v)
    return float(a), float(b), float(c)


def fig3_slices(n: int = 201) -> list[WorkspaceSlice]:
    """Fig. 3 as two plane sections of W0 through the Q-axis: with the z-axis (x = y), and with (1, -1, 0)."""
    s = np.linspace(-1.0, 1.0, n)
    planes = [("plane x = y", _unit((1.0, 1.0, 0.0)), (0.0, 0.0, 1.0)),
              ("plane of the Q-axis and (1, −1, 0)", _unit((1.0, 1.0, 1.0)), _unit((1.0, -1.0, 0.0)))]
    flat, parallel = _gj.QAXIS_SINGULAR_CHI  # Table 1's P2 and P1; O is the isotropic point chi = 0
    table1 = {name: float(_gj.qaxis_p_from_chi(c, 1.0)) for name, c in (("P1", parallel), ("O", 0.0), ("P2", flat))}  # p of (p, p, p)
    slices = []
    for name, u, v in planes:
        a, b = np.meshgrid(s, s)
        p = a[..., None] * np.array(u) + b[..., None] * np.array(v)
        points = {k: (float(np.dot((q,) * 3, u)), float(np.dot((q,) * 3, v))) for k, q in table1.items()}
        slices.append(WorkspaceSlice(name, u, v, s, s, workspace_margin(p), points))
    return slices


# ---------------------------------------------------------------------------- Figs. 5-7


@dataclass(frozen=True)
class QAxisCurves:
    """An index along the Q-axis against rho (Section 4), its bound(s) and the joint limits they give."""

    index: str
    rho: Array
    curves: dict[str, Array]
    bounds: tuple[float, ...]
    rho_min: float
    rho_max: float


def _qaxis_rho(n: int) -> tuple[Array, Array]:
    chi = np.linspace(-0.5 + EDGE, 1.0 - EDGE, n)
    return chi, _gj.qaxis_rho_from_chi(chi, 1.0)


def fig5_manipulability(delta: float = 0.5, n: int = 400) -> QAxisCurves:
    """Fig. 5: w(chi) of eq. (8) against rho, the bound w >= Delta and the joint limits of (10)."""
    chi, rho = _qaxis_rho(n)
    limits = qaxis_limits(manipulability=delta)
    return QAxisCurves("manipulability", rho, {"w": _dex.qaxis_manipulability(chi)}, (delta,), limits.rho_min, limits.rho_max)


def fig6_condition(delta: float = 2.0, n: int = 400) -> QAxisCurves:
    """Fig. 6: cond(J^-1) of eq. (13) against rho, the bound cond <= delta and the joint limits of (12)."""
    chi, rho = _qaxis_rho(n)
    limits = qaxis_limits(condition=delta)
    return QAxisCurves("condition", rho, {"cond": _dex.qaxis_condition_number(chi)}, (delta,), limits.rho_min, limits.rho_max)


def fig7_transmission(mu: float = 0.5, n: int = 400) -> QAxisCurves:
    """Fig. 7: the transmission factors 1/(1 + 2chi) (along the axis) and 1/(1 - chi) (across) against rho,
    the bounds [mu, 1/mu] and the joint limits of (15)-(16)."""
    chi, rho = _qaxis_rho(n)
    along, across = _dex.qaxis_transmission_factors(chi)
    limits = qaxis_limits(transmission=mu)
    return QAxisCurves("transmission", rho, {"along the Q-axis": along, "across it": across}, (mu, 1 / mu), limits.rho_min, limits.rho_max)


# ---------------------------------------------------------------------------- Fig. 9


def symmetric_lines(n: int = 200) -> dict[str, tuple[Array, Array, Array]]:
    """(mu, rho_min, rho_max) of the symmetric designs [mu, 1/mu]: over W_rho (36) and along the Q-axis only (16)."""
    mu = np.linspace(0.2, 1.0 - EDGE, n)
    chi1, chi2 = _dex.chi_range_from_transmission(mu, 1 / mu)
    return {
        "W_rho, eq. (36)": (mu, _gi.symmetric_rho_min(mu), _gi.symmetric_rho_max(mu)),
        "Q-axis only, eq. (16)": (mu, _gj.qaxis_rho_from_chi(chi2, 1.0), _gj.qaxis_rho_from_chi(chi1, 1.0)),
    }


@dataclass(frozen=True)
class Grid:
    """Values on a rectangular grid of joint limits: z[i, j] at (rho_min[j], rho_max[i])."""

    rho_min: Array
    rho_max: Array
    z: Array


@dataclass(frozen=True)
class ContourData:
    """Fig. 9: mu_min and mu_max over the joint-limit rectangle ]0, 1[ x ]1, sqrt(3/2)[.

    Every value is exact. `mu_max` (the point formula (29), exact everywhere) and `mu_min` from
    POINT_FORMULA_EXACT_FROM up (the point formula (27), exact there) are closed forms, on a fine grid;
    `mu_min` is NaN below, where `searched` holds it on a coarser grid, each point a search over W_rho
    (`extremes`), up to that column and with a column at `point_formula_switch()`. `overestimate` (on the
    coarse grid) is the point formula for mu_min minus the exact value, less EXACT_TOLERANCE: a continuous
    margin, positive where the paper's point formula misses (claim eq27). `boundaries` are the region borders
    rho_SR, rho_RQ, phi_QQ, phi_RQ as (rho_min, rho_max) curves.
    """

    rho_min: Array
    rho_max: Array
    mu_min: Array
    mu_max: Array
    searched: Grid
    overestimate: Grid
    boundaries: dict[str, tuple[Array, Array]]

    @property
    def off(self) -> NDArray[np.bool_]:
        """Where the point formula for mu_min is off the exact value (on the coarse grid)."""
        return np.asarray(self.overestimate.z > 0, dtype=bool)


def exact_mu_min(rho_min: Any, rho_max: Any) -> Array:
    """mu_min over W_rho for arrays of joint limits (broadcast): the point formula (27) from POINT_FORMULA_EXACT_FROM
    up, one batched search over the W_rho below it (claim eq27)."""
    lo, hi = np.broadcast_arrays(np.asarray(rho_min, dtype=float), np.asarray(rho_max, dtype=float))
    mu = np.array(point_formula_indices(lo, hi)[0], dtype=float)
    below = lo < POINT_FORMULA_EXACT_FROM
    found = search([(Box(float(a), float(b)), "transmission") for a, b in zip(lo[below], hi[below])])
    mu[below] = [low.value for low, _ in found]
    return mu


def _point_formula_excess(rho_min: float, rho_max: float) -> float:
    """The point formula's mu_min minus the searched one, less half the tolerance: negative where the formula is off."""
    searched = extreme(Box(rho_min, rho_max), "transmission", "min").value
    return searched - float(point_formula_indices(rho_min, rho_max)[0]) + EXACT_TOLERANCE / 2


@cache
def point_formula_switch(rho_max: float = 1.0 + EDGE, width: float = 1e-5) -> float:
    """The rho_min from which the point formula (27) gives the exact mu_min (about 0.2398; the paper's rho_RQ is 0.2240).

    Bisection to `width`: above the switch the excess is flat (the formula is exact), which stalls false position.
    """
    off, exact = float(value("rho_RQ")) / 2, POINT_FORMULA_EXACT_FROM
    while exact - off > width:
        mid = (off + exact) / 2
        off, exact = (off, mid) if _point_formula_excess(mid, rho_max) >= 0 else (mid, exact)
    return exact


def fig9_contours(fine: tuple[int, int] = (161, 101), searched: tuple[int, int] = (10, 21)) -> ContourData:
    """Fig. 9a/b: closed forms on a `fine` grid (rho_min x rho_max samples), the search on a `searched` grid
    (rho_min in ]0, POINT_FORMULA_EXACT_FROM], plus the switch column, x rho_max); searched = (0, 0): none."""
    rho_rq = float(value("rho_RQ"))
    lo, hi = np.linspace(EDGE, 1.0 - EDGE, fine[0]), np.linspace(1.0 + EDGE, SQRT_3_2 - EDGE, fine[1])
    points_min, points_max = point_formula_indices(*np.meshgrid(lo, hi))
    s_lo = np.linspace(0.005, POINT_FORMULA_EXACT_FROM, searched[0]) if searched[0] else np.empty(0)
    s_lo = np.unique(np.append(s_lo, point_formula_switch())) if searched[0] else s_lo
    s_hi = np.linspace(1.0 + EDGE, SQRT_3_2 - EDGE, searched[1])
    s_grid = np.meshgrid(s_lo, s_hi)
    s_min = exact_mu_min(*s_grid)
    overestimate = point_formula_indices(*s_grid)[0] - s_min - EXACT_TOLERANCE
    qq = _gi.qq_curve(np.linspace(EDGE, 0.25 - EDGE, 200))
    rq = _gi.rq_curve(np.linspace(-0.5 + EDGE, -EDGE, 200))
    span = np.array([1.0, SQRT_3_2])
    boundaries = {
        "rho_SR": (np.full(2, float(value("rho_SR"))), span),
        "rho_RQ": (np.full(2, rho_rq), span),
        "phi_QQ, eq. (28)": (np.asarray(qq[0]), np.asarray(qq[1])),
        "phi_RQ, eq. (30)": (np.asarray(rq[0]), np.asarray(rq[1])),
    }
    mu_min = np.where(lo >= POINT_FORMULA_EXACT_FROM, points_min, np.nan)
    return ContourData(lo, hi, mu_min, points_max, Grid(s_lo, s_hi, s_min), Grid(s_lo, s_hi, overestimate), boundaries)


# ---------------------------------------------------------------------------- Fig. 10


@dataclass(frozen=True)
class OneSidedLimits:
    """Fig. 10: joint limits for one-sided bounds over W_rho.

    For each `bound` b: with mu_min >= b ('lower') and with mu_max <= 1/b ('upper'), the rho_max of the
    Q+ vertex (the Q-axis technique, exact: claims eq27, eq29) and the smallest rho_min whose W_rho then
    meets the bound (a root of the exact index, which grows with rho_min).
    """

    bound: Array
    lower: tuple[Array, Array]
    upper: tuple[Array, Array]


ROOT_TOLERANCE = 1e-9  # on rho_min / L: the index then meets its bound to about 1e-9


def increasing_roots(f: Callable[[Array, NDArray[np.int_]], Array], a: Array, b: Array) -> Array:
    """Roots of n increasing, continuous functions, the k-th in [a[k], b[k]] with f_k(a[k]) < 0 < f_k(b[k]) (else the end
    nearer its root); f(x, k) evaluates f_k at x[i] for the indices k, all at once (one batched search over W_rho).

    The Illinois variant of false position, in lockstep: superlinear on smooth pieces, never leaving the brackets.
    """
    a, b = np.array(a, dtype=float), np.array(b, dtype=float)
    every = np.arange(a.size)
    fa, fb = f(a, every), f(b, every)
    root = np.where(fa >= 0, a, np.where(fb <= 0, b, np.nan))
    side = np.zeros(a.size, dtype=int)
    active = np.isnan(root)
    while active.any():
        k = every[active]
        c = (a[k] * fb[k] - b[k] * fa[k]) / (fb[k] - fa[k])
        c = np.clip(c, a[k] + (b[k] - a[k]) * 1e-3, b[k] - (b[k] - a[k]) * 1e-3)  # a step of the bracket at least
        fc = f(c, k)
        left = fc < 0
        fb[k] = np.where(left & (side[k] == -1), fb[k] / 2, np.where(left, fb[k], fc))
        fa[k] = np.where(~left & (side[k] == 1), fa[k] / 2, np.where(left, fc, fa[k]))
        a[k], b[k] = np.where(left, c, a[k]), np.where(left, b[k], c)
        side[k] = np.where(left, -1, 1)
        done = (fc == 0) | (b[k] - a[k] <= ROOT_TOLERANCE * np.maximum(1.0, np.abs(a[k])))
        root[k[done]] = np.where(fc[done] == 0, c[done], b[k[done]])
        active[k[done]] = False
    return root


def fig10_one_sided(bounds: Array) -> OneSidedLimits:
    """Fig. 10: (rho_min, rho_max) against the bound b, for mu_min >= b and for mu_max <= 1/b (all bounds at once)."""
    b = np.asarray(bounds, dtype=float)
    hi_low = np.array([qaxis_limits(mu_min=float(m), mu_max=1e12).rho_max for m in b])
    hi_high = np.array([qaxis_limits(mu_min=1e-12, mu_max=float(1 / m)).rho_max for m in b])

    def mu_min_excess(x: Array, k: NDArray[np.int_]) -> Array:
        return exact_mu_min(x, hi_low[k]) - b[k] * (1 - SPEC_TOLERANCE)

    def mu_max_shortfall(x: Array, k: NDArray[np.int_]) -> Array:
        return (1 + SPEC_TOLERANCE) / b[k] - np.asarray(point_formula_indices(x, hi_high[k])[1])

    return OneSidedLimits(b, (_smallest(mu_min_excess, b.size), hi_low), (_smallest(mu_max_shortfall, b.size), hi_high))


def _smallest(f: Callable[[Array, NDArray[np.int_]], Array], n: int) -> Array:
    """The roots of the n functions f (increasing in rho_min on ]0, 1[), bracketed first at POINT_FORMULA_EXACT_FROM:
    above it the indices are closed forms, below it searched."""
    split = np.full(n, POINT_FORMULA_EXACT_FROM)
    above = f(split, np.arange(n)) < 0
    return increasing_roots(f, np.where(above, split, EDGE), np.where(above, 1.0 - EDGE, split))

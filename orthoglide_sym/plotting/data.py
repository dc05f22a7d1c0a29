"""The data behind the paper's figures, from the generated functions and the runtime (numpy only).

Each function returns the arrays one figure draws (`figures` draws them with matplotlib); the
tests check these numbers, not pixels. Grids are parameters: coarse under test, finer by default.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import partial

import numpy as np
from numpy.typing import NDArray

from ..constants import value
from ..design import SPEC_TOLERANCE, bisect_monotone
from ..extremes import Box, extreme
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
    "fig3": "Fig. 3: the singularity-free workspace W0, two plane sections",
    "fig5": "Fig. 5: joint limits from the manipulability along the Q-axis",
    "fig6": "Fig. 6: joint limits from the condition number along the Q-axis",
    "fig7": "Fig. 7: joint limits from the transmission factors along the Q-axis",
    "fig9a": "Fig. 9a: mu_min over the joint-limit rectangle, regions and symmetric designs",
    "fig9b": "Fig. 9b: mu_max over the joint-limit rectangle, regions and symmetric designs",
    "fig10": "Fig. 10: joint limits for one-sided bounds",
    "fig11a": "Fig. 11a: symmetric bounds on the rho_min x rho_max plane",
    "fig11b": "Fig. 11b: joint limits against mu for symmetric bounds",
}
EDGE = 1e-3  # distance kept from the singular ends of the Q-axis and of the joint-limit rectangle
EXACT_TOLERANCE = 1e-6  # point formula vs exact search: 'off' beyond this (claim eq27)


# ---------------------------------------------------------------------------- Fig. 3


def in_singularity_free_workspace(p: Array) -> NDArray[np.bool_]:
    """Is each point p (..., 3) of the unit manipulator in W0: inside the sphere S_L and on the isotropic
    side (m = -1) of the flat singularity (Section 3.1)? The joint values are those of branch (+,+,+), eq. (3)."""
    inside = _gk.sphere_margin(*np.moveaxis(p, -1, 0), 1.0) > 0
    q = np.where(inside[..., None], p, 0.0)
    rho = _gk.inverse_kinematics(*np.moveaxis(q, -1, 0), 1.0, 1, 1, 1)
    numerator = _gj.parallel_singularity_numerator(*np.moveaxis(q, -1, 0), *rho)  # eq. (6): sign is the mode m
    return np.asarray(inside & (numerator < 0), dtype=bool)


@dataclass(frozen=True)
class WorkspaceSlice:
    """W0 on a plane through the Q-axis spanned by the unit vectors u, v: mask[i, j] at s[j] u + t[i] v.

    `points` are Table 1's P1, O, P2 in the plane's coordinates (s, t).
    """

    name: str
    u: tuple[float, float, float]
    v: tuple[float, float, float]
    s: Array
    t: Array
    mask: NDArray[np.bool_]
    points: dict[str, tuple[float, float]]


def _unit(v: tuple[float, float, float]) -> tuple[float, float, float]:
    a, b, c = np.asarray(v) / np.linalg.norm(v)
    return float(a), float(b), float(c)


def fig3_slices(n: int = 201) -> list[WorkspaceSlice]:
    """Fig. 3 as two plane sections of W0 through the Q-axis: with the z-axis (x = y), and with (1, -1, 0)."""
    s = np.linspace(-1.0, 1.0, n)
    planes = [("plane x = y (the Q-axis and z)", _unit((1.0, 1.0, 0.0)), (0.0, 0.0, 1.0)),
              ("plane of the Q-axis and (1, -1, 0)", _unit((1.0, 1.0, 1.0)), _unit((1.0, -1.0, 0.0)))]
    flat, parallel = _gj.QAXIS_SINGULAR_CHI  # Table 1's P2 and P1; O is the isotropic point chi = 0
    table1 = {name: float(_gj.qaxis_p_from_chi(c, 1.0)) for name, c in (("P1", parallel), ("O", 0.0), ("P2", flat))}  # p of (p, p, p)
    slices = []
    for name, u, v in planes:
        a, b = np.meshgrid(s, s)
        p = a[..., None] * np.array(u) + b[..., None] * np.array(v)
        points = {k: (float(np.dot((q,) * 3, u)), float(np.dot((q,) * 3, v))) for k, q in table1.items()}
        slices.append(WorkspaceSlice(name, u, v, s, s, in_singularity_free_workspace(p), points))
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
class ContourData:
    """Fig. 9: mu_min and mu_max over the joint-limit rectangle, mu[i, j] at (rho_min[j], rho_max[i]).

    `mu_min`, `mu_max` are exact: the point formulas (27), (29) where they are exact (mu_max everywhere,
    mu_min for rho_min >= rho_RQ) and the search over W_rho (`extremes`) for mu_min below rho_RQ;
    `off` marks where the paper's point formula for mu_min misses the exact value (claim eq27).
    `boundaries` are the region borders rho_SR, rho_RQ, phi_QQ, phi_RQ as (rho_min, rho_max) curves.
    """

    rho_min: Array
    rho_max: Array
    mu_min: Array
    mu_max: Array
    mu_min_points: Array
    off: NDArray[np.bool_]
    boundaries: dict[str, tuple[Array, Array]]


def exact_mu_min(rho_min: float, rho_max: float) -> float:
    """mu_min over W_rho: the point formula (27) from rho_RQ up, where it is exact, the search below it (claim eq27)."""
    if rho_min >= float(value("rho_RQ")):
        return float(point_formula_indices(rho_min, rho_max)[0])
    return extreme(Box(rho_min, rho_max), "transmission", "min").value


def fig9_contours(n_min: int = 41, n_max: int = 31) -> ContourData:
    """Fig. 9a/b on an n_max x n_min grid of (rho_min, rho_max) in ]0, 1[ x ]1, sqrt(3/2)[."""
    lo = np.linspace(0.02, 1.0 - 0.02, n_min)
    hi = np.linspace(1.0 + 0.01, SQRT_3_2 - 0.01, n_max)
    grid_lo, grid_hi = np.meshgrid(lo, hi)
    points_min, points_max = point_formula_indices(grid_lo, grid_hi)
    exact_min = np.vectorize(exact_mu_min)(grid_lo, grid_hi)
    off = np.abs(points_min - exact_min) > EXACT_TOLERANCE
    rho_rq = float(value("rho_RQ"))
    qq = _gi.qq_curve(np.linspace(EDGE, 0.25 - EDGE, 100))
    rq = _gi.rq_curve(np.linspace(-0.5 + EDGE, -EDGE, 100))
    span = np.array([1.0, SQRT_3_2])
    boundaries = {
        "rho_SR": (np.full(2, float(value("rho_SR"))), span),
        "rho_RQ": (np.full(2, rho_rq), span),
        "phi_QQ, eq. (28)": (np.asarray(qq[0]), np.asarray(qq[1])),
        "phi_RQ, eq. (30)": (np.asarray(rq[0]), np.asarray(rq[1])),
    }
    return ContourData(lo, hi, exact_min, points_max, points_min, off, boundaries)


# ---------------------------------------------------------------------------- Fig. 10


@dataclass(frozen=True)
class OneSidedLimits:
    """Fig. 10: joint limits for one-sided bounds over W_rho.

    For each `bound` b: with mu_min >= b ('lower') and with mu_max <= 1/b ('upper'), the rho_max of the
    Q+ vertex (the Q-axis technique, exact: claims eq27, eq29) and the smallest rho_min whose W_rho then
    meets the bound (bisection on the exact indices).
    """

    bound: Array
    lower: tuple[Array, Array]
    upper: tuple[Array, Array]


def _smallest(ok: Callable[[float], bool]) -> float:
    """The smallest rho_min in ]0, 1[ with ok(rho_min), ok being monotone (false below, true above)."""
    return bisect_monotone(ok, EDGE, 1.0 - EDGE)


def _meets_mu_min(r: float, hi: float, bound: float) -> bool:
    return exact_mu_min(r, hi) >= bound * (1 - SPEC_TOLERANCE)


def _meets_mu_max(r: float, hi: float, bound: float) -> bool:
    return float(point_formula_indices(r, hi)[1]) <= (1 + SPEC_TOLERANCE) / bound


def fig10_one_sided(bounds: Array) -> OneSidedLimits:
    """Fig. 10: (rho_min, rho_max) against the bound b, for mu_min >= b and for mu_max <= 1/b."""
    b = np.asarray(bounds, dtype=float)
    lower, upper = np.empty((2, b.size)), np.empty((2, b.size))
    for k, m in enumerate(b):
        hi = qaxis_limits(mu_min=float(m), mu_max=1e12).rho_max
        lower[:, k] = _smallest(partial(_meets_mu_min, hi=hi, bound=float(m))), hi
        hi = qaxis_limits(mu_min=1e-12, mu_max=float(1 / m)).rho_max
        upper[:, k] = _smallest(partial(_meets_mu_max, hi=hi, bound=float(m))), hi
    return OneSidedLimits(b, (lower[0], lower[1]), (upper[0], upper[1]))

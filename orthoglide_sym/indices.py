"""Global velocity-transmission indices over the joint-bounded workspace W_rho (Section 5.2).

W_rho is the image of the joint box [rho_min, rho_max]^3 under the direct kinematics (mode
m = -1). The paper's critical points Q, R, S (eqs. 17-26) sit on the box's symmetric
curves: the edges rho_i = rho_j = limit and the face diagonals rho_i = limit, rho_j = rho_k.
The derivations found (claim eq27) that below rho_RQ the minimum lies on those curves but
off the printed points R-, S-; so the extremes are searched numerically (`extremes`), and the
paper's point formulas are kept for comparison (`point_formula_indices`). The test suite
checks both against a brute-force search over all of W_rho. `global_indices` also takes
sequences of joint limits, all searched together.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, overload

import numpy as np
from numpy.typing import NDArray

from .errors import InputError
from .extremes import Box, Extreme, extreme, search
from .generated import critical_points as _cp
from .generated import global_indices as _gi
from .sweeps import Scalar, Sweep, broadcast, swept
from .validate import label, length, real, reals

__all__ = ["global_indices", "check_joint_limits", "point_formula_indices", "GlobalIndices", "Sweep", "RHO_MIN_FLOOR"]

Array = NDArray[np.float64]
RHO_MIN_FLOOR = 1e-6
"""Smallest rho_min / L: below it mu_min ~ sqrt(rho_min) and mu_max ~ 0.707 / rho_min (the serial
degeneracy at rho = 0) are no longer resolved to 1e-6 by the search."""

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

    def to_dict(self) -> dict[str, Any]:
        """The fields, points as lists (JSON)."""
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in self.__dict__.items()}

    def records(self) -> list[dict[str, Scalar]]:
        """One flat row: the points as columns where_min_x, ..., where_max_z (None where singular)."""
        row: dict[str, Scalar] = {}
        for k, v in self.__dict__.items():
            if k.startswith("where_"):
                row |= {f"{k}_{axis}": None if v is None else v[n] for n, axis in enumerate("xyz")}
            else:
                row[k] = v
        return [row]


def check_joint_limits(rho_min: Any, rho_max: Any, L: Any) -> tuple[float, float, float]:
    """Validated (rho_min, rho_max, L): RHO_MIN_FLOOR L <= rho_min <= L <= rho_max <= 2L (eq. 2)."""
    L = length("L", L)
    lo, hi = real("rho_min", rho_min), real("rho_max", rho_max)
    low, high = label("rho_min"), label("rho_max")
    if lo < RHO_MIN_FLOOR * L:
        raise InputError(f"{low} must be at least {RHO_MIN_FLOOR:g} x {label('L')} = {RHO_MIN_FLOOR * L:g} (eq. 2 asks > 0), got {lo:g}")
    if hi > 2 * L:
        raise InputError(f"{high} must be at most 2 x {label('L')} = {2 * L:g} (eq. 2), got {hi:g}")
    if lo >= hi:
        raise InputError(f"{low} must be smaller than {high}, got {lo} >= {hi}")
    if not lo <= L <= hi:
        raise InputError(f"{low} <= {label('L')} <= {high} must hold (W_rho contains the isotropic point), got [{lo}, {hi}] and {label('L')} = {L}")
    return lo, hi, L


@overload
def global_indices(rho_min: float, rho_max: float, L: float = 1.0) -> GlobalIndices: ...
@overload
def global_indices(rho_min: Sequence[float] | NDArray[Any], rho_max: Any, L: float = 1.0) -> Sweep[GlobalIndices]: ...
@overload
def global_indices(rho_min: float, rho_max: Sequence[float] | NDArray[Any], L: float = 1.0) -> Sweep[GlobalIndices]: ...


def global_indices(rho_min: Any, rho_max: Any, L: Any = 1.0) -> GlobalIndices | Sweep[GlobalIndices]:
    """mu_min and mu_max over W_rho for the joint limits [rho_min, rho_max] (Section 5.2).

    rho_min and rho_max may be sequences (or 1-d arrays): then one GlobalIndices per pair, in order
    (a single value repeats), as a `Sweep` (`to_records()`: one flat row each).
    """
    L = length("L", L)
    n, lists = broadcast({"rho_min": rho_min, "rho_max": rho_max})
    lows, highs = (lists.get(name, [value] * n) for name, value in (("rho_min", rho_min), ("rho_max", rho_max)))
    limits = [check_joint_limits(a, b, L) for a, b in zip(lows, highs)]
    boxes = [Box(lo / L, hi / L) for lo, hi, _ in limits]
    found = search([(box, "transmission") for box in boxes])
    results = [_indices(lo, hi, L, is_singular(box), low, high) for (lo, hi, _), box, (low, high) in zip(limits, boxes, found)]
    return Sweep(results) if swept(rho_min) or swept(rho_max) else results[0]


def _indices(lo: float, hi: float, L: float, singular: bool, low: Extreme, high: Extreme) -> GlobalIndices:
    return GlobalIndices(
        rho_min=lo,
        rho_max=hi,
        L=L,
        mu_min=low.value,
        mu_max=None if singular else high.value,
        critical_min=low.kind,
        critical_max=None if singular else high.kind,
        where_min=_joint_values(low.where, L, lo, hi),
        where_max=None if singular else _joint_values(high.where, L, lo, hi),
        singular=singular,
    )


def _joint_values(unit: tuple[float, ...], L: float, lo: float, hi: float) -> tuple[float, float, float]:
    """Unit joint values scaled by L, kept inside [lo, hi] (the product may round one ulp out)."""
    a, b, c = (min(max(v * L, lo), hi) for v in unit)
    return a, b, c


def is_singular(box: Box) -> bool:
    """Does the (possibly constrained) joint box meet the parallel singularity (assembly margin <= 0)?

    For the plain box this happens iff rho_max >= sqrt(3/2) (claim sec5.2-singular-free); the
    search also covers the box cut by a software constraint.
    """
    if box.rho_sum_max is None:
        return bool(box.hi >= _gi.RHO_MAX_REGULAR)
    return extreme(box, "assembly_margin", "min").value <= 0


def point_formula_indices(rho_min: Any, rho_max: Any) -> tuple[Array, Array]:
    """The paper's estimate: extremes over the points Q+-, R+-, S+- only (eqs. 17-26), unit joint limits.

    Exact for mu_max and for mu_min above rho_RQ; an over-estimate of mu_min below it (claim eq27).
    Arrays broadcast; RHO_MIN_FLOOR <= rho_min <= 1 <= rho_max <= sqrt(3/2) (Q+ is singular beyond).
    """
    lo, hi = _unit_limit_arrays(rho_min, rho_max)
    sigmas = [
        np.stack(np.broadcast_arrays(*f(r)), axis=-1)
        for f in (_cp.q_point_singular_values, _cp.r_point_singular_values, _cp.s_point_singular_values)
        for r in (lo, hi)
    ]
    largest = np.max(np.stack([s.max(axis=-1) for s in sigmas]), axis=0)
    smallest = np.min(np.stack([s.min(axis=-1) for s in sigmas]), axis=0)
    return 1.0 / largest, 1.0 / smallest


def _unit_limit_arrays(rho_min: Any, rho_max: Any) -> tuple[Array, Array]:
    """Broadcast arrays of unit joint limits, checked like `check_joint_limits` with rho_max <= sqrt(3/2)."""
    lo, hi = reals("rho_min", rho_min), reals("rho_max", rho_max)
    try:
        lo, hi = np.broadcast_arrays(lo, hi)
    except ValueError:
        raise InputError(f"rho_min and rho_max must have broadcastable shapes, got {lo.shape} and {hi.shape}") from None
    for name, values, ok, expected in (
        ("rho_min", lo, (lo >= RHO_MIN_FLOOR) & (lo <= 1), f"in [{RHO_MIN_FLOOR:g}, 1]"),
        ("rho_max", hi, (hi >= 1) & (hi <= _gi.RHO_MAX_REGULAR), "in [1, sqrt(3/2)]"),
    ):
        if not np.all(np.isfinite(values)):
            raise InputError(f"{name} must be finite numbers")
        if not np.all(ok):
            raise InputError(f"{name} must lie {expected}, got {values[~ok].flat[0]:g}")
    return lo, hi

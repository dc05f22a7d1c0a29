"""Section 6: sensitivity of the prototype's transmission factors to a joint encoder offset.

The model (the paper states none; this one reproduces its upper ends, claim sec6-encoder-offset):

  * the controller believes the nominal geometry (link length L and encoder zeros) and drives
    the tool through the commanded cube [p_min, p_max]^3 by the inverse kinematics (3),
    commanding the joint values rho_c = IK(p);
  * the encoders of the joints named in `joints` are offset by `offset` mm, all with its sign:
    the actual joint values are rho_a = rho_c + offset on those joints;
  * the mechanism then sits at p_a = DK(rho_a), eq. (4), in the assembly mode m = -1, and its
    transmission factors are the singular values of J at (p_a, rho_a);
  * mu_cube = [min lambda_min, max lambda_max] over the commanded cube.

The extremes are found on a grid over the cube refined by a pattern search (deterministic).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from . import chunks
from .design import StrategyDesign, design
from .errors import InputError, OutsideWorkspaceError
from .generated import checks as _checks
from .generated import kinematics as _gk
from .kinematics import SMALLEST_JOINT, Array
from .validate import label, real, show
from .workspace import factors_from_pose

__all__ = ["prototype_design", "encoder_offset", "OffsetResult"]

AXES = "xyz"
GRID = 17
"""Grid points per cube edge before the pattern search."""


def prototype_design(cube: float = 200.0, mu: float = 0.5) -> StrategyDesign:
    """Design strategy #1 of Table 3 for a `cube` mm cube with factors in [mu, 1/mu] (the prototype: 200 mm, 0.5)."""
    return design(cube, mu=mu, strategy=1).strategies[0]


@dataclass(frozen=True)
class OffsetResult:
    offset: float  # mm
    joints: str
    mu_cube: tuple[float, float]
    at_min: tuple[float, float, float]  # commanded point (mm) of the smallest factor
    at_max: tuple[float, float, float]  # commanded point (mm) of the largest factor
    design: StrategyDesign  # lengths in mm, the unit of the cube

    def model(self) -> dict[str, str]:
        d = self.design
        return {
            "joints": self.joints,
            "actual_joints": f"commanded + ({self.offset:+g} mm) on joint(s) {self.joints}",
            "controller": f"nominal geometry (L = {d.L:.1f} mm, encoder zeros); commands the cube through eq. (3)",
            "pose": "actual tool point by eq. (4), assembly mode m = -1",
            "factors": "singular values of J at the actual pose",
            "set": f"the commanded cube [{d.p_min:.1f}, {d.p_max:.1f}]^3 mm",
        }

    def to_dict(self) -> dict[str, Any]:
        """Every length (the offset, the points, the design's) in mm, as `unit` says."""
        return {
            "unit": "mm",
            "offset": self.offset,
            "model": self.model(),
            "mu_cube": list(self.mu_cube),
            "at_min": list(self.at_min),
            "at_max": list(self.at_max),
            "design": self.design.to_dict(),
        }


def _factors_at(commanded: Array, delta: Array) -> Array:
    """Factors (n, 3) at the actual poses of commanded points (L = 1) with joint offsets delta (3,)."""
    rho = np.stack(_gk.inverse_kinematics(*commanded.T, 1.0, 1, 1, 1), axis=-1) + delta
    too_large = f"the {label('offset')} is too large for the {label('design')}"
    if np.any((rho < SMALLEST_JOINT) | (rho > 2.0)):
        raise OutsideWorkspaceError(f"{too_large}: it takes joints of the cube outside their range 0 < rho <= 2L (eq. 2)")
    actual, status = chunks.run(_gk.checked_direct_kinematics, np.asarray(rho, dtype=np.float64), 1.0, -1, width=3)  # eq. (4) with the runtime's checks
    chunks.raise_for(
        status,
        {
            _checks.OUTSIDE_WORKSPACE: lambda i: f"{too_large}: it takes the joints of the cube beyond the parallel singularity",
            _checks.PARALLEL_SINGULARITY: lambda i: f"{too_large}: it takes the cube onto the parallel singularity",
        },
    )
    args = tuple(np.ascontiguousarray(a) for a in (*actual.T, *rho.T))
    return np.stack(factors_from_pose(*args), axis=-1)


def _extremum(values: Any, lo: float, hi: float) -> tuple[float, Array]:
    """Largest value of values(points) over the cube [lo, hi]^3: a grid, then a pattern search from its best node."""
    axis = np.linspace(lo, hi, GRID)
    grid = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1).reshape(-1, 3)
    scores = values(grid)
    best, best_score = grid[np.argmax(scores)], float(np.max(scores))
    stencil = np.stack(np.meshgrid(*[np.array([-1.0, 0.0, 1.0])] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    step = (hi - lo) / (GRID - 1)
    while step > 1e-12 * (hi - lo):
        trial = np.clip(best + step * stencil, lo, hi)
        scores = values(trial)
        k = int(np.argmax(scores))
        if scores[k] > best_score:
            best, best_score = trial[k], float(scores[k])
        else:
            step /= 2
    return best_score, best


def encoder_offset(offset: float, joints: str = AXES, design: StrategyDesign | None = None) -> OffsetResult:
    """mu_cube of `design` (default: the prototype) with the encoders of `joints` offset by `offset` mm."""
    offset = real("offset", offset)
    if not isinstance(joints, str) or not joints or any(j not in AXES for j in joints) or len(set(joints)) != len(joints):
        raise InputError(f"{label('joints')} must be distinct letters of 'xyz', got {show(joints)}")
    if design is not None and not isinstance(design, StrategyDesign):
        raise InputError(f"design must be a design.StrategyDesign (see prototype_design), got {type(design).__name__}")
    design = prototype_design() if design is None else design
    delta = np.array([offset / design.L if a in joints else 0.0 for a in AXES])
    p_min, p_max = design.p_min / design.L, design.p_max / design.L
    low, at_min = _extremum(lambda p: -_factors_at(p, delta)[:, 0], p_min, p_max)
    high, at_max = _extremum(lambda p: _factors_at(p, delta)[:, 2], p_min, p_max)
    def mm(p: Array) -> tuple[float, float, float]:
        return (float(p[0]) * design.L, float(p[1]) * design.L, float(p[2]) * design.L)

    return OffsetResult(offset, "".join(a for a in AXES if a in joints), (-low, high), mm(at_min), mm(at_max), design)

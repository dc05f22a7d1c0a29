"""The Jacobian of eq. (5) at a tool point (the transmission factors are in `workspace`)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from . import chunks
from .generated import checks as _checks
from .generated import jacobian as _gen
from .kinematics import Array, inverse_kinematics
from .validate import length, vectors

__all__ = ["inverse_jacobian", "jacobian"]


def messages(points: Array, what: str) -> dict[int, Callable[[int], str]]:
    """The messages of the statuses of a (p, rho) program at `points` (n, 3)."""
    return {
        _checks.SERIAL_SINGULARITY: lambda i: f"p = {np.array2string(points[i], precision=6)} is a serial singularity (a bar orthogonal to its prismatic axis)",
        _checks.PARALLEL_SINGULARITY: lambda i: f"p = {np.array2string(points[i], precision=6)} is on the parallel singularity det J^-1 = 0: {what}",
    }


def _at_poses(program: Callable[..., tuple[Any, ...]], p: Any, L: float, what: str) -> Array:
    """The 3x3 output (..., 3, 3) of a (p, rho) program at tool points p on the branch s = (+1, +1, +1), chunked."""
    p = vectors("p", p)
    L = length("L", L)
    flat = p.reshape(-1, 3)
    out = np.empty((len(flat), 9))
    for start in range(0, len(flat), chunks.CHUNK):
        chunk = flat[start : start + chunks.CHUNK]
        rho = inverse_kinematics(chunk, L)  # eq. (3); J^-1 and J depend on (p, rho) only (homogeneous of degree 0)
        values, status = chunks.run(program, np.concatenate([chunk, rho], axis=1), width=9)
        chunks.raise_for(status, messages(chunk, what))
        out[start : start + len(chunk)] = values
    return out.reshape(p.shape[:-1] + (3, 3))


def inverse_jacobian(p: Any, L: float = 1.0) -> Array:
    """J^-1 (..., 3, 3) at tool points p (..., 3) on the branch s = (+1, +1, +1), eq. (5)."""
    return _at_poses(_gen.checked_inverse_jacobian, p, L, "")


def jacobian(p: Any, L: float = 1.0) -> Array:
    """J (..., 3, 3) at tool points p; SingularPoseError on the parallel singularity |det J^-1| <= SINGULAR_TOLERANCE."""
    return _at_poses(_gen.checked_jacobian, p, L, "J does not exist there")

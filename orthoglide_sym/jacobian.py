"""The Jacobian of eq. (5) at a tool point (the transmission factors are in `workspace`)."""

from __future__ import annotations

from typing import Any

import numpy as np

from .errors import SingularPoseError
from .generated import jacobian as _gen
from .kinematics import SINGULAR_TOLERANCE, Array, inverse_kinematics
from .validate import length, vectors

__all__ = ["inverse_jacobian", "jacobian"]


def _pose(p: Any, L: float) -> tuple[Array, Array]:
    """(p / L, rho / L): J^-1 is homogeneous of degree 0 in (p, rho), so the unit pose keeps its powers finite."""
    p = vectors("p", p)
    rho = inverse_kinematics(p, L)
    return p / L, rho / L


def inverse_jacobian(p: Any, L: float = 1.0) -> Array:
    """J^-1 (..., 3, 3) at tool points p (..., 3) on the branch s = (+1, +1, +1), eq. (5)."""
    p, rho = _pose(p, length("L", L))
    return np.asarray(_gen.inverse_jacobian(*np.moveaxis(p, -1, 0), *np.moveaxis(rho, -1, 0)), dtype=float)


def jacobian(p: Any, L: float = 1.0) -> Array:
    """J (..., 3, 3) at tool points p; SingularPoseError on the parallel singularity det J^-1 = 0."""
    p, rho = _pose(p, length("L", L))
    args = (*np.moveaxis(p, -1, 0), *np.moveaxis(rho, -1, 0))
    det = _gen.inverse_jacobian_det(*args)
    if np.any(np.abs(det) <= SINGULAR_TOLERANCE):
        raise SingularPoseError("p is on the parallel singularity det J^-1 = 0: J does not exist there")
    return np.asarray(_gen.jacobian(*args), dtype=float)


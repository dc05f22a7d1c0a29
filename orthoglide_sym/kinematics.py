"""Inverse and direct kinematics, eqs. (3)-(4), with checked inputs.

Arrays of shape (..., 3) are accepted; the generated checked programs do the arithmetic and the
checks (generated/kinematics.py, the same as the C target's), `chunks.CHUNK` points at a time.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from . import chunks
from .errors import InputError
from .generated import checks as _checks
from .generated import kinematics as _gen
from .validate import label, length, show, sign, vectors

__all__ = ["inverse_kinematics", "direct_kinematics", "SINGULAR_TOLERANCE", "SMALLEST_JOINT"]

SINGULAR_TOLERANCE: float = _checks.SINGULAR_TOLERANCE
"""Relative distance below which a pose counts as singular: a radicand of eq. (3) over L^2 (the squared
cosine of a bar's angle to its axis: serial) or |det J^-1| (parallel), both linear in the distance."""

SMALLEST_JOINT: float = _checks.SMALLEST_JOINT
"""Smallest joint value, relative to L, for eq. (4)."""

Array = NDArray[np.floating[Any]]


def _first(mask: NDArray[np.bool_], values: Array) -> str:
    return np.array2string(values[mask][0] if values.ndim > 1 else values, precision=6)


def _at(values: Array, index: int) -> str:
    return np.array2string(values.reshape(-1, 3)[index], precision=6)


def inverse_kinematics(p: Any, L: float = 1.0, branch: tuple[int, int, int] = (1, 1, 1)) -> Array:
    """Joint values rho (..., 3) of the tool points p (..., 3), eq. (3).

    `branch` holds the configuration indices (s_x, s_y, s_z); (+1, +1, +1), the default,
    is the only one meeting the joint limits (2) inside the sphere |p| < L.
    Raises OutsideWorkspaceError outside the three cylinders C_L (a radicand of (3) below
    -SINGULAR_TOLERANCE L^2) and SingularPoseError within SINGULAR_TOLERANCE L^2 of their surfaces
    (a bar orthogonal to its axis: the serial singularity).
    """
    p = vectors("p", p)
    L = length("L", L)
    branch = _branch(branch)
    rho, status = chunks.run(_gen.checked_inverse_kinematics, p.reshape(-1, 3), L, *branch, width=3)
    chunks.raise_for(
        status,
        {
            _checks.OUTSIDE_WORKSPACE: lambda i: f"p = {_at(p, i)} is outside the cylinders C_L ({label('L')} = {L:g}): no inverse kinematics",
            _checks.SERIAL_SINGULARITY: lambda i: f"p = {_at(p, i)} is a serial singularity ({label('L')} = {L:g}; a bar orthogonal to its prismatic axis)",
        },
    )
    return rho.reshape(p.shape)


def _branch(branch: Any) -> tuple[int, int, int]:
    """Three signs +1/-1."""
    try:
        signs = tuple(sign("branch", s) for s in branch)
    except (TypeError, InputError):
        signs = ()
    if len(signs) != 3:
        raise InputError(f"{label('branch')} must be three signs +1/-1, got {show(branch)}")
    return signs[0], signs[1], signs[2]


def direct_kinematics(rho: Any, L: float = 1.0, mode: int = -1) -> Array:
    """Tool points p (..., 3) of the joint values rho (..., 3), eq. (4).

    `mode` is the assembly index m: -1 (the default) is the mode of the isotropic point,
    below the plane through the joint centres. Joint values lie in [SMALLEST_JOINT L, 2L].
    Raises OutsideWorkspaceError outside the region R_L and SingularPoseError where
    |det J^-1| <= SINGULAR_TOLERANCE at the solution (the parallel singularity: within that
    relative distance of the border of R_L). The region is decided on a compensated evaluation
    of the discriminant of (4), right for the given doubles however close to the border.
    """
    rho = vectors("rho", rho)
    L = length("L", L)
    mode = sign("mode", mode)
    if np.any(rho <= 0):
        raise InputError(f"rho must be positive (eq. 2), got {_first(np.any(rho <= 0, axis=-1), rho)}")
    if np.any(rho > 2 * L):
        raise InputError(f"rho must be at most 2 x {label('L')} = {2 * L:g} (eq. 2), got {_first(np.any(rho > 2 * L, axis=-1), rho)}")
    if np.any(rho < SMALLEST_JOINT * L):
        small = _first(np.any(rho < SMALLEST_JOINT * L, axis=-1), rho)
        raise InputError(f"rho must be at least {SMALLEST_JOINT:g} x {label('L')} = {SMALLEST_JOINT * L:g}, got {small}")
    p, status = chunks.run(_gen.checked_direct_kinematics, rho.reshape(-1, 3), L, mode, width=3)
    chunks.raise_for(
        status,
        {
            _checks.OUTSIDE_WORKSPACE: lambda i: f"rho = {_at(rho, i)} is outside the region R_L ({label('L')} = {L:g}): no direct kinematics",
            _checks.PARALLEL_SINGULARITY: lambda i: (
                f"rho = {_at(rho, i)} is a parallel singularity ({label('L')} = {L:g}; |det J^-1| <= {SINGULAR_TOLERANCE:g} at its solution)"
            ),
        },
    )
    return p.reshape(rho.shape)

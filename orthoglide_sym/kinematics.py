"""Inverse and direct kinematics, eqs. (3)-(4), with checked inputs.

Arrays of shape (..., 3) are accepted; the generated functions do the arithmetic.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from .errors import InputError, OutsideWorkspaceError, SingularPoseError
from .generated import kinematics as _gen
from .validate import label, length, show, sign, vectors

__all__ = ["inverse_kinematics", "direct_kinematics", "SINGULAR_TOLERANCE", "SMALLEST_JOINT"]

SINGULAR_TOLERANCE = 1e-12
"""Relative size below which a radicand or discriminant counts as zero (a singular pose)."""

SMALLEST_JOINT = 1e-50
"""Smallest joint value, relative to L, for eq. (4): its fourth powers underflow below."""

Array = NDArray[np.floating[Any]]


def _first(mask: NDArray[np.bool_], values: Array) -> str:
    return np.array2string(values[mask][0] if values.ndim > 1 else values, precision=6)


def inverse_kinematics(p: Any, L: float = 1.0, branch: tuple[int, int, int] = (1, 1, 1)) -> Array:
    """Joint values rho (..., 3) of the tool points p (..., 3), eq. (3).

    `branch` holds the configuration indices (s_x, s_y, s_z); (+1, +1, +1), the default,
    is the only one meeting the joint limits (2) inside the sphere |p| < L.
    Raises OutsideWorkspaceError outside the three cylinders C_L and SingularPoseError on
    their surfaces (a bar orthogonal to its axis: the serial singularity).
    """
    p = vectors("p", p)
    L = length("L", L)
    branch = _branch(branch)
    far = np.abs(p) > L * (1 + SINGULAR_TOLERANCE)  # outside every cylinder; also keeps p / L finite below
    outside = np.any(far, axis=-1)
    if not np.any(outside):
        unit = p / L  # eq. (3) is homogeneous: solved at L = 1 and scaled, so no power of L can underflow or overflow
        radicand = np.stack(np.broadcast_arrays(*_gen.inverse_kinematics_radicands(*np.moveaxis(unit, -1, 0), 1.0)), axis=-1)
        outside = np.any(radicand < -SINGULAR_TOLERANCE, axis=-1)
    if np.any(outside):
        raise OutsideWorkspaceError(f"p = {_first(outside, p)} is outside the cylinders C_L ({label('L')} = {L:g}): no inverse kinematics")
    singular = np.any(radicand <= SINGULAR_TOLERANCE, axis=-1)
    if np.any(singular):
        raise SingularPoseError(f"p = {_first(singular, p)} is a serial singularity (a bar orthogonal to its prismatic axis)")
    rho = _gen.inverse_kinematics(unit[..., 0], unit[..., 1], unit[..., 2], 1.0, *branch)
    return L * np.stack(np.broadcast_arrays(*rho), axis=-1)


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
    Raises OutsideWorkspaceError outside the region R_L and SingularPoseError on its border
    (the parallel singularity).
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
    unit = rho / L  # eq. (4) is homogeneous: solved at L = 1 and scaled, so no power of L can overflow
    margin = _gen.direct_kinematics_margin(unit[..., 0], unit[..., 1], unit[..., 2], 1.0)
    if np.any(margin < -SINGULAR_TOLERANCE):
        raise OutsideWorkspaceError(
            f"rho = {_first(margin < -SINGULAR_TOLERANCE, rho)} is outside the region R_L ({label('L')} = {L:g}): no direct kinematics"
        )
    if np.any(margin <= SINGULAR_TOLERANCE):
        raise SingularPoseError(f"rho = {_first(margin <= SINGULAR_TOLERANCE, rho)} is a parallel singularity (B^2 = 4AC)")
    p = _gen.direct_kinematics(unit[..., 0], unit[..., 1], unit[..., 2], 1.0, mode)
    return L * np.stack(np.broadcast_arrays(*p), axis=-1)

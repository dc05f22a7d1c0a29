"""Inverse and direct kinematics, eqs. (3)-(4), with checked inputs.

Arrays of shape (..., 3) are accepted; the generated functions do the arithmetic.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from .errors import InputError, OutsideWorkspaceError, SingularPoseError
from .generated import kinematics as _gen
from .validate import positive, vectors

SINGULAR_TOLERANCE = 1e-12
"""Relative size below which a radicand or discriminant counts as zero (a singular pose)."""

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
    L = positive("L", L)
    if len(branch) != 3 or any(s not in (1, -1) for s in branch):
        raise InputError(f"branch must be three signs +1/-1, got {branch!r}")
    far = np.abs(p) > L  # outside every cylinder; also keeps the squares below from overflowing
    if np.any(far):
        raise OutsideWorkspaceError(f"p = {_first(np.any(far, axis=-1), p)} is outside the cylinders C_L of L = {L:g}: no inverse kinematics")
    radicand = L**2 - (np.sum(p**2, axis=-1, keepdims=True) - p**2)
    if np.any(radicand < -SINGULAR_TOLERANCE * L**2):
        raise OutsideWorkspaceError(
            f"p = {_first(np.any(radicand < 0, axis=-1), p)} is outside the cylinders C_L of L = {L:g}: no inverse kinematics"
        )
    if np.any(radicand <= SINGULAR_TOLERANCE * L**2):
        raise SingularPoseError(
            f"p = {_first(np.any(radicand <= SINGULAR_TOLERANCE * L**2, axis=-1), p)} is a serial singularity "
            "(a bar orthogonal to its prismatic axis)"
        )
    rho = _gen.inverse_kinematics(p[..., 0], p[..., 1], p[..., 2], L, *branch)
    return np.stack(np.broadcast_arrays(*rho), axis=-1)


def direct_kinematics(rho: Any, L: float = 1.0, mode: int = -1) -> Array:
    """Tool points p (..., 3) of the joint values rho (..., 3), eq. (4).

    `mode` is the assembly index m: -1 (the default) is the mode of the isotropic point,
    below the plane through the joint centres. Raises OutsideWorkspaceError outside the
    region R_L and SingularPoseError on its border (the parallel singularity).
    """
    rho = vectors("rho", rho)
    L = positive("L", L)
    if mode not in (1, -1):
        raise InputError(f"mode must be +1 or -1, got {mode!r}")
    if np.any(rho <= 0):
        raise InputError(f"rho must be positive (eq. 2), got {_first(np.any(rho <= 0, axis=-1), rho)}")
    if np.any(rho > 2 * L):
        raise InputError(f"rho must be at most 2L = {2 * L:g} (eq. 2), got {_first(np.any(rho > 2 * L, axis=-1), rho)}")
    margin = _gen.direct_kinematics_margin(rho[..., 0], rho[..., 1], rho[..., 2], L)
    if np.any(margin < -SINGULAR_TOLERANCE):
        raise OutsideWorkspaceError(
            f"rho = {_first(margin < 0, rho)} is outside the region R_L of L = {L:g}: no direct kinematics"
        )
    if np.any(margin <= SINGULAR_TOLERANCE):
        raise SingularPoseError(f"rho = {_first(margin <= SINGULAR_TOLERANCE, rho)} is a parallel singularity (B^2 = 4AC)")
    p = _gen.direct_kinematics(rho[..., 0], rho[..., 1], rho[..., 2], L, mode)
    return np.stack(np.broadcast_arrays(*p), axis=-1)

"""Transmission factors at many points, and the volumes of the workspaces of Fig. 3 and Table 2.

`transmission_factors` evaluates the closed-form kernels of generated/transmission.py in chunks
of `CHUNK` points, so that temporaries stay in cache and memory stays bounded whatever the
number of points. `volume` integrates over the unit sphere S_L (L = 1; the fractions do not
depend on L) along rays from the isotropic point p0 = 0.

The singularity-free workspace W0 (Section 3.1, Fig. 3) is the part of the sphere |p| < L on
the branch s = (+1, +1, +1) in the assembly mode m = -1 of p0 (px/rx + py/ry + pz/rz < 1):
inside the sphere that branch meets the joint limits (2) everywhere (claim eq3-branch) and the
serial singularity only touches the sphere's surface, so W0 is bounded by the sphere and the
"flat" parallel singularity det J^-1 = 0 in the first octant. A dextrous region adds bounds
mu_min <= lambda and/or lambda <= mu_max on the three transmission factors (Table 2). Two
readings of a region's volume:

  rays  the points p reached from p0 along the segment [p0, p] without leaving the region,
        i.e. along each direction up to the first failure (the paper's "spanning of all
        possible directions from the isotropic point and dichotomic search for the line
        segments satisfying the kinematic constraints", Section 4.3);
  set   every point of the region, wherever it is on the ray.

Both are deterministic quadratures: Gauss-Legendre in cos(polar angle) times the midpoint
rule in azimuth over the directions; along each ray a scan of `SCAN` nodes (the last one at
the sphere) brackets every change of membership, refined by bisection to 2^-32 of a scan
cell, so that the radial integral of r^2 is exact up to changes closer than a scan cell. The
error bar is |V(n) - V(n/2)| + |V(SCAN) - V(SCAN/2)|: the differences to a run with half the
directions per axis and to one with half the scan nodes.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from . import kinematics
from .errors import InputError, SingularPoseError
from .generated import jacobian as _gj
from .generated import kinematics as _gk
from .generated import transmission as _gt
from .kinematics import SINGULAR_TOLERANCE, Array
from .validate import in_interval, positive, vectors

CHUNK = 1 << 14
"""Points per kernel call: small enough for the temporaries to stay in cache."""

SCAN = 64
"""Scan nodes per ray."""

BISECTIONS = 32
"""Bisection steps per change of membership: 2^-32 of a scan cell."""

DEFAULT_SAMPLES = 8192
"""Directions of the default quadrature (2 n^2 with n = 64 Gauss-Legendre nodes)."""

METHODS = ("rays", "set")

Progress = Callable[[int, int], None]
"""progress(done, total), called as the work advances."""


REPAIR_RATIO = 1e3
"""Where sigma1 > REPAIR_RATIO sigma2, sigma2 comes from the adjugate (see generated/transmission.py)."""


def _factors_chunk(px: Array, py: Array, pz: Array, rx: Array, ry: Array, rz: Array) -> tuple[Array, Array, Array]:
    """(lambda_min, lambda_mid, lambda_max) by the generated kernels, for one chunk, unchecked.

    sigma2 from the gap of the trigonometric solution has a relative rounding error of about
    eps sigma1/sigma2; where sigma1 > REPAIR_RATIO sigma2 (next to the serial singularity, or
    to P1 where all bars are parallel) it is recomputed as the largest root of adj M over sigma1.
    """
    ux, uy, uz = _gt.row_scales(px, py, pz, rx, ry, rz)
    c3 = _gj.inverse_jacobian_det(px, py, pz, rx, ry, rz) ** 2
    c1, *deviator = _gt.gram_split(px, py, pz, ux, uy, uz)
    sigma1, sigma2 = _gt.largest_roots(c1, *_gt.deviator_invariants(*deviator), c3)
    repair = np.flatnonzero(sigma1 > REPAIR_RATIO * sigma2)
    if repair.size:
        sub = (px[repair], py[repair], pz[repair], ux[repair], uy[repair], uz[repair])
        c2, *adj_deviator = _gt.adjugate_split(*sub)
        product, _ = _gt.largest_roots(c2, *_gt.deviator_invariants(*adj_deviator), c3[repair] ** 2)
        sigma2[repair] = product / sigma1[repair]
    return _gt.transmission_factors_from_roots(sigma1, sigma2, c3)


def transmission_factors(p: Any, L: float = 1.0) -> Array:
    """Velocity transmission factors (..., 3), ascending, at tool points p (..., 3): the singular values of J.

    Same values as `jacobian.transmission_factors` (numpy.linalg.svd of J^-1) to about 1e-10
    relative or better, computed in closed form by generated/transmission.py, `CHUNK` points
    at a time (memory beyond the result is bounded). Branch s = (+1, +1, +1); raises
    OutsideWorkspaceError / SingularPoseError like `kinematics.inverse_kinematics`, and
    SingularPoseError on the parallel singularity det J^-1 = 0.
    """
    p = vectors("p", p)
    L = positive("L", L)
    flat = p.reshape(-1, 3)
    out = np.empty_like(flat)
    for start in range(0, len(flat), CHUNK):
        chunk = flat[start : start + CHUNK]
        rho = kinematics.inverse_kinematics(chunk, L)
        args = tuple(np.ascontiguousarray(a) for a in (*chunk.T, *rho.T))
        if np.any(np.abs(_gj.inverse_jacobian_det(*args)) <= SINGULAR_TOLERANCE):
            raise SingularPoseError("p is on the parallel singularity det J^-1 = 0: a transmission factor is infinite")
        out[start : start + len(chunk)] = np.stack(_factors_chunk(*args), axis=-1)
    return out.reshape(p.shape)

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
from functools import cache
from typing import Any

import numpy as np
from numpy.typing import NDArray

from . import chunks, jacobian, kinematics
from .chunks import CHUNK
from .generated import jacobian as _gj
from .generated import kinematics as _gk
from .generated import transmission as _gt
from .kinematics import Array
from .validate import callback, in_interval, integer, length, one_of, vectors

__all__ = ["transmission_factors", "volume", "Volume", "METHODS", "DEFAULT_SAMPLES", "MIN_SAMPLES", "MAX_SAMPLES"]

Mask = NDArray[np.bool_]

SCAN = 64
"""Scan nodes per ray."""

BISECTIONS = 32
"""Bisection steps per change of membership: 2^-32 of a scan cell."""

DEFAULT_SAMPLES = 8192
"""Directions of the default quadrature (2 n^2 with n = 64 Gauss-Legendre nodes)."""

MIN_SAMPLES, MAX_SAMPLES = 32, 2 * 1024**2
"""Accepted numbers of directions (n = 4 to 1024 Gauss-Legendre nodes; the nodes cost O(n^2) memory)."""

METHODS = ("rays", "set")

Progress = Callable[[int, int], None]
"""progress(done, total), called as the work advances."""


def factors_from_pose(px: Array, py: Array, pz: Array, rx: Array, ry: Array, rz: Array) -> tuple[Array, Array, Array]:
    """(lambda_min, lambda_mid, lambda_max), ascending, by the generated kernel for one chunk of poses, unchecked
    (infinite on the parallel singularity)."""
    low, mid, high = _gt.transmission_factors_kernel(px, py, pz, rx, ry, rz)
    return np.asarray(low, dtype=float), np.asarray(mid, dtype=float), np.asarray(high, dtype=float)


def transmission_factors(p: Any, L: float = 1.0) -> Array:
    """Velocity transmission factors (..., 3), ascending, at tool points p (..., 3): the singular values of J.

    Within a few units in the last place of the exact singular values of the J^-1 of the given doubles
    (tests; numpy.linalg.svd loses up to eps times the condition number), computed in closed form by
    generated/transmission.py, `CHUNK` points at a time (memory beyond the result is bounded). Branch
    s = (+1, +1, +1); raises OutsideWorkspaceError / SingularPoseError like `kinematics.inverse_kinematics`,
    and SingularPoseError where |det J^-1| <= SINGULAR_TOLERANCE (the parallel singularity).
    """
    p = vectors("p", p)
    L = length("L", L)
    flat = p.reshape(-1, 3)
    out = np.empty_like(flat)
    for start in range(0, len(flat), CHUNK):
        chunk = flat[start : start + CHUNK]
        rho = kinematics.inverse_kinematics(chunk, L)  # eq. (3); the factors depend on (p, rho) only
        factors, status = chunks.run(_gt.checked_transmission_factors, np.concatenate([chunk, rho], axis=1), width=3)
        chunks.raise_for(status, jacobian.messages(chunk, "a transmission factor is infinite"))
        out[start : start + len(chunk)] = factors
    return np.asarray(out.reshape(p.shape), dtype=float)


def factors_at(points: Array, rho: Array | None = None) -> Array:
    """Transmission factors (n, 3), ascending, at tool points (n, 3), chunked and unchecked.

    rho (n, 3) defaults to eq. (3) on the branch s = (+1, +1, +1) with L = 1 (points of the
    open unit sphere); given, any L will do (the factors depend on p/L and rho/L only).
    Infinite on the parallel singularity, without warnings.
    """
    out = np.empty_like(points)
    with np.errstate(divide="ignore", invalid="ignore"):
        for start in range(0, len(points), CHUNK):
            chunk = points[start : start + CHUNK]
            joints = _gk.inverse_kinematics(*chunk.T, 1.0, 1, 1, 1) if rho is None else rho[start : start + CHUNK].T
            args = tuple(np.ascontiguousarray(a) for a in (*chunk.T, *joints))
            out[start : start + len(chunk)] = np.stack(factors_from_pose(*args), axis=-1)
    return out


def _in_w0(points: Array) -> Mask:
    """Membership of W0 for points of the open unit sphere: assembly mode m = -1 (eq4-index-m)."""
    rho = _gk.inverse_kinematics(points[:, 0], points[:, 1], points[:, 2], 1.0, 1, 1, 1)
    return np.asarray(_gj.parallel_singularity_numerator(*points.T, *rho) < 0, dtype=bool)


@dataclass(frozen=True)
class Region:
    """W0, or the dextrous part of W0 where mu_min <= lambda_min and lambda_max <= mu_max (either bound optional)."""

    mu_min: float | None = None
    mu_max: float | None = None

    @property
    def bounded(self) -> bool:
        return self.mu_min is not None or self.mu_max is not None

    def bounds_hold(self, points: Array) -> Mask:
        """Whether the factor bounds hold at the points (all true without bounds)."""
        hold = np.ones(len(points), bool)
        if self.bounded:
            factors = factors_at(points)
            if self.mu_min is not None:
                hold &= factors[:, 0] >= self.mu_min
            if self.mu_max is not None:
                hold &= factors[:, 2] <= self.mu_max
        return hold

    def contains(self, points: Array) -> Mask:
        return _in_w0(points) & self.bounds_hold(points)


@cache
def _gauss_legendre(n: int) -> tuple[Array, Array]:
    return np.polynomial.legendre.leggauss(n)


def _directions(n: int, start: int, stop: int) -> tuple[Array, Array]:
    """Directions start..stop-1 of the n x 2n grid (n Gauss-Legendre nodes in cos(polar angle) x 2n
    azimuths, row-major) and their weights; all 2 n^2 weights sum to 1. Built per block: memory
    does not grow with the number of directions."""
    z, wz = _gauss_legendre(n)
    row, column = np.divmod(np.arange(start, stop), 2 * n)
    azimuth = (column + 0.5) * np.pi / n
    sine = np.sqrt(1 - z[row] ** 2)
    u = np.stack([sine * np.cos(azimuth), sine * np.sin(azimuth), z[row]], axis=-1)
    return u, wz[row] / (4 * n)


def _scan_radii(scan: int) -> Array:
    """0 (the isotropic point, inside every region), scan - 1 inner nodes, and the sphere (just inside)."""
    return np.concatenate([[0.0], np.arange(1, scan) / scan, [1 - 2.0**-40]])


def _ray_volumes(u: Array, inside: Array, radii: Array, region: Region) -> tuple[Array, Array]:
    """Per-ray (rays, set) volumes as fractions of the sphere's: r*^3, and the integral of d(r^3) over membership.

    `inside` (rays, nodes) is the scanned membership; each change between two nodes is bisected.
    """
    ray, cell = np.nonzero(inside[:, :-1] != inside[:, 1:])  # row-major: sorted by ray, then radius
    lo, hi = radii[cell], radii[cell + 1]
    leaving = inside[ray, cell]
    for _ in range(BISECTIONS):
        mid = (lo + hi) / 2
        same = region.contains(u[ray] * mid[:, None]) == leaving
        lo, hi = np.where(same, mid, lo), np.where(same, hi, mid)
    cube = ((lo + hi) / 2) ** 3
    first = np.ones(len(u))
    rays_hit, index = np.unique(ray, return_index=True)
    first[rays_hit] = cube[index]
    whole = inside[:, -1] + np.bincount(ray, weights=np.where(leaving, cube, -cube), minlength=len(u))
    return first, whole


def _block(scan: int) -> int:
    """Directions per block: about 4 CHUNK scan points."""
    return max(1, 4 * CHUNK // (scan + 1))


def _integrate(region: Region, n: int, scan: int, tick: Callable[[], None]) -> dict[str, tuple[float, float]]:
    """{method: (V0, V_region)} as fractions of the sphere's volume, with n x 2n directions and `scan` nodes."""
    radii = _scan_radii(scan)
    block = _block(scan)
    totals = np.zeros((2, 2))  # [W0, region] x [rays, set]
    for start in range(0, 2 * n * n, block):
        ub, wb = _directions(n, start, min(start + block, 2 * n * n))
        points = (ub[:, None, :] * radii[None, 1:, None]).reshape(-1, 3)
        w0 = _in_w0(points)
        scans = [(Region(), w0)] + ([(region, w0 & region.bounds_hold(points))] if region.bounded else [])
        for row, (member, scanned) in enumerate(scans):
            inside = np.concatenate([np.ones((len(ub), 1), bool), scanned.reshape(len(ub), -1)], axis=1)
            totals[row] += [wb @ v for v in _ray_volumes(ub, inside, radii, member)]
        tick()
    if not region.bounded:
        totals[1] = totals[0]
    return {method: (totals[0, k], totals[1, k]) for k, method in enumerate(METHODS)}


@dataclass(frozen=True)
class Volume:
    """A volume fraction with its error bar (half-width), of the sphere |p| < L or of V0."""

    fraction: float
    error: float
    of: str  # "sphere" or "V0"
    method: str  # "rays" or "set"
    samples: int  # directions of the main quadrature
    mu_min: float | None = None
    mu_max: float | None = None

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


def volume(
    mu_min: float | None = None,
    mu_max: float | None = None,
    method: str = "rays",
    samples: int = DEFAULT_SAMPLES,
    progress: Progress | None = None,
) -> Volume:
    """V0 as a fraction of the sphere's volume (no bounds), or the dextrous part of W0 as a fraction of V0.

    `mu_min` in (0, 1) bounds lambda_min from below and `mu_max` > 1 bounds lambda_max from above
    (the isotropic point, all factors 1, is inside every such region). `method` is "rays" (the
    star-shaped part reached from p0 along rays, as the paper computed Table 2) or "set".
    `samples` is about the number of ray directions (2 n^2, n Gauss-Legendre nodes).
    """
    region = Region(
        None if mu_min is None else in_interval("mu_min", mu_min, 0.0, 1.0),
        None if mu_max is None else in_interval("mu_max", mu_max, 1.0, math.inf),
    )
    one_of("method", method, METHODS)
    samples = integer("samples", samples, MIN_SAMPLES, MAX_SAMPLES)
    progress = callback("progress", progress)
    n = max(4, round(math.sqrt(samples / 2)))
    runs = ((n, SCAN), (n // 2, SCAN), (n, SCAN // 2))
    blocks = [math.ceil(2 * k * k / _block(scan)) for k, scan in runs]
    done = 0

    def tick() -> None:
        nonlocal done
        done += 1
        if progress is not None:
            progress(done, sum(blocks))

    (v0, vr), *coarse = [_integrate(region, k, scan, tick)[method] for k, scan in runs]
    e0 = sum(abs(v0 - c[0]) for c in coarse)
    er = sum(abs(vr - c[1]) for c in coarse)
    if not region.bounded:
        return Volume(float(v0), float(e0), "sphere", method, 2 * n * n)
    fraction = vr / v0
    return Volume(float(fraction), float(er / v0 + fraction * e0 / v0), "V0", method, 2 * n * n, region.mu_min, region.mu_max)

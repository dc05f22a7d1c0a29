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

The directions are REPLICATES copies of one product rule (Gauss-Legendre in cos(polar angle)
times the midpoint rule in azimuth), each turned by an independent uniformly random rotation
(seeded: the result is a function of `seed`). A rotated rule is an unbiased estimate of the
integral over the sphere whatever the integrand, which here is discontinuous where a region's
boundary turns tangent to a ray; so the replicates are independent unbiased estimates, and their
spread measures the quadrature error where a comparison of grids does not. Along each ray a scan
of `SCAN` nodes (the last one at the sphere) brackets every change of membership, refined by
bisection to 2^-32 of a scan cell: the radial integral of r^2 is exact up to changes closer than
a scan cell. The error bar is STUDENT_T standard errors of the mean of the replicates (a 95%
confidence half-width; a ratio of means for a fraction of V0), plus the difference to the same
replicates scanned with SCAN/2 nodes, which bounds what the scan misses if halving the scan cell
at least halves it. tests/test_workspace.py checks the coverage against references computed
independently (tests/volume_reference.py).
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

__all__ = ["transmission_factors", "volume", "Volume", "METHODS", "DEFAULT_SAMPLES", "MIN_SAMPLES", "MAX_SAMPLES", "MAX_SEED"]

Mask = NDArray[np.bool_]

SCAN = 64
"""Scan nodes per ray."""

BISECTIONS = 32
"""Bisection steps per change of membership: 2^-32 of a scan cell."""

REPLICATES = 8
"""Independently rotated copies of the direction grid."""

STUDENT_T = 2.3646
"""Two-sided 95% quantile of Student's t with REPLICATES - 1 = 7 degrees of freedom."""

DEFAULT_SAMPLES = 16384
"""Directions of the default quadrature: REPLICATES x 2 n^2 with n = 32 Gauss-Legendre nodes."""

MIN_SAMPLES, MAX_SAMPLES = 32, 2 * 1024**2
"""Accepted numbers of directions (n = 1 to 362 Gauss-Legendre nodes; the nodes cost O(n^2) memory)."""

MAX_SEED = 2**64 - 1

METHODS = ("rays", "set")

Progress = Callable[[int, int], None]
"""progress(done, total), called as the work advances."""


def factors_from_pose(
    px: Array, py: Array, pz: Array, rx: Array, ry: Array, rz: Array, work: Array | None = None
) -> tuple[Array, Array, Array]:
    """(lambda_min, lambda_mid, lambda_max), ascending, by the generated kernel for one chunk of poses, unchecked
    (infinite on the parallel singularity); `work`, scratch rows reused from chunk to chunk (the results are rows of it)."""
    low, mid, high = _gt.transmission_factors_kernel(px, py, pz, rx, ry, rz, work=work)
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
    work = np.empty((_gt.TRANSMISSION_FACTORS_KERNEL_ROWS, min(len(points), CHUNK)))
    with np.errstate(divide="ignore", invalid="ignore"):
        for start in range(0, len(points), CHUNK):
            chunk = points[start : start + CHUNK]
            px, py, pz = np.ascontiguousarray(chunk.T)  # one copy of the columns
            rx, ry, rz = np.ascontiguousarray(rho[start : start + CHUNK].T) if rho is not None else _gk.inverse_kinematics(px, py, pz, 1.0, 1, 1, 1)
            factors = factors_from_pose(px, py, pz, rx, ry, rz, work=work[:, : len(chunk)])
            np.stack(factors, axis=-1, out=out[start : start + len(chunk)])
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


def _directions(n: int, index: Array) -> tuple[Array, Array]:
    """Directions `index` of the n x 2n grid (n Gauss-Legendre nodes in cos(polar angle) x 2n
    azimuths, row-major) and their weights; all 2 n^2 weights sum to 1. Built per block: memory
    does not grow with the number of directions."""
    z, wz = _gauss_legendre(n)
    row, column = np.divmod(index, 2 * n)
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


def _rotations(seed: int, count: int) -> Array:
    """`count` independent uniformly random rotations (count, 3, 3): unit quaternions from normal deviates."""
    q = np.random.default_rng(seed).standard_normal((4, count))
    a, b, c, d = q / np.linalg.norm(q, axis=0)
    return np.array([
        [a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)],
        [2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)],
        [2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d],
    ]).transpose(2, 0, 1)


def _integrate(region: Region, n: int, scan: int, rotations: Array, tick: Callable[[], None]) -> Array:
    """(replicates, 2, 2): [V0, V_region] x [rays, set] as fractions of the sphere's volume, for each copy of
    the n x 2n directions turned by one of `rotations`, with `scan` nodes along each ray."""
    radii = _scan_radii(scan)
    block = _block(scan)
    per_copy = 2 * n * n
    totals = np.zeros((len(rotations), 2, 2))
    for start in range(0, len(rotations) * per_copy, block):
        replicate, index = np.divmod(np.arange(start, min(start + block, len(rotations) * per_copy)), per_copy)
        ub, wb = _directions(n, index)
        ub = np.einsum("nij,nj->ni", rotations[replicate], ub)
        points = (ub[:, None, :] * radii[None, 1:, None]).reshape(-1, 3)
        w0 = _in_w0(points)
        scans = [(Region(), w0)] + ([(region, w0 & region.bounds_hold(points))] if region.bounded else [])
        for row, (member, scanned) in enumerate(scans):
            inside = np.concatenate([np.ones((len(ub), 1), bool), scanned.reshape(len(ub), -1)], axis=1)
            for k, v in enumerate(_ray_volumes(ub, inside, radii, member)):
                totals[:, row, k] += np.bincount(replicate, weights=wb * v, minlength=len(rotations))
        tick()
    if not region.bounded:
        totals[:, 1] = totals[:, 0]
    return totals


def _mean(replicates: Array, bounded: bool) -> tuple[float, float]:
    """(estimate, standard error) from the replicates' rows (V0, V_region): the mean of V0 without bounds,
    else the ratio of the means V_region / V0 with the ratio estimator's standard error."""
    v0, vr = replicates.T
    if not bounded:
        return float(v0.mean()), float(v0.std(ddof=1) / math.sqrt(len(v0)))
    fraction = vr.mean() / v0.mean()
    return float(fraction), float((vr - fraction * v0).std(ddof=1) / (math.sqrt(len(v0)) * v0.mean()))


@dataclass(frozen=True)
class Volume:
    """A volume fraction with its error bar (half-width), of the sphere |p| < L or of V0."""

    fraction: float
    error: float
    of: str  # "sphere" or "V0"
    method: str  # "rays" or "set"
    samples: int  # directions of the quadrature (all replicates)
    seed: int  # of the replicates' rotations
    mu_min: float | None = None
    mu_max: float | None = None

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def volume(
    mu_min: float | None = None,
    mu_max: float | None = None,
    method: str = "rays",
    samples: int = DEFAULT_SAMPLES,
    progress: Progress | None = None,
    seed: int = 0,
) -> Volume:
    """V0 as a fraction of the sphere's volume (no bounds), or the dextrous part of W0 as a fraction of V0.

    `mu_min` in (0, 1) bounds lambda_min from below and `mu_max` > 1 bounds lambda_max from above
    (the isotropic point, all factors 1, is inside every such region). `method` is "rays" (the
    star-shaped part reached from p0 along rays, as the paper computed Table 2) or "set".
    `samples` is about the number of ray directions (REPLICATES x 2 n^2, n Gauss-Legendre nodes);
    `seed` (0 to MAX_SEED) draws the replicates' rotations. The error bar is a 95% half-width (module
    docstring).
    """
    region = Region(
        None if mu_min is None else in_interval("mu_min", mu_min, 0.0, 1.0),
        None if mu_max is None else in_interval("mu_max", mu_max, 1.0, math.inf),
    )
    one_of("method", method, METHODS)
    samples = integer("samples", samples, MIN_SAMPLES, MAX_SAMPLES)
    progress = callback("progress", progress)
    seed = integer("seed", seed, 0, MAX_SEED)
    n = max(1, round(math.sqrt(samples / (2 * REPLICATES))))
    rotations = _rotations(seed, REPLICATES)
    scans = (SCAN, SCAN // 2)
    total = sum(math.ceil(REPLICATES * 2 * n * n / _block(scan)) for scan in scans)
    done = 0

    def tick() -> None:
        nonlocal done
        done += 1
        if progress is not None:
            progress(done, total)

    fine, coarse = (_integrate(region, n, scan, rotations, tick)[:, :, METHODS.index(method)] for scan in scans)
    fraction, standard_error = _mean(fine, region.bounded)
    error = STUDENT_T * standard_error + abs(fraction - _mean(coarse, region.bounded)[0])
    of = "V0" if region.bounded else "sphere"
    return Volume(fraction, error, of, method, REPLICATES * 2 * n * n, seed, region.mu_min, region.mu_max)

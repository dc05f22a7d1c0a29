"""Brute-force oracle: global extremes of the Orthoglide's performance indices over its workspaces.

Independent of the paper's critical-point formulas (17)-(39): only the kinematics is used, through the
generated functions (eqs. 3-6) and `numpy.linalg.svd` as the singular-value reference.

Sets (Sections 2, 3 and 5 of the paper; L = 1 unless given):

- W_rho(rho_min, rho_max): the image of the joint box [rho_min, rho_max]^3 (optionally cut by the
  software constraint rho_x + rho_y + rho_z <= rho_sum_max) through the direct kinematics with assembly
  mode m = -1 (eq. 4).
- W_p(p_min, p_max): the Cartesian cube [p_min, p_max]^3, joint values from the inverse kinematics
  branch (+1, +1, +1) (eq. 3).

Bounds may be scalars or per-axis 3-vectors. Indices at a pose, from the singular values
s1 >= s2 >= s3 of J^-1 (eq. 5):

- "transmission": the velocity transmission factors, the singular values 1/s of J; `low` is the
  minimum over the set of the smallest factor (1/s1), `high` the maximum of the largest (1/s3);
- "manipulability": w = |det J^-1| = s1 s2 s3; `low` and `high` are its minimum and maximum;
- "condition": s1/s3; `high` is its maximum (`low`, its minimum, sits on a kink of s1/s3 at
  isotropic points, where the local search below is only best-effort).

Method: the set is split into strata (vertices, edges, faces, interior of the box, plus the facet,
edges and vertices cut by the sum constraint); each stratum is sampled on a regular grid in its own
parameters, the grid's discrete local extrema are refined by a compass search (coordinate and
diagonal directions, halving steps, clipped to the stratum), and the best value of each family of
strata is kept. The reported stratum of an extreme is where the point lies (the lowest-dimensional
stratum containing it), not the family that found it.

Singularities: a set is singular when it meets the parallel singularity (W_rho: the direct-kinematics
margin (B^2 - 4AC)/B^2 of eq. (4) reaches 0, so det J^-1 vanishes or no assembly exists; W_p: the
numerator of det J^-1, eq. (6), reaches 0) or the serial one (a bar orthogonal to its axis:
rho_a - p_a reaches 0). On W_rho the serial one cannot occur: with m = -1 the auxiliary variable t of
eq. (4) is negative, so rho_a - p_a = rho_a/2 - t/rho_a > 0. The index side that a singularity makes
unbounded is reported as inf (or 0 for a vanishing minimum); the other side is the extreme over the
assemblable, regular samples.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from orthoglide_sym.generated import jacobian as gj
from orthoglide_sym.generated import kinematics as gk

INDICES = ("transmission", "manipulability", "condition")
STRATA = ("vertex", "edge", "face", "interior")
DEFAULT_RESOLUTION = 12
"""Grid points per parameter: 4r + 1 on edges, r + 1 on faces, r/2 + 1 in the interior."""

SINGULAR_TOLERANCE = 1e-12
"""A (dimensionless) regularity margin at or below this counts as singular."""

_CANDIDATES = 2  # discrete local extrema refined per stratum and objective
_STEP_MIN = 1e-11  # compass search stops when its step (in stratum parameters, extent 1) is below this
_MAX_ITERATIONS = 200
_SIDE_TOLERANCE = 1e-13  # the largest cube's side is bracketed to this (times L)
# the corner's compass search stops below this step (times L): along the Q-axis (2 moves) / free (26 moves)
_CORNER_STEP_MIN = {"diagonal": 1e-12, "free": 1e-9}
_PRUNE = 100  # shape points farther than this many corner steps (in violation) from active are skipped

# which side of each index a singularity makes unbounded: index -> {kind: (side, value)}
_UNBOUNDED = {
    "transmission": {"parallel": ("high", np.inf), "serial": ("low", 0.0)},
    "manipulability": {"parallel": ("low", 0.0), "serial": ("high", np.inf)},
    "condition": {"parallel": ("high", np.inf), "serial": ("high", np.inf)},
}


@dataclass(frozen=True)
class Extreme:
    """One extreme value of an index over a set, and where it occurs."""

    value: float  # the index value (inf, or 0, where a singularity makes it unbounded)
    rho: np.ndarray  # joint vector where it occurs (at a singularity: where the margin is smallest)
    p: np.ndarray  # Cartesian point where it occurs (nan if the pose does not assemble)
    stratum: str  # lowest-dimensional stratum containing the point: vertex, edge, face or interior
    sampled: float  # best raw grid sample of the same family, before refinement


@dataclass(frozen=True)
class Extremes:
    """Lowest and highest value of an index over a set, overall and per family of strata."""

    index: str
    low: Extreme
    high: Extreme
    singular: bool
    parallel_margin: float  # smallest parallel-singularity margin over the set (<= 0: singular)
    serial_margin: float  # smallest serial-singularity margin over the set (<= 0: singular)
    by_stratum: dict[str, tuple[Extreme, Extreme]]  # family -> (low, high) over the closure of that family


@dataclass(frozen=True)
class Containment:
    """Whether a Cartesian box lies in W_rho, and its worst violation (length units, <= 0 inside)."""

    inside: bool
    violation: float
    p: np.ndarray  # the point of the Cartesian box where the violation is largest


@dataclass(frozen=True)
class InscribedCube:
    """An axis-aligned cube [corner, corner + side] contained in W_rho."""

    side: float
    corner: np.ndarray  # (3,) lower corner
    violation: float  # worst violation of the found cube (<= tolerance), from `cube_inside_joint_box`


@dataclass(frozen=True)
class LargestCubes:
    """Largest cubes in W_rho: corner on the Q-axis ([a, a+s]^3) and with a free offset per axis."""

    diagonal: InscribedCube
    free: InscribedCube


# ---------------------------------------------------------------------------------------------
# Poses and indices


def _pose_from_joints(rho, L):
    """(p, rho, parallel margin, serial margin) of joint vectors rho (N, 3), eq. (4) with m = -1."""
    with np.errstate(invalid="ignore", divide="ignore"):
        parallel = gk.direct_kinematics_margin(*rho.T, L)
        p = np.stack(np.broadcast_arrays(*gk.direct_kinematics(*rho.T, L, -1)), -1)
    return p, rho, parallel, _min3(rho - p) / L


def _min3(a):
    """Row minimum of a (N, 3) (elementwise: much faster than a reduction over a length-3 axis)."""
    return np.minimum(np.minimum(a[:, 0], a[:, 1]), a[:, 2])


def _pose_from_point(p, L):
    """(p, rho, parallel margin, serial margin) of Cartesian points p (N, 3), eq. (3) on (+1, +1, +1).

    Parallel margin: minus the numerator of det J^-1 (eq. 6) over L^3, positive on the assembly mode
    m = -1; serial margin: the smallest radicand of eq. (3) over L^2, negative outside the cylinders."""
    squares = p**2
    radicands = L**2 - (squares[:, [0, 0, 1]] + squares[:, [1, 2, 2]])  # L^2 - p_a^2 - p_b^2, a < b
    with np.errstate(invalid="ignore"):
        rho = np.stack(np.broadcast_arrays(*gk.inverse_kinematics(*p.T, L, 1, 1, 1)), -1)
    parallel = -gj.parallel_singularity_numerator(*p.T, *rho.T) / L**3
    return p, rho, parallel, _min3(radicands) / L**2


def inverse_jacobian_singular_values(p, rho, rows=None):
    """Singular values s1 >= s2 >= s3 of J^-1(p, rho) (eq. 5), by numpy.linalg.svd; nan where undefined
    (and outside the boolean mask `rows`, if given)."""
    with np.errstate(invalid="ignore", divide="ignore"):
        m = gj.inverse_jacobian(*p.T, *rho.T)
    s = np.full(m.shape[:-1], np.nan)
    ok = np.all(np.isfinite(m), axis=(-2, -1)) if rows is None else rows & np.all(np.isfinite(m), axis=(-2, -1))
    s[ok] = np.linalg.svd(m[ok], compute_uv=False)
    return s


def index_bounds(s, index):
    """(smallest, largest) value of `index` at poses with J^-1 singular values s (N, 3) (see INDICES)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        if index == "transmission":
            return 1 / s[:, 0], 1 / s[:, 2]
        if index == "manipulability":
            w = np.prod(s, axis=1)
            return w, w
        if index == "condition":
            c = s[:, 0] / s[:, 2]
            return c, c
    raise ValueError(f"index must be one of {INDICES}, got {index!r}")


def _scores(pose, index, rows=None):
    """Minimisation scores (N, 4): parallel margin, serial margin, low index, minus high index (the
    last two only on the boolean mask `rows`, if given: the margins need no SVD)."""
    p, rho, parallel, serial = pose
    regular = (parallel > 0) & (serial > 0)  # the index is read on the regular side of both singularities only
    wanted = regular if rows is None else regular & rows
    low, high = index_bounds(inverse_jacobian_singular_values(p, rho, wanted), index)
    scores = np.stack([parallel, serial, np.where(regular, low, np.nan), np.where(regular, -high, np.nan)], axis=1)
    return np.where(np.isnan(scores), np.inf, scores)


# ---------------------------------------------------------------------------------------------
# Strata of a box [lo, hi] (optionally cut by sum(q) <= c), each parametrised by u in [0, 1]^d


@dataclass(frozen=True)
class _Strata:
    """Step-ordered description of every stratum: coordinates are set one by one in `order`
    (free ones first, then fixed ones); step j takes q = a + u_j (b - a) with [a, b] = [lo, hi], narrowed
    on the sum facet so that the remaining coordinates can still meet the sum exactly."""

    order: np.ndarray  # (S, 3) coordinate set at each step
    lo: np.ndarray  # (S, 3) lower bound per step (fixed coordinates: lo = hi = their value)
    hi: np.ndarray  # (S, 3)
    on_sum: np.ndarray  # (S,) the sum constraint is active: the last free coordinate is determined by it
    dim: np.ndarray  # (S,) number of parameters d (0 vertex, 1 edge, 2 face, 3 interior)


def _strata(lo, hi, sum_max):
    rows = []
    for choice in itertools.product((None, 0, 1), repeat=3):  # free, at lo, at hi
        free = [i for i in range(3) if choice[i] is None]
        order = free + [i for i in range(3) if choice[i] is not None]
        bounds = [(lo[i], hi[i]) if choice[i] is None else ((lo[i], hi[i])[choice[i]],) * 2 for i in order]
        for on_sum in (False, True) if sum_max is not None else (False,):
            if free or not on_sum:
                rows.append((order, *zip(*bounds), on_sum, len(free) - on_sum))
    order, slo, shi, on_sum, dim = (np.array(c) for c in zip(*rows))
    return _Strata(order, slo.astype(float), shi.astype(float), on_sum, dim)


def _points(strata, idx, u, sum_max, tol):
    """Points q (N, 3) of strata idx (N,) at parameters u (N, 3), and whether each is in the set."""
    lo, hi, on_sum = strata.lo[idx], strata.hi[idx], strata.on_sum[idx]
    steps = np.empty_like(u)
    valid = np.ones(len(u), dtype=bool)
    placed = np.zeros(len(u))
    zero = np.zeros((len(u), 1))
    rest_lo = np.hstack([np.cumsum(lo[:, ::-1], axis=1)[:, ::-1], zero])  # rest_lo[:, j] = lo summed over steps j..2
    rest_hi = np.hstack([np.cumsum(hi[:, ::-1], axis=1)[:, ::-1], zero])
    for j in range(3):
        a, b = lo[:, j], hi[:, j]
        if sum_max is not None:  # leave the later steps able to meet the sum exactly
            remaining = sum_max - placed
            a = np.where(on_sum, np.maximum(a, remaining - rest_hi[:, j + 1]), a)
            b = np.where(on_sum, np.minimum(b, remaining - rest_lo[:, j + 1]), b)
        valid &= a <= b + tol
        steps[:, j] = a + u[:, j] * (b - a)
        placed += steps[:, j]
    q = np.empty_like(u)
    np.put_along_axis(q, strata.order[idx], steps, axis=1)
    if sum_max is not None:
        valid &= placed <= sum_max + tol
    return q, valid


def _grid(d, n):
    """The regular n-point grid on [0, 1]^d as parameters (n^d, 3), zero beyond d."""
    u = np.zeros((n**d, 3))
    for j, axis in enumerate(np.meshgrid(*[np.linspace(0, 1, n)] * d, indexing="ij")):
        u[:, j] = axis.ravel()
    return u


def _grid_sizes(resolution):
    r = max(int(resolution), 2)
    return {0: 1, 1: 4 * r + 1, 2: r + 1, 3: r // 2 + 1}


_DIRECTIONS = {d: np.array([s + (0,) * (3 - d) for s in itertools.product((-1, 0, 1), repeat=d) if any(s)], float)
               for d in (1, 2, 3)}


def _local_minima(f, d):
    """Mask of the finite grid values f (S, n, ..., n, K) no larger than any grid neighbour."""
    mask = np.isfinite(f)
    if d == 0:
        return mask
    n = f.shape[1]
    padded = np.pad(f, [(0, 0)] + [(1, 1)] * d + [(0, 0)], constant_values=np.inf)
    for shift in itertools.product((-1, 0, 1), repeat=d):
        if any(shift):
            window = (slice(None),) + tuple(slice(1 + s, 1 + s + n) for s in shift) + (slice(None),)
            mask &= f <= padded[window]
    return mask


def _search(evaluate, lo, hi, sum_max, resolution, tol):
    """Minimise each column of evaluate(q, objectives) (N, K) over the set, family by family; the
    objectives (N,) array (None: all) says which column of each row is needed.

    Returns best[k][d] = (score, q, sampled): the refined minimum of objective k over the strata of
    dimension d (their closures), where it is, and the best raw grid sample of that family."""
    strata = _strata(lo, hi, sum_max)
    sizes = _grid_sizes(resolution)
    grids = {d: _grid(d, sizes[d]) for d in range(4)}
    fam = {d: np.flatnonzero(strata.dim == d) for d in range(4)}
    idx = np.concatenate([np.repeat(fam[d], len(grids[d])) for d in range(4)])
    u = np.concatenate([np.tile(grids[d], (len(fam[d]), 1)) for d in range(4)])
    q, valid = _points(strata, idx, u, sum_max, tol)
    f = np.where(valid[:, None], evaluate(q, None), np.inf)
    n_obj = f.shape[1]

    # discrete local minima of each stratum's grid, the best few per stratum and objective
    cand_idx, cand_u, cand_obj, cand_val, sampled = [], [], [], [], {}
    start = 0
    for d in range(4):
        count = len(fam[d]) * len(grids[d])
        fd = f[start:start + count].reshape((len(fam[d]),) + (sizes[d],) * d + (n_obj,))
        sampled[d] = fd.reshape(-1, n_obj).min(axis=0) if count else np.full(n_obj, np.inf)
        flat = np.where(_local_minima(fd, d), fd, np.inf).reshape(len(fam[d]), -1, n_obj)
        best = np.argsort(flat, axis=1, kind="stable")[:, :_CANDIDATES, :]
        value = np.take_along_axis(flat, best, axis=1)
        s_i, _, k_i = np.nonzero(np.isfinite(value))
        cand_idx.append(fam[d][s_i])
        cand_u.append(grids[d][best[np.isfinite(value)]])
        cand_obj.append(k_i)
        cand_val.append(value[np.isfinite(value)])
        start += count
    c_idx, c_u, c_obj, c_val = (np.concatenate(a) for a in (cand_idx, cand_u, cand_obj, cand_val))
    c_dim = strata.dim[c_idx]
    step = np.array([1.0 / (sizes[d] - 1) if d else 0.0 for d in c_dim])
    c_u, c_val = _compass(evaluate, strata, sum_max, tol, c_idx, c_u, c_obj, c_val, c_dim, step)

    c_q, _ = _points(strata, c_idx, c_u, sum_max, tol)
    best = []
    for k in range(n_obj):
        per_dim = {}
        for d in range(4):
            sel = np.flatnonzero((c_obj == k) & (c_dim == d))
            if len(sel) == 0:
                per_dim[d] = (np.inf, np.full(3, np.nan), sampled[d][k])
                continue
            i = sel[np.argmin(c_val[sel])]
            per_dim[d] = (c_val[i], c_q[i], sampled[d][k])
        best.append(per_dim)
    return best


def _compass(evaluate, strata, sum_max, tol, idx, u, obj, val, dim, step):
    """Compass search of every candidate in its stratum: try all coordinate and diagonal moves of the
    current step, take the best strict improvement, else halve the step. Vectorised over candidates."""
    u, val, step = u.copy(), val.copy(), step.copy()
    for _ in range(_MAX_ITERATIONS):
        active = step > _STEP_MIN
        if not active.any():
            break
        groups, trials = [], []
        for d in (1, 2, 3):
            c = np.flatnonzero(active & (dim == d))
            if len(c):
                t = np.clip(u[c, None, :] + step[c, None, None] * _DIRECTIONS[d][None], 0.0, 1.0)
                groups.append((c, len(_DIRECTIONS[d])))
                trials.append(t.reshape(-1, 3))
        t_idx = np.concatenate([np.repeat(idx[c], m) for c, m in groups])
        t_obj = np.concatenate([np.repeat(obj[c], m) for c, m in groups])
        t_u = np.concatenate(trials)
        q, valid = _points(strata, t_idx, t_u, sum_max, tol)
        t_val = np.where(valid, evaluate(q, t_obj)[np.arange(len(q)), t_obj], np.inf)
        start = 0
        for (c, m), t in zip(groups, trials):
            v = t_val[start:start + len(c) * m].reshape(len(c), m)
            j = np.argmin(v, axis=1)
            better = v[np.arange(len(c)), j] < val[c]
            moved = c[better]
            u[moved] = t.reshape(len(c), m, 3)[better, j[better]]
            val[moved] = v[better, j[better]]
            step[c[~better]] /= 2
            start += len(c) * m
    return u, val


def _stratum_of(q, lo, hi, sum_max, tol):
    """Name of the lowest-dimensional stratum containing q (bounds active within tol)."""
    active = int(np.sum((np.abs(q - lo) <= tol) | (np.abs(q - hi) <= tol)))
    if sum_max is not None:
        active += bool(abs(np.sum(q) - sum_max) <= tol)
    return STRATA[max(3 - active, 0)]


def _bounds(lo, hi, name):
    lo, hi = (np.broadcast_to(np.asarray(b, dtype=float), (3,)).copy() for b in (lo, hi))
    if np.any(lo > hi):
        raise ValueError(f"{name}_min must not exceed {name}_max, got {lo} and {hi}")
    return lo, hi


def _extremes(pose_of, lo, hi, sum_max, index, L, resolution):
    """Extremes of `index` over the box [lo, hi] (cut by sum <= sum_max) mapped by pose_of."""
    if index not in INDICES:
        raise ValueError(f"index must be one of {INDICES}, got {index!r}")
    tol = 1e-12 * L
    best = _search(lambda q, k: _scores(pose_of(q, L), index, None if k is None else k >= 2),
                   lo, hi, sum_max, resolution, tol)

    def located(value, q, sampled):
        p, rho, _, _ = pose_of(q[None], L)
        return Extreme(float(value), rho[0], p[0], _stratum_of(q, lo, hi, sum_max, 10 * tol), float(sampled))

    by_stratum = {}
    for d, name in enumerate(STRATA):
        sides = {"low": located(*best[2][d]), "high": located(-best[3][d][0], best[3][d][1], -best[3][d][2])}
        for k, kind in ((0, "parallel"), (1, "serial")):
            if best[k][d][0] <= SINGULAR_TOLERANCE:
                side, value = _UNBOUNDED[index][kind]
                at = located(value, best[k][d][1], sides[side].sampled)
                sides[side] = Extreme(value, at.rho, at.p, at.stratum, at.sampled)
        by_stratum[name] = (sides["low"], sides["high"])
    lows = [by_stratum[s][0] for s in STRATA]
    highs = [by_stratum[s][1] for s in STRATA]
    low = lows[int(np.argmin([e.value for e in lows]))]
    high = highs[int(np.argmax([e.value for e in highs]))]
    parallel = min(best[0][d][0] for d in range(4))
    serial = min(best[1][d][0] for d in range(4))
    singular = bool(min(parallel, serial) <= SINGULAR_TOLERANCE)
    return Extremes(index, low, high, singular, float(parallel), float(serial), by_stratum)


# ---------------------------------------------------------------------------------------------
# Public oracle


def joint_box_extremes(rho_min, rho_max, *, L=1.0, rho_sum_max=None, index="transmission",
                       resolution=DEFAULT_RESOLUTION):
    """Extremes of `index` over W_rho: the DK (m = -1) image of [rho_min, rho_max]^3, cut by
    rho_x + rho_y + rho_z <= rho_sum_max if given. Bounds: scalars or per-axis 3-vectors, > 0."""
    lo, hi = _bounds(rho_min, rho_max, "rho")
    if np.any(lo <= 0):
        raise ValueError(f"joint values must be positive (eq. 2), got rho_min = {lo}")
    return _extremes(_pose_from_joints, lo, hi, rho_sum_max, index, L, resolution)


def cube_extremes(p_min, p_max, *, L=1.0, index="transmission", resolution=DEFAULT_RESOLUTION):
    """Extremes of `index` over W_p: the Cartesian box [p_min, p_max]^3 with IK branch (+1, +1, +1).
    Bounds: scalars (a cube) or per-axis 3-vectors."""
    lo, hi = _bounds(p_min, p_max, "p")
    return _extremes(_pose_from_point, lo, hi, None, index, L, resolution)


def joint_box_violation(p, rho_min, rho_max, L):
    """How far Cartesian points p (N, 3) are from W_rho, in length units (<= 0 inside): the largest
    overshoot of the IK joint values (eq. 3) beyond [rho_min, rho_max], or the numerator of det J^-1
    (eq. 6) over L^2 where that is larger (positive on the other assembly mode, m = +1); inf outside
    the cylinders C_L. Column by column: this is the inner loop of `largest_cube_in_joint_box`."""
    x, y, z = p.T
    with np.errstate(invalid="ignore"):
        rho = gk.inverse_kinematics(x, y, z, L, 1, 1, 1)
    violation = gj.parallel_singularity_numerator(x, y, z, *rho) / L**2
    for a in range(3):
        violation = np.maximum(violation, np.maximum(rho_min[a] - rho[a], rho[a] - rho_max[a]))
    return np.where(np.isnan(violation), np.inf, violation)


def cube_inside_joint_box(p_min, p_max, rho_min, rho_max, L=1.0, *, tolerance=1e-12,
                          resolution=DEFAULT_RESOLUTION):
    """Whether the Cartesian box [p_min, p_max]^3 lies in W_rho(rho_min, rho_max): its IK image stays
    in the joint box, on the assembly mode m = -1. Worst violation by sampling plus refinement."""
    lo, hi = _bounds(p_min, p_max, "p")
    rlo, rhi = _bounds(rho_min, rho_max, "rho")
    best = _search(lambda p, _: -joint_box_violation(p, rlo, rhi, L)[:, None], lo, hi, None, resolution, 1e-12 * L)
    d = int(np.argmin([best[0][d][0] for d in range(4)]))
    violation = -best[0][d][0]
    return Containment(bool(violation <= tolerance * L), float(violation), best[0][d][1])


def _largest_sides(corners, shape, rlo, rhi, L, lo, hi):
    """Largest s in [lo, hi], per corner (B, 3), such that every point corner + s' * shape (M, 3),
    s' <= s, lies in W_rho: the first exit, narrowed by 8-ary search; -1 where s = lo does not fit."""

    def fits(s):  # s (B, k) -> (B, k)
        points = corners[:, None, None, :] + s[:, :, None, None] * shape[None, None]
        violation = joint_box_violation(points.reshape(-1, 3), rlo, rhi, L)
        return np.all(violation.reshape(s.shape + (len(shape),)) <= 0, axis=-1)

    count = len(corners)
    lo, hi = (np.clip(np.broadcast_to(b, (count,)), 0.0, 2.0 * L) for b in (lo, hi))
    lo_ok, hi_ok = fits(np.stack([lo, hi], axis=1)).T
    lo = np.where(lo_ok & ~hi_ok, lo, hi)  # settled brackets are closed at once
    fractions = np.arange(9) / 8
    while np.any(hi - lo > _SIDE_TOLERANCE * L):
        grid = lo[:, None] + (hi - lo)[:, None] * fractions
        exit_ = 1 + np.argmin(np.hstack([fits(grid[:, 1:-1]), np.zeros((count, 1), bool)]), axis=1)
        lo, hi = grid[np.arange(count), exit_ - 1], grid[np.arange(count), exit_]
    return np.where(lo_ok, np.where(hi_ok, hi, lo), -1.0)


def _fit_corner(corner, side, shape, rlo, rhi, L, step, directions, step_min):
    """Compass search of the corner (moves step * directions, halving to step_min) maximising the
    largest side.

    Trial sides are bracketed in [side - 4 step, side + 4 step] and use only the shape points whose
    violation is within _PRUNE * step of 0 on the current cube (the others cannot become active for
    moves that small), which can only overestimate them; the best trial is re-evaluated with every
    point, between the current side and its estimate, before it is accepted. `side` is the current
    corner's (None: computed here)."""
    if side is None:
        side = _largest_sides(corner[None], shape, rlo, rhi, L, 0.0, 2.0 * L)[0]
    while step > step_min:
        near = joint_box_violation(corner + side * shape, rlo, rhi, L) > -_PRUNE * step
        trials = corner + step * directions
        sides = _largest_sides(trials, shape[near], rlo, rhi, L, side - 4 * step, side + 4 * step)
        j = int(np.argmax(sides))
        new = _largest_sides(trials[j][None], shape, rlo, rhi, L, side, sides[j])[0] if sides[j] > side else side
        if new > side:
            corner, side = trials[j], new
        else:
            step /= 2
    return corner, side


def largest_cube_in_joint_box(rho_min, rho_max, L=1.0, *, resolution=DEFAULT_RESOLUTION, tolerance=1e-12):
    """Largest axis-aligned cubes contained in W_rho(rho_min, rho_max): [a, a+s]^3 (corner on the
    Q-axis) and [ax, ax+s] x [ay, ay+s] x [az, az+s] (free offsets). Each side is fitted against a
    finite set of cube points by compass search over the corner, then checked by
    `cube_inside_joint_box`; a violating point found there joins the set and the fit resumes from the
    current cube (exchange method)."""
    rlo, rhi = _bounds(rho_min, rho_max, "rho")
    if np.max(rlo) > np.min(rhi):
        raise ValueError(f"W_rho({rlo}, {rhi}) does not meet the Q-axis")
    shape = _grid(3, max(int(resolution) // 3, 2) + 1)
    shape = shape[np.any((shape == 0) | (shape == 1), axis=1)]  # the unit cube's boundary grid
    # start: the best of 33 corners (a, a, a) on the Q-axis part of W_rho (joint values (r, r, r))
    r = np.linspace(np.max(rlo), np.min(rhi), 33)
    with np.errstate(invalid="ignore"):
        grid = gk.direct_kinematics(r, r, r, L, -1)[0]
    grid = grid[np.isfinite(grid)]
    if len(grid) == 0:
        raise ValueError(f"W_rho({rlo}, {rhi}) does not meet the Q-axis")
    sides = _largest_sides(grid[:, None] * np.ones(3), shape, rlo, rhi, L, 0.0, 2.0 * L)
    best = int(np.argmax(sides))
    corner, side, step = np.full(3, grid[best]), sides[best], np.ptp(grid) / 32
    moves = {"diagonal": np.array([[1.0, 1, 1], [-1, -1, -1]]), "free": _DIRECTIONS[3]}
    cubes = {}
    for kind in ("diagonal", "free"):
        while True:
            corner, side = _fit_corner(corner, side, shape, rlo, rhi, L, step, moves[kind], _CORNER_STEP_MIN[kind] * L)
            check = cube_inside_joint_box(corner, corner + side, rlo, rhi, L, tolerance=tolerance,
                                          resolution=resolution)
            if check.inside or side <= 0:
                break
            worst = np.clip((check.p - corner) / side, 0, 1)
            shape = np.vstack([shape, worst[list(itertools.permutations(range(3)))]])  # and its mirror images
            side = None  # the fit resumes with a step about the distance it should move
            step = np.clip(100 * check.violation, 10 * _CORNER_STEP_MIN[kind] * L, 1e-4 * L)
        cubes[kind] = InscribedCube(float(side), corner, check.violation)
        step = 0.02 * L
    return LargestCubes(cubes["diagonal"], cubes["free"])

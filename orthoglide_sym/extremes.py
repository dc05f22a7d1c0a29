"""Extremes of a dexterity index over boxes: joint boxes (W_rho) and Cartesian cubes (W_p).

Both sets are boxes [lo, hi]^3 in some coordinates (joint values through the direct kinematics,
or Cartesian ones through the inverse kinematics); the joint box may be cut by the software
constraint rho_x + rho_y + rho_z <= rho_sum_max (Section 6). The indices are symmetric under a
permutation of the axes, so the search covers one representative of every symmetric family:

  curves  the box's symmetric curves, where the paper's critical points lie (edges with two
          coordinates at a limit, face diagonals, mixed edges) and, on a cut box, the edges and
          the symmetric line of the constraint plane; each clipped to the set;
  faces   the faces rho_x = lo and rho_x = hi (and the constraint plane), as grids.

Every discrete local extreme of every scan (not only the best sample) is refined by zooming:
a stencil of points spanning one grid step on either side, whose best point becomes the centre
of the next stencil, one step of the last stencil wide. A candidate is dropped once the spread
of its stencil cannot close its gap to the best candidate (the function is smooth inside a
bracket: the true extreme there lies within the stencil's spread of its best point). Whole
batches of boxes are searched at once, each round one evaluation of the closed-form
transmission factors (`workspace.factors_from_pose`, no svd). A face result replaces the best
curve result only when lower by more than rounding. Unit link length; dimensionless indices.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from .generated import jacobian as _gj
from .generated import kinematics as _gk
from .workspace import factors_from_pose

Array = NDArray[np.float64]
Point = tuple[float, float, float]

INDICES = ("transmission", "manipulability", "condition", "assembly_margin")
"""transmission: (smallest factor, largest factor), Section 4.3; manipulability w = |det J^-1|, eq. (8);
condition cond = lambda_max / lambda_min, eq. (13); assembly_margin: (B^2 - 4AC)/B^2 of eq. (4), whose
minimum is <= 0 iff the joint box meets the parallel singularity."""

PICKS = ("min", "max")
SAMPLES = 33  # scan points along a curve
FACE_GRID = 25  # scan points along a side of a face
LINE_STENCIL, FACE_STENCIL = 33, 9  # zoom stencil points along each parameter (odd: the centre is one)
RESOLUTION = {1: 1e-9, 2: 1e-6}
"""Refinement stops when a stencil's half-width is below this fraction of the box: on a curve, and on a face
(where an extreme inside is a smooth critical point, its value then within ~1e-12 of the limit; one on the
face's border lies on a curve)."""
FACE_MARGIN = 1e-12  # a face result must beat the curves by more than this (relative) to be reported

CHUNK = 1 << 14  # points per evaluation: temporaries stay in cache

# The pieces searched, in this order (ties go to the first): (name, kind inside, origin, directions, on a
# cut box only). A point is origin + sum_k u_k direction_k, u in [0, 1]^d, each coordinate a combination
# of (1, lo, hi, rho_sum_max) with the coefficients below; the kinds at the ends of curves are Q-, Q+ or vertex.
_L, _H, _Z = (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 0)  # lo, hi, 0
_D, _N, _M = (0, -1, 1, 0), (0, 1, -1, 0), (0, 2, -2, 0)  # hi - lo, -(hi - lo), -2 (hi - lo)
_S2, _S11 = (0, -2, 0, 1), (0, -1, -1, 1)  # sum - 2 lo, sum - lo - hi
PIECES: tuple[tuple[str, str, tuple[tuple[int, ...], ...], tuple[tuple[tuple[int, ...], ...], ...], bool], ...] = (
    ("edge-", "R-", (_L, _L, _L), ((_Z, _Z, _D),), False),  # (lo, lo, t)
    ("edge+", "R+", (_H, _H, _L), ((_Z, _Z, _D),), False),  # (hi, hi, t)
    ("face-", "S-", (_L, _L, _L), ((_Z, _D, _D),), False),  # (lo, t, t)
    ("face+", "S+", (_H, _L, _L), ((_Z, _D, _D),), False),  # (hi, t, t)
    ("edge-mixed", "edge-mixed", (_L, _H, _L), ((_Z, _Z, _D),), False),  # (lo, hi, t)
    ("cut lo", "cut", (_L, _L, _S2), ((_Z, _D, _N),), True),  # (lo, t, sum - lo - t)
    ("cut hi", "cut", (_H, _L, _S11), ((_Z, _D, _N),), True),  # (hi, t, sum - hi - t)
    ("cut diagonal", "cut", (_L, _L, _S2), ((_D, _D, _M),), True),  # (t, t, sum - 2t)
    ("face lo", "face", (_L, _L, _L), ((_Z, _D, _Z), (_Z, _Z, _D)), False),  # (lo, u, v)
    ("face hi", "face", (_H, _L, _L), ((_Z, _D, _Z), (_Z, _Z, _D)), False),  # (hi, u, v)
    ("cut plane", "cut", (_L, _L, _S2), ((_D, _Z, _N), (_Z, _D, _N)), True),  # (u, v, sum - u - v)
)
_ORIGIN = np.array([p[2] for p in PIECES], dtype=float)  # (P, 3, 4)
_AXES = np.array([(p[3] + ((_Z, _Z, _Z),))[:2] for p in PIECES], dtype=float)  # (P, 2, 3, 4)
_DIM = np.array([len(p[3]) for p in PIECES])
_CUT_ONLY = np.array([p[4] for p in PIECES])


@dataclass(frozen=True)
class Box:
    """[lo, hi]^3 in joint coordinates ("joint", with optional rho_sum_max) or Cartesian ones ("cartesian")."""

    lo: float
    hi: float
    coordinates: str = "joint"
    rho_sum_max: float | None = None

    @property
    def cut(self) -> bool:
        """Does the constraint plane cut the box (3 lo < rho_sum_max < 3 hi)?"""
        return self.rho_sum_max is not None and 3 * self.lo < self.rho_sum_max < 3 * self.hi


@dataclass(frozen=True)
class Extreme:
    value: float
    where: Point  # coordinates of the box (joint or Cartesian, unit L)
    kind: str  # Q-, Q+, R-, R+, S-, S+, vertex, edge-mixed, face, cut


# ------------------------------------------------------------------------------------------- the index


class _Queries(NamedTuple):
    """Per-query parameters of a batch, indexed by query number."""

    lo: Array
    hi: Array
    sum_max: Array  # inf without the constraint
    joint: NDArray[np.bool_]
    measure: NDArray[np.int_]  # the index, by its position in INDICES

    @classmethod
    def of(cls, queries: Sequence[tuple[Box, str]]) -> _Queries:
        return cls(
            np.array([b.lo for b, _ in queries], dtype=float),
            np.array([b.hi for b, _ in queries], dtype=float),
            np.array([np.inf if b.rho_sum_max is None else b.rho_sum_max for b, _ in queries], dtype=float),
            np.array([b.coordinates == "joint" for b, _ in queries]),
            np.array([INDICES.index(i) for _, i in queries]),
        )


def _evaluate(qs: _Queries, query: NDArray[np.int_], x: Array) -> tuple[Array, Array]:
    """(part to minimise, minus the part to maximise) at coordinates x (3, n) of the given queries; inf where undefined."""
    parts = [_evaluate_chunk(qs, query[k : k + CHUNK], x[:, k : k + CHUNK]) for k in range(0, x.shape[1], CHUNK)]
    return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])


def _evaluate_chunk(qs: _Queries, query: NDArray[np.int_], x: Array) -> tuple[Array, Array]:
    lo, hi, sum_max, joint, index = qs.lo[query], qs.hi[query], qs.sum_max[query], qs.joint[query], qs.measure[query]
    slack = 1e-12 * np.maximum(1.0, np.abs(hi))
    inside = (np.minimum(np.minimum(x[0], x[1]), x[2]) >= lo - slack) & (np.maximum(np.maximum(x[0], x[1]), x[2]) <= hi + slack)
    inside &= x[0] + x[1] + x[2] <= sum_max * (1 + 1e-12)
    with np.errstate(invalid="ignore", divide="ignore"):
        margin = _gk.direct_kinematics_margin(*x, 1.0) if joint.any() else np.zeros(len(query))
        if joint.all():  # joint values: the pose by eq. (4), where it assembles
            rho, p = x, np.stack(_gk.direct_kinematics(*x, 1.0, -1))
            defined = margin > 0
        elif not joint.any():  # Cartesian points: the joints by eq. (3), inside the cylinders
            p, rho = x, np.stack(_gk.inverse_kinematics(*x, 1.0, 1, 1, 1))
            defined = np.all(np.isfinite(rho), axis=0)
        else:
            dk, ik = np.stack(_gk.direct_kinematics(*x, 1.0, -1)), np.stack(_gk.inverse_kinematics(*x, 1.0, 1, 1, 1))
            p, rho = np.where(joint, dk, x), np.where(joint, x, ik)
            defined = np.where(joint, margin > 0, np.all(np.isfinite(ik), axis=0))
        low = high = np.full(len(query), np.nan)
        if np.any((index == 0) | (index == 2)):  # transmission, condition
            smallest, _, largest = factors_from_pose(*p, *rho)
            low, high = np.where(index == 2, largest / smallest, smallest), np.where(index == 2, largest / smallest, largest)
        if np.any(index == 1):  # manipulability
            w = np.abs(_gj.inverse_jacobian_det(*p, *rho))
            low, high = np.where(index == 1, w, low), np.where(index == 1, w, high)
        margins = index == 3  # defined beyond the reachable set: only the box and the software constraint apply
        low, high = np.where(margins, margin, low), np.where(margins, margin, high)
    ok = inside & (defined | margins)
    return np.where(ok & ~np.isnan(low), low, np.inf), np.where(ok & ~np.isnan(high), -high, np.inf)


# ------------------------------------------------------------------------------------------- the pieces


class _Pieces(NamedTuple):
    """The pieces of all queries: point = origin + u @ axes, u in [lo, hi] (per parameter; 0 beyond dim)."""

    query: NDArray[np.int_]
    kind: NDArray[np.int_]  # row of PIECES
    origin: Array  # (3, n)
    axes: Array  # (2, 3, n)
    lo: Array  # (n, 2)
    hi: Array  # (n, 2)

    @property
    def dim(self) -> NDArray[np.int_]:
        return np.asarray(_DIM[self.kind])

    def points(self, piece: NDArray[np.int_], u: Array) -> Array:
        """Coordinates (3, n) of parameters u (n, 2) on the given pieces."""
        x = np.take(self.origin, piece, axis=1) + u[:, 0] * np.take(self.axes[0], piece, axis=1)
        faces = np.flatnonzero(_DIM[self.kind[piece]] == 2)
        if faces.size:
            x[:, faces] += u[faces, 1] * np.take(self.axes[1], piece[faces], axis=1)
        return np.asarray(x, dtype=float)

    @classmethod
    def of(cls, queries: Sequence[tuple[Box, str]]) -> _Pieces:
        """Every piece of every query; the curves clipped to the box and the constraint (empty ones left out)."""
        cut = np.array([b.cut for b, _ in queries])
        values = np.array([(1.0, b.lo, b.hi, 0.0 if b.rho_sum_max is None else b.rho_sum_max) for b, _ in queries])
        query, kind = np.nonzero(~_CUT_ONLY[None, :] | cut[:, None])
        origin = np.einsum("pcj,pj->pc", _ORIGIN[kind], values[query])
        axes = np.einsum("pkcj,pj->pkc", _AXES[kind], values[query])
        lo = np.zeros((len(kind), 2))
        hi = (np.arange(2)[None, :] < _DIM[kind][:, None]).astype(float)
        # every bound of a curve is g + u h >= 0: the box on each coordinate, and the constraint
        box_lo, box_hi, sum_max = values[query, 1:2], values[query, 2:3], np.where(cut, values[:, 3], np.inf)[query]
        g = np.concatenate([origin - box_lo, box_hi - origin, (sum_max - origin.sum(axis=1))[:, None]], axis=1)
        h = np.concatenate([axes[:, 0], -axes[:, 0], -axes[:, 0].sum(axis=1, keepdims=True)], axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = -g / h
        start = np.max(np.where(h > 0, ratio, 0.0), axis=1, initial=0.0)
        stop = np.min(np.where(h < 0, ratio, 1.0), axis=1, initial=1.0)
        tol = 1e-12 * np.maximum(1.0, np.abs(box_hi[:, 0]))
        curve = _DIM[kind] == 1
        empty = curve & (np.any((h == 0) & (g < -tol[:, None]), axis=1) | (start > stop + 1e-15))
        lo[:, 0] = np.where(curve, start, 0.0)
        hi[:, 0] = np.where(curve, np.maximum(start, stop), hi[:, 0])
        keep = ~empty
        return cls(query[keep], kind[keep], np.ascontiguousarray(origin[keep].T), np.ascontiguousarray(np.moveaxis(axes[keep], 0, -1)), lo[keep], hi[keep])


# ------------------------------------------------------------------------------------------- the search


_T = np.linspace(0.0, 1.0, FACE_GRID)
_I, _J = np.triu_indices(FACE_GRID)
GRIDS = {1: np.stack([np.linspace(0.0, 1.0, SAMPLES), np.zeros(SAMPLES)], axis=1), 2: np.stack([_T[_I], _T[_J]], axis=1)}
"""Scan parameters in [0, 1]^dim: SAMPLES points on a curve, the half u <= v of the FACE_GRID^2 grid on a face
(the faces are symmetric under u <-> v)."""


def _local_minima(values: Array, dim: int) -> NDArray[np.bool_]:
    """Which scan points (pieces, points) are discrete local minima of their piece's finite values.

    Ties: a point is kept if no lower neighbour and no equal neighbour before it. On a face, its mirror
    half fills the grid; its corners, vertices of the box, are the ends of curves and left to them."""
    if dim == 1:
        padded = np.pad(values, ((0, 0), (1, 1)), constant_values=np.inf)
        return np.asarray((values <= padded[:, :-2]) & (values < padded[:, 2:]) & np.isfinite(values))
    n = FACE_GRID
    square = np.full((len(values), n, n), np.inf)
    square[:, _I, _J] = values
    square[:, _J, _I] = values
    padded = np.pad(square, ((0, 0), (1, 1), (1, 1)), constant_values=np.inf)
    mask = np.isfinite(square)
    mask[:, [0, 0, -1, -1], [0, -1, 0, -1]] = False
    for di in (-1, 0, 1):
        for dj in (-1, 0, 1):
            if di or dj:
                neighbour = padded[:, 1 + di : 1 + di + n, 1 + dj : 1 + dj + n]
                mask &= square <= neighbour if (di, dj) < (0, 0) else square < neighbour
    return np.asarray(mask[:, _I, _J])


def _stencil(m: int, dim: int) -> Array:
    t = np.linspace(-1.0, 1.0, m)
    if dim == 1:
        return np.stack([t, np.zeros(m)], axis=1)
    a, b = np.meshgrid(t, t, indexing="ij")
    return np.stack([a.ravel(), b.ravel()], axis=1)


STENCILS = {1: _stencil(LINE_STENCIL, 1), 2: _stencil(FACE_STENCIL, 2)}
SHRINK = {1: (LINE_STENCIL - 1) / 2, 2: (FACE_STENCIL - 1) / 2}


class _Candidates(NamedTuple):
    """Points being refined: on which piece, for which pick (0: min, 1: max), where, their value, half-width."""

    piece: NDArray[np.int_]
    pick: NDArray[np.int_]
    u: Array  # (n, 2)
    value: Array  # the value to minimise (minus the index for pick 1)
    half: Array  # (n, 2) half-width of the next stencil


def _scan(qs: _Queries, pieces: _Pieces) -> _Candidates:
    """Scan every piece; every discrete local minimum, for each pick, is a candidate."""
    found = []
    for d in (1, 2):
        rows = np.flatnonzero(pieces.dim == d)
        if not rows.size:
            continue
        grid = GRIDS[d]
        span = pieces.hi[rows] - pieces.lo[rows]
        u = pieces.lo[rows][:, None, :] + grid[None] * span[:, None, :]  # (pieces, points, 2)
        piece = np.repeat(rows, len(grid))
        values = _evaluate(qs, pieces.query[piece], pieces.points(piece, u.reshape(-1, 2)))
        step = span / ((SAMPLES if d == 1 else FACE_GRID) - 1)
        for pick in (0, 1):
            v = values[pick].reshape(len(rows), len(grid))
            k, i = np.nonzero(_local_minima(v, d))
            found.append(_Candidates(rows[k], np.full(len(k), pick), u[k, i], v[k, i], step[k]))
    return _Candidates(*(np.concatenate([getattr(c, f) for c in found]) for f in ("piece", "pick", "u", "value", "half")))


def _refine(qs: _Queries, pieces: _Pieces, c: _Candidates, groups: int) -> None:
    """Zoom every candidate in place until its stencil is below RESOLUTION or it cannot beat its group's best."""
    group = pieces.query[c.piece] * 2 + c.pick
    dim = pieces.dim[c.piece]
    active = np.ones(len(c.piece), bool)
    while True:
        active &= np.max(c.half, axis=1) > np.where(dim == 1, RESOLUTION[1], RESOLUTION[2])
        if not active.any():
            return
        best = np.full(groups, np.inf)
        np.minimum.at(best, group, c.value)
        batches = [(d, rows) for d in (1, 2) if (rows := np.flatnonzero(active & (dim == d))).size]
        trials = [np.clip(c.u[rows, None, :] + c.half[rows, None, :] * STENCILS[d][None], pieces.lo[c.piece[rows], None, :],
                          pieces.hi[c.piece[rows], None, :]) for d, rows in batches]
        owner = np.concatenate([np.repeat(rows, len(STENCILS[d])) for d, rows in batches])
        u = np.concatenate([t.reshape(-1, 2) for t in trials])
        to_min, to_max = _evaluate(qs, pieces.query[c.piece[owner]], pieces.points(c.piece[owner], u))
        values = np.where(c.pick[owner] == 0, to_min, to_max)
        start = 0
        for (d, rows), t in zip(batches, trials):
            v = values[start : start + t.shape[0] * t.shape[1]].reshape(t.shape[:2])
            start += v.size
            j = np.argmin(v, axis=1)
            better = v[np.arange(len(rows)), j] < c.value[rows]
            c.u[rows[better]] = t[better, j[better]]
            c.value[rows[better]] = v[better, j[better]]
            finite = np.isfinite(v)
            spread = np.where(finite, v, -np.inf).max(axis=1) - np.where(finite, v, np.inf).min(axis=1)
            spread = np.where(np.isfinite(spread), spread, np.inf)
            active[rows] &= ~(c.value[rows] - spread > best[group[rows]])  # cannot close its gap to the best: dropped
            c.half[rows] /= SHRINK[d]


def search(queries: Sequence[tuple[Box, str]]) -> list[tuple[Extreme, Extreme]]:
    """(minimum of the lower part, maximum of the upper part) of each query's index over its box, in order."""
    order = sorted(range(len(queries)), key=lambda q: queries[q][0].coordinates)  # joint boxes together, Cartesian ones together
    found = _search([queries[q] for q in order])
    results: list[tuple[Extreme, Extreme]] = [found[0]] * len(queries) if queries else []
    for q, result in zip(order, found):
        results[q] = result
    return results


def _search(queries: Sequence[tuple[Box, str]]) -> list[tuple[Extreme, Extreme]]:
    if not queries:
        return []
    qs = _Queries.of(queries)
    pieces = _Pieces.of(queries)
    c = _scan(qs, pieces)
    _refine(qs, pieces, c, 2 * len(queries))
    group = pieces.query[c.piece] * 2 + c.pick
    face = pieces.dim[c.piece] == 2
    # per group, the best curve candidate (ties: the first piece) and the best face one
    chosen: dict[int, list[int]] = {}
    for on_face in (False, True):
        rows = np.flatnonzero(face == on_face)
        order = rows[np.lexsort((pieces.kind[c.piece[rows]], c.value[rows], group[rows]))]
        first = order[np.r_[True, group[order][1:] != group[order][:-1]]] if order.size else order
        for r in first:
            chosen.setdefault(int(group[r]), []).append(int(r))
    results = []
    for q, (box, _) in enumerate(queries):
        results.append((_extreme(box, 0, chosen.get(2 * q, []), c, pieces), _extreme(box, 1, chosen.get(2 * q + 1, []), c, pieces)))
    return results


def _extreme(box: Box, pick: int, rows: list[int], c: _Candidates, pieces: _Pieces) -> Extreme:
    """The best curve candidate, replaced by the best face one only if lower by more than FACE_MARGIN."""
    curve = [r for r in rows if pieces.dim[c.piece[r]] == 1]
    faces = [r for r in rows if pieces.dim[c.piece[r]] == 2]
    best = curve[0] if curve else None
    if faces and (best is None or c.value[faces[0]] < c.value[best] - FACE_MARGIN * max(1.0, abs(c.value[best]))):
        best = faces[0]
    sign = 1.0 if pick == 0 else -1.0
    if best is None or not np.isfinite(c.value[best]):
        return Extreme(sign * np.inf, (np.nan, np.nan, np.nan), "")
    point = pieces.points(c.piece[[best]], c.u[[best]])[:, 0]
    where = (float(point[0]), float(point[1]), float(point[2]))
    return Extreme(float(sign * c.value[best]), where, _kind(int(pieces.kind[c.piece[best]]), where, box))


def _kind(kind: int, where: Point, box: Box) -> str:
    """The piece's kind inside; at the end of a curve, Q- or Q+ (all coordinates at one limit) or vertex."""
    name = PIECES[kind][1]
    if _DIM[kind] == 2:
        return name
    x = np.array(where)
    tol = 1e-7 * (box.hi - box.lo)
    if np.all(np.abs(x - box.lo) <= tol):
        return "Q-"
    if np.all(np.abs(x - box.hi) <= tol):
        return "Q+"
    active = int(np.sum((np.abs(x - box.lo) <= tol) | (np.abs(x - box.hi) <= tol)))
    active += box.rho_sum_max is not None and abs(x.sum() - box.rho_sum_max) <= 3 * tol
    return "vertex" if active >= 3 else name


def extreme(box: Box, index: str, pick: str) -> Extreme:
    """The minimum (pick="min") of the index's lower part or the maximum (pick="max") of its upper part over the box."""
    return search([(box, index)])[0][PICKS.index(pick)]

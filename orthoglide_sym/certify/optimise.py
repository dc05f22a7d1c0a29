"""Rigorous global extremes over a domain by branch and bound on Taylor-model enclosures.

The quantity is q(x) = prod_i lambda_max(A_i(x)) for symmetric matrix functions A_i of the
coordinates (one or two of them; a 1 x 1 matrix is a scalar), maximised or minimised over a
`Domain` (a box, optionally cut by a linear constraint, optionally symmetric). The result is an
enclosure [lower, upper] of the global extreme, certified:

* the attained side comes from points: at an exact rational point x of the domain, a ball
  contains q(x) (Sylvester and Rayleigh bounds on the point matrices, or, on the Q-axis, the
  closed-form spectrum of the derivations), so the extreme is at least (at most) that value;
* the other side comes from boxes: every box of a subdivision covering the domain's
  fundamental region gets a bound of q over it, and the global extreme lies within the
  worst of them. For a maximum, with the Taylor model A(c + d) = A(c) + sum G_k d_k + E(d):
      lambda_max(A(c + d)) <= lambda_max(A(c) + sum G_k d_k) + ||E||_F     (Weyl)
  and lambda_max of the affine family is convex in d, so its maximum over the box (or over
  the box cut by the constraint, a polytope) is at a vertex: the bound is the largest
  Sylvester bound over the vertices plus ||E||_F, exact to second order. For a minimum the
  Rayleigh quotient at an approximate eigenvector of A(c) gives an affine lower bound of
  lambda_max, minimised at a vertex.
* monotonicity: on a box touching a face of the domain, if d chi / d x_k (chi(x, s) =
  det(s I - A(x)), Jacobi's formula with the derivative of A over the box by arb_series and s
  over an enclosure of lambda_max on the box) has a fixed sign, lambda_max is simple there and
  strictly monotone in x_k: the box reduces to its face (a box not touching that face is
  dropped, its extreme being on a face shared with a neighbour). A box reduced in every
  coordinate is a vertex, where the extreme is attained exactly ("expand from the vertex").

Branch and bound proceeds best first, splitting the widest coordinate, until the enclosure is
narrow enough or the box budget is spent (then the enclosure is still rigorous, only wider,
and `complete` is False). The boxes left that may hold the extreme are reported with their
hull. Coordinates may be a chart of the physical ones (rho = 1/u for joint boxes keeps the
Taylor models tight near small rho); points and boxes are reported in physical coordinates.
"""

from __future__ import annotations

import heapq
import itertools
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from .balls import exact_ball, load_flint, precision
from .boxes import Box, Domain, hull
from .matrices import MatrixFunction, TaylorMatrix, at_point, derivatives, taylor_model
from .spectra import largest_lower, largest_upper
from .taylor import Undefined

PREC = 128  # bits: point matrices near a double eigenvalue need the headroom (Sylvester on s I - A)
MONOTONE_WIDTH = Fraction(1, 16)  # monotonicity is tried on face boxes at most this wide (relative to the domain)
SETTLE_BOXES = 400  # extra boxes spent proving that an extreme found at a corner of the domain is attained there exactly


@dataclass(frozen=True)
class Chart:
    """Model coordinates y of the physical x: the identity, or x = 1/y ("reciprocal", per coordinate)."""

    kind: str = "identity"

    def point(self, y: Sequence[Fraction]) -> tuple[Fraction, ...]:
        return tuple(y) if self.kind == "identity" else tuple(1 / v for v in y)

    def model(self, x: Sequence[Fraction]) -> tuple[Fraction, ...]:
        """The model coordinates of the physical point x (both charts are involutions)."""
        return self.point(x)

    def box(self, y: Box) -> Box:
        """The physical box of the model box y (exact: the chart is monotone per coordinate)."""
        if self.kind == "identity":
            return y
        return Box(tuple((1 / hi, 1 / lo) for lo, hi in y.bounds))


@dataclass(frozen=True)
class Problem:
    """Extremes of prod_i lambda_max(factors[i](y)) over `domain`, all in model coordinates y = chart^-1(x).

    `closed_form`, if given, returns for a physical point on the Q-axis the balls of lambda_max of each
    factor from the derivations' closed forms (or None off the axis); they are intersected with the
    point-matrix bounds, which must agree.
    """

    domain: Domain
    factors: tuple[MatrixFunction, ...]
    chart: Chart = Chart()
    initial: tuple[Box, ...] = ()
    closed_form: Callable[[tuple[Fraction, ...]], tuple[Any, ...] | None] | None = None
    # for boxes where a Taylor model is undefined: a ball matrix containing factor i over the part of the box in the
    # function's domain, or None when that part is empty (then the box is dropped); without it such boxes are split
    fallback: Callable[[int, Box], Sequence[Sequence[Any]] | None] | None = None
    anchor: tuple[Fraction, ...] | None = None  # a point of the domain evaluated first (the isotropic point)
    # physical points from a sampling search, evaluated first (rigorously) when they are in the domain: they only speed the
    # search up (an attained value is a bound however it was found); sorted into the fundamental region of the symmetry
    hints: tuple[tuple[Fraction, ...], ...] = ()
    floor: Fraction | None = None  # a proved lower bound of the quantity everywhere (used when minimising)


@dataclass
class Extreme:
    """A certified enclosure of a global extreme of q (see the module docstring), physical coordinates."""

    pick: str
    lower: Any  # arb ball: its lower end bounds the extreme below
    upper: Any  # arb ball: its upper end bounds it above
    where: tuple[Fraction, ...] | None  # an exact point where q is within [lower, upper]: the best one found
    candidates: list[Box]  # the boxes that may still hold the extreme (the rest of the domain is proved worse)
    complete: bool  # did the enclosure reach the requested width?
    boxes: int = 0  # boxes evaluated
    reduced: int = 0  # boxes reduced to a face (or dropped) by monotonicity
    undefined: int = 0  # boxes where the enclosures were not defined (split further)
    seconds: float = 0.0
    attained_at_vertex: bool = False  # the extreme is attained exactly at `where` (every other box is strictly worse)

    def box(self) -> Box | None:
        return hull(self.candidates) if self.candidates else None


@dataclass(order=True)
class _Entry:
    key: float
    order: int
    box: Box = field(compare=False)
    bound: Any = field(compare=False)


class _Search:
    def __init__(self, problem: Problem, maximise: bool, goal: Callable[[Any, Any], bool], max_boxes: int) -> None:
        self.problem, self.maximise, self.goal, self.max_boxes = problem, maximise, goal, max_boxes
        self.flint = load_flint()
        self.sign = 1 if maximise else -1
        self.best: Any = None  # the best attained value so far (as a ball of q; compared by sign)
        self.where: tuple[Fraction, ...] | None = None
        self.heap: list[_Entry] = []
        self.order = itertools.count()
        self.stats = {"boxes": 0, "reduced": 0, "undefined": 0}
        self.widths = [hi - lo for lo, hi in problem.domain.box.bounds]
        self.size = 0  # the matrices' size, known after the first evaluation

    # ------------------------------------------------------------ values at points

    def value_at(self, y: tuple[Fraction, ...]) -> Any | None:
        """A ball containing q at the model point y (None where undefined)."""
        values = []
        closed = self.problem.closed_form(self.problem.chart.point(y)) if self.problem.closed_form else None
        for i, f in enumerate(self.problem.factors):
            a = at_point(f, y)
            if a is None:
                return None
            self.size = len(a)
            lo, hi = largest_lower(a), largest_upper(a)
            if not hi.is_finite():
                return None
            v = self.flint.arb(lo.lower()).union(hi)
            if closed is not None:
                exact = closed[i]
                if not v.overlaps(exact):
                    raise ArithmeticError(f"closed-form spectrum {exact} disagrees with the point matrix {v} at {y}")
                v = v.intersection(exact)
            values.append(v)
        out = values[0]
        for v in values[1:]:
            out = out * v
        return out

    def offer(self, y: tuple[Fraction, ...]) -> Any | None:
        """Evaluate q at the feasible point y and keep it if it is the best so far."""
        v = self.value_at(y)
        if v is not None and (self.best is None or self._score(v) > self._score(self.best)):
            self.best, self.where = v, y
        return v

    def _score(self, v: Any) -> Any:
        """The certain part of an attained value, oriented so that larger is better."""
        return self.flint.arb(v.lower()) if self.maximise else -self.flint.arb(v.upper())

    # ------------------------------------------------------------ bounds over boxes

    def bound(self, box: Box) -> tuple[Any, tuple[Fraction, ...] | None]:
        """(an oriented upper bound of sign * q over box ∩ domain, the vertex where the affine bound is worst);
        the bound is None when the box holds no point of the domain, +inf when nothing could be bounded."""
        domain = self.problem.domain
        vertices = domain.vertices(box)
        if not vertices:
            return None, None
        centre = box.centre()
        total = self.flint.arb(1)
        worst: tuple[Fraction, ...] | None = None
        for i, f in enumerate(self.problem.factors):
            try:
                model = taylor_model(f, box)
            except Undefined:
                self.stats["undefined"] += 1
                if self.problem.fallback is None:
                    return self.flint.arb("inf"), None
                enclosure = self.problem.fallback(i, box)
                if enclosure is None:
                    return None, None
                if not all(e.is_finite() for row in enclosure for e in row):
                    return (self.flint.arb("inf") if self.maximise else self._floor()), None
                value = largest_upper(enclosure) if self.maximise else _nonnegative(largest_lower(enclosure))
                if not value.is_finite():
                    return self.flint.arb("inf"), None
                total = total * value
                continue
            value, vertex = (self._largest_over(model, vertices, centre) if self.maximise else self._smallest_over(model, vertices, centre))
            if not value.is_finite():
                return self.flint.arb("inf"), None
            total = total * value
            worst = worst or vertex
        if self.maximise:
            return total, worst
        floor = self._floor()
        return (-total if -total < floor else floor), worst

    def _floor(self) -> Any:
        """The oriented bound when minimising knows nothing but the quantity's floor (0, or the problem's)."""
        floor = self.problem.floor
        return -(exact_ball(floor) if floor is not None else self.flint.arb(0))

    def _largest_over(self, model: TaylorMatrix, vertices: list[tuple[Fraction, ...]], centre: tuple[Fraction, ...]) -> tuple[Any, tuple[Fraction, ...]]:
        """An upper bound of lambda_max over the box: the worst vertex of the affine family, plus ||E||_F."""
        best, where = None, vertices[0]
        for v in vertices:
            s = largest_upper(model.linear([a - c for a, c in zip(v, centre)]))
            if best is None or s > best:
                best, where = s, v
        return best + model.error_norm(), where

    def _smallest_over(self, model: TaylorMatrix, vertices: list[tuple[Fraction, ...]], centre: tuple[Fraction, ...]) -> tuple[Any, tuple[Fraction, ...]]:
        """A lower bound (>= 0) of lambda_max over the box: an affine Rayleigh bound at its worst vertex, minus ||E||_F."""
        import numpy as np

        mid = np.array([[float(e.mid()) for e in row] for row in model.centre])
        if not np.all(np.isfinite(mid)):
            return self.flint.arb(0), vertices[0]
        _, vectors = np.linalg.eigh(mid)
        u = [self.flint.arb(float(x)) for x in vectors[:, -1]]
        n = len(u)
        norm = sum((x * x for x in u), self.flint.arb(0))
        best, where = None, vertices[0]
        for v in vertices:
            a = model.linear([p - c for p, c in zip(v, centre)])
            r = sum((u[i] * a[i][j] * u[j] for i in range(n) for j in range(n)), self.flint.arb(0)) / norm
            if best is None or r < best:
                best, where = r, v
        return _nonnegative(best - model.error_norm()), where

    # ------------------------------------------------------------ monotonicity

    def monotone(self, box: Box, bound: Any) -> Box | None:
        """The box reduced by monotonicity (a face, or None when it can be dropped); the box itself if nothing is proved."""
        problem, domain = self.problem, self.problem.domain
        if len(problem.factors) != 1 or self.size > 3:  # Jacobi's formula by cofactors: matrices up to 3 x 3
            return box
        f = problem.factors[0]
        free = [k for k in box.free() if box.width(k) <= MONOTONE_WIDTH * self.widths[k]]
        touching = [k for k in free if box.bounds[k][0] == domain.box.bounds[k][0] or box.bounds[k][1] == domain.box.bounds[k][1]]
        if not touching:
            return box
        try:
            model = taylor_model(f, box)
        except Undefined:
            return box
        d = derivatives(f, box)
        if d is None:
            return box
        # lambda_max over the box lies in [affine Rayleigh lower bound, the box's upper bound]
        low, _ = self._smallest_over(model, domain.vertices(box), box.centre())
        high = bound if self.maximise else None
        if high is None:
            high, _ = self._largest_over(model, domain.vertices(box), box.centre())
        if not high.is_finite():
            return box
        lam = self.flint.arb(low.lower()).union(self.flint.arb(high.upper()))
        enclosure = model.enclosure()
        n = len(enclosure)
        s = [[(lam if i == j else 0) - enclosure[i][j] for j in range(n)] for i in range(n)]
        adjugate = _adjugate(s)
        out = box
        for k in touching:
            dchi = -sum((adjugate[i][j] * d[k][j][i] for i in range(n) for j in range(n)), self.flint.arb(0))
            if dchi > 0:
                decreasing = True  # lambda_max strictly decreasing in x_k on the box
            elif dchi < 0:
                decreasing = False
            else:
                continue
            upper = decreasing != self.maximise  # the face where the extreme sought lies
            lo, hi = box.bounds[k]
            on_boundary = (hi == domain.box.bounds[k][1]) if upper else (lo == domain.box.bounds[k][0])
            cut = domain.cut
            if upper and cut is not None and k in cut.axes and not domain.inside_cut(box):
                continue  # moving up may leave the cut: the extreme can be on the cut plane
            self.stats["reduced"] += 1
            if not on_boundary:
                return None  # the extreme over the box is on an inner face, shared with a neighbour
            out = out.face(k, upper)
        return out

    # ------------------------------------------------------------ the search

    def push(self, box: Box) -> None:
        domain = self.problem.domain
        if not domain.meets(box):
            return
        box = domain.contract(box)
        self.stats["boxes"] += 1
        bound, vertex = self.bound(box)
        if bound is None:
            return
        centre = box.centre()
        if vertex is not None:
            self.offer(vertex)
        elif domain.cut is None or domain.cut.value(centre) <= domain.cut.limit:
            self.offer(centre)
        if self.best is not None and bound.is_finite() and bound < self._score(self.best):
            return
        if bound.is_finite() and box.free() and self.best is not None:
            reduced = self.monotone(box, bound if self.maximise else None)
            if reduced is None:
                return
            if reduced is not box:
                if not domain.meets(reduced):
                    return
                bound, vertex = self.bound(reduced)
                if bound is None:
                    return
                if vertex is not None:
                    self.offer(vertex)
                box = reduced
        key = float(bound.upper()) if bound.is_finite() else float("inf")
        heapq.heappush(self.heap, _Entry(-key, next(self.order), box, bound))

    def _feasible(self, y: tuple[Fraction, ...]) -> tuple[Fraction, ...] | None:
        """y moved into the fundamental region (its symmetric axes sorted), or None if it is not in the domain."""
        domain = self.problem.domain
        if domain.symmetric:
            values = sorted(y[k] for k in domain.symmetric)
            z = list(y)
            for k, v in zip(sorted(domain.symmetric), values):
                z[k] = v
            y = tuple(z)
        inside = domain.box.contains(y) and (domain.cut is None or domain.cut.value(y) <= domain.cut.limit)
        return y if inside else None

    def top(self) -> Any:
        return self.heap[0].bound if self.heap else -self.flint.arb("inf")

    def run(self, initial: Sequence[Box]) -> bool:
        """Best-first branch and bound until the goal is met (True) or the budget is spent (False). When the best
        point is a corner of the domain, refining goes on (SETTLE_BOXES more boxes at most) until the extreme is
        proved to be attained there exactly, a box reduced by monotonicity to that corner topping the heap."""
        if self.problem.anchor is not None:
            self.offer(self.problem.anchor)
        for hint in self.problem.hints:
            y = self._feasible(self.problem.chart.model(hint))
            if y is not None:
                self.offer(y)
        for b in initial:
            if self.stats["boxes"] < self.max_boxes:
                self.push(b)
            elif self.problem.domain.meets(b):  # over budget: the box stays in, unbounded (the enclosure is rigorous, and wide)
                heapq.heappush(self.heap, _Entry(-float("inf"), next(self.order), b, self.flint.arb("inf")))
        if not self._refine(lambda entry: self.best is not None and entry.bound.is_finite() and self.goal(self._score(self.best), entry.bound),
                            self.max_boxes):
            return False
        corner = self.where is not None and all(v in bounds for v, bounds in zip(self.where, self.problem.domain.box.bounds))
        if corner and len(self.problem.factors) == 1 and self.size <= 3:  # monotonicity, which settles corners, applies
            self._refine(lambda entry: not entry.box.free(), self.stats["boxes"] + SETTLE_BOXES)
        return True

    def _refine(self, done: Callable[[_Entry], bool], budget: int) -> bool:
        while self.heap:
            entry = self.heap[0]
            if done(entry):
                return True
            if self.stats["boxes"] >= budget:
                return False
            box = entry.box
            free = box.free()
            if not free:  # a point: its bound is exact
                return self.best is not None and entry.bound.is_finite() and self.goal(self._score(self.best), entry.bound)
            heapq.heappop(self.heap)
            k = max(free, key=lambda i: box.width(i) / self.widths[i])
            for half in box.split(k):
                self.push(half)
        return self.best is not None


def _nonnegative(x: Any) -> Any:
    """max(x, 0) for a lower bound of a non-negative quantity: the ball's lower end, clipped."""
    flint = load_flint()
    low = flint.arb(x.lower())
    return low if low > 0 else flint.arb(0)


def _adjugate(a: list[list[Any]]) -> list[list[Any]]:
    """The adjugate of a 1 x 1, 2 x 2 or 3 x 3 matrix (cofactors, transposed)."""
    n = len(a)
    if n == 1:
        return [[a[0][0] * 0 + 1]]
    if n == 2:
        return [[a[1][1], -a[0][1]], [-a[1][0], a[0][0]]]
    out = [[a[0][0] * 0 for _ in range(3)] for _ in range(3)]
    for i in range(3):
        for j in range(3):
            r0, r1 = [r for r in range(3) if r != j]
            c0, c1 = [c for c in range(3) if c != i]
            minor = a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0]
            out[i][j] = minor if (i + j) % 2 == 0 else -minor
    return out


def extreme(problem: Problem, maximise: bool, goal: Callable[[Any, Any], bool], max_boxes: int) -> Extreme:
    """The certified global maximum (or minimum) of the problem's quantity; `goal(attained, bound)` says when the
    enclosure is narrow enough (both oriented: larger is better, bound >= attained)."""
    start = time.perf_counter()
    with precision(PREC):
        search = _Search(problem, maximise, goal, max_boxes)
        initial = problem.initial or (problem.domain.box,)
        complete = search.run(initial)
        flint = search.flint
        if search.best is None:
            raise ArithmeticError("no point of the domain could be evaluated")
        attained = search._score(search.best)
        bound = search.top()
        if not search.heap:
            bound = attained
        candidates = [e.box for e in search.heap if not e.bound.is_finite() or not e.bound < attained]
        vertex = bool(search.heap) and all(not e.box.free() for e in search.heap if not e.bound < attained)
        chart = problem.chart
        if maximise:
            lower, upper = flint.arb(search.best.lower()), bound
        else:
            lower, upper = -bound, flint.arb(search.best.upper())
        return Extreme(
            pick="max" if maximise else "min",
            lower=lower,
            upper=upper,
            where=chart.point(search.where) if search.where is not None else None,
            candidates=[chart.box(b) for b in candidates],
            complete=complete,
            boxes=search.stats["boxes"],
            reduced=search.stats["reduced"],
            undefined=search.stats["undefined"],
            seconds=time.perf_counter() - start,
            attained_at_vertex=vertex and len(candidates) == 1,
        )

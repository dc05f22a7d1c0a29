"""Exact rational boxes and the domains the proofs cover.

A `Box` is a product of closed intervals [lo_k, hi_k] with Fraction end points (lo_k = hi_k is
allowed: the box is then a face, an edge or a point in that coordinate). Splitting a box at a
rational point gives two boxes whose union is the box, so a proof over every leaf of a
subdivision is a proof over the box; nothing here rounds.

A `Domain` is a box, optionally cut by a linear constraint sum_{k in axes} x_k <= limit (the software
limit rho_x + rho_y + rho_z <= rho_sum_max of Section 6) and optionally symmetric under permutations of
some coordinates (the axes x, y, z of the Orthoglide: M(P x) = P M(x) P^T), in which case only the
boxes meeting the fundamental region x_a <= x_b <= x_c need to be covered. Any number of
coordinates works: (rho_x, rho_y, rho_z), (p_x, p_y, p_z), or (mu, t_x, t_y, t_z).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from .balls import ball

Interval = tuple[Fraction, Fraction]
DIMENSION = 3  # the Orthoglide's axes x, y, z
ISOTROPIC_JOINTS = (Fraction(1),) * DIMENSION  # rho = (L, L, L), L = 1: the isotropic point of Section 3.1


def cube(lo: Fraction, hi: Fraction) -> Box:
    """The box [lo, hi]^3."""
    return Box(((lo, hi),) * DIMENSION)


@dataclass(frozen=True)
class Box:
    """The product of the closed intervals `bounds`, exact rationals, lo <= hi in each coordinate."""

    bounds: tuple[Interval, ...]

    def __post_init__(self) -> None:
        if not all(lo <= hi for lo, hi in self.bounds):
            raise ValueError(f"a box needs lo <= hi in every coordinate, got {self.bounds}")

    @staticmethod
    def of(bounds: Sequence[tuple[Any, Any]]) -> Box:
        return Box(tuple((Fraction(lo), Fraction(hi)) for lo, hi in bounds))

    @property
    def dimension(self) -> int:
        return len(self.bounds)

    def centre(self) -> tuple[Fraction, ...]:
        return tuple((lo + hi) / 2 for lo, hi in self.bounds)

    def half_widths(self) -> tuple[Fraction, ...]:
        return tuple((hi - lo) / 2 for lo, hi in self.bounds)

    def free(self) -> tuple[int, ...]:
        """The coordinates in which the box has a positive width."""
        return tuple(k for k, (lo, hi) in enumerate(self.bounds) if lo < hi)

    def balls(self) -> tuple[Any, ...]:
        """One arb ball per coordinate, each containing its interval."""
        return tuple(ball(lo, hi) for lo, hi in self.bounds)

    def corners(self) -> Iterator[tuple[Fraction, ...]]:
        """The corners (2^free of them)."""
        return (tuple(c) for c in itertools.product(*({lo, hi} for lo, hi in self.bounds)))

    def contains(self, point: Sequence[Fraction]) -> bool:
        return all(lo <= v <= hi for (lo, hi), v in zip(self.bounds, point))

    def split(self, k: int, at: Fraction | None = None) -> tuple[Box, Box]:
        """The two halves of the box cut at x_k = at (default: the midpoint)."""
        lo, hi = self.bounds[k]
        at = (lo + hi) / 2 if at is None else at
        if not lo < at < hi:
            raise ValueError(f"cut {at} not inside ({lo}, {hi})")
        return self.with_interval(k, (lo, at)), self.with_interval(k, (at, hi))

    def with_interval(self, k: int, interval: Interval) -> Box:
        return Box(self.bounds[:k] + (interval,) + self.bounds[k + 1 :])

    def face(self, k: int, upper: bool) -> Box:
        """The face x_k = hi_k (upper) or lo_k."""
        v = self.bounds[k][1 if upper else 0]
        return self.with_interval(k, (v, v))

    def width(self, k: int) -> Fraction:
        lo, hi = self.bounds[k]
        return hi - lo

    def as_strings(self) -> list[list[str]]:
        """[[lo, hi], ...] as exact rational strings (for certificates)."""
        return [[str(lo), str(hi)] for lo, hi in self.bounds]


def hull(boxes: Sequence[Box]) -> Box:
    """The smallest box containing all of `boxes`."""
    n = boxes[0].dimension
    return Box(tuple((min(b.bounds[k][0] for b in boxes), max(b.bounds[k][1] for b in boxes)) for k in range(n)))


def grid(box: Box, cuts: Sequence[Sequence[Fraction]]) -> list[Box]:
    """The boxes of the grid whose coordinate k is cut at the (sorted, interior) points cuts[k]."""
    edges = [[lo, *sorted(c for c in set(cut) if lo < c < hi), hi] for (lo, hi), cut in zip(box.bounds, cuts)]
    return [Box(tuple(zip(cell_lo, cell_hi))) for cell_lo, cell_hi in _cells(edges)]


def _cells(edges: list[list[Fraction]]) -> Iterator[tuple[tuple[Fraction, ...], tuple[Fraction, ...]]]:
    for index in itertools.product(*(range(len(e) - 1) for e in edges)):
        yield tuple(e[i] for e, i in zip(edges, index)), tuple(e[i + 1] for e, i in zip(edges, index))


@dataclass(frozen=True)
class Cut:
    """The half-space sum_{k in axes} x_k <= limit."""

    axes: tuple[int, ...]
    limit: Fraction

    def value(self, point: Sequence[Fraction]) -> Fraction:
        return sum((point[k] for k in self.axes), Fraction(0))

    def low(self, box: Box) -> Fraction:
        return sum((box.bounds[k][0] for k in self.axes), Fraction(0))

    def high(self, box: Box) -> Fraction:
        return sum((box.bounds[k][1] for k in self.axes), Fraction(0))


@dataclass(frozen=True)
class Domain:
    """A box, cut by `cut` if given, symmetric under the permutations of `symmetric` (coordinate indices)."""

    box: Box
    cut: Cut | None = None
    symmetric: tuple[int, ...] = ()

    def meets(self, box: Box) -> bool:
        """Does the box meet the domain's fundamental region (the cut and the ordering of the symmetric axes)?"""
        if self.cut is not None and self.cut.low(box) > self.cut.limit:
            return False
        if self.symmetric:
            x = box.bounds[self.symmetric[0]][0]
            for k in self.symmetric[1:]:
                lo, hi = box.bounds[k]
                x = max(x, lo)
                if x > hi:
                    return False
        return True

    def contract(self, box: Box) -> Box:
        """The smallest box holding box ∩ cut: each coordinate of the cut is at most limit - the others' lower ends."""
        cut = self.cut
        if cut is None or self.inside_cut(box):
            return box
        low = cut.low(box)
        bounds = list(box.bounds)
        for k in cut.axes:
            lo, hi = bounds[k]
            bounds[k] = (lo, max(lo, min(hi, cut.limit - (low - lo))))
        return Box(tuple(bounds))

    def inside_cut(self, box: Box) -> bool:
        """Is the whole box on the feasible side of the cut?"""
        return self.cut is None or self.cut.high(box) <= self.cut.limit

    def vertices(self, box: Box) -> list[tuple[Fraction, ...]]:
        """The vertices of box intersected with the cut: feasible corners, and the points where the cut plane
        crosses the box's edges. The maximum of a convex function over that set is attained at one of them."""
        corners = list(dict.fromkeys(box.corners()))
        if self.cut is None:
            return corners
        cut = self.cut
        feasible = [c for c in corners if cut.value(c) <= cut.limit]
        crossings = []
        for k in box.free():
            if k not in cut.axes:
                continue
            lo, hi = box.bounds[k]
            for c in corners:
                if c[k] != lo:
                    continue
                other = c[:k] + (hi,) + c[k + 1 :]
                if cut.value(c) < cut.limit < cut.value(other):
                    v = c[k] + (cut.limit - cut.value(c))
                    crossings.append(c[:k] + (v,) + c[k + 1 :])
        return list(dict.fromkeys(feasible + crossings))

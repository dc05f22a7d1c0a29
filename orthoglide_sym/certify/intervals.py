"""Interval arithmetic with exact end points, for wide boxes where midpoint-radius balls lose the sign.

An arb ball is a midpoint and a radius; over a wide range of positive numbers (say rho in
[1e-6, 1.1]) products and quotients of such balls hold 0 and the proof is lost, though each
operation is monotone there. An `Interval` keeps [lo, hi] as two exact dyadic end points, each
operation computing its end points in ball arithmetic and keeping the outer ends: +, -, *, /,
integer powers and .sqrt(), the operations of the generated code, so that the generated functions
evaluated on Intervals enclose their range over a box. Division by an interval holding 0 and the
square root of negative values raise `Undefined`.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import Any

from .balls import exact_ball, load_flint
from .taylor import Undefined


def _low(x: Any) -> Any:
    return load_flint().arb(x.lower())


def _high(x: Any) -> Any:
    return load_flint().arb(x.upper())


class Interval:
    """[lo, hi] with exact arb end points (see the module docstring)."""

    __slots__ = ("lo", "hi")

    def __init__(self, lo: Any, hi: Any) -> None:
        self.lo, self.hi = lo, hi

    @staticmethod
    def of(x: Any) -> Interval:
        if isinstance(x, Interval):
            return x
        flint = load_flint()
        b = exact_ball(x) if isinstance(x, Fraction) else x if isinstance(x, flint.arb) else flint.arb(x)
        return Interval(_low(b), _high(b))

    def ball(self) -> Any:
        """A ball containing the interval (midpoint-radius: wider than the interval when it spans orders of magnitude)."""
        return self.lo.union(self.hi)

    def positive(self) -> bool:
        return bool(self.lo > 0)

    def negative(self) -> bool:
        return bool(self.hi < 0)

    def __add__(self, other: Any) -> Interval:
        o = Interval.of(other)
        return Interval(_low(self.lo + o.lo), _high(self.hi + o.hi))

    __radd__ = __add__

    def __neg__(self) -> Interval:
        return Interval(-self.hi, -self.lo)

    def __sub__(self, other: Any) -> Interval:
        return self.__add__(Interval.of(other).__neg__())

    def __rsub__(self, other: Any) -> Interval:
        return self.__neg__().__add__(other)

    def __mul__(self, other: Any) -> Interval:
        o = Interval.of(other)
        products = [a * b for a in (self.lo, self.hi) for b in (o.lo, o.hi)]
        lo, hi = products[0], products[0]
        for p in products[1:]:
            lo, hi = lo.min(p), hi.max(p)
        return Interval(_low(lo), _high(hi))

    __rmul__ = __mul__

    def inverse(self) -> Interval:
        if not (self.lo > 0 or self.hi < 0):
            raise Undefined("division by an interval holding 0")
        return Interval(_low(1 / self.hi), _high(1 / self.lo))

    def __truediv__(self, other: Any) -> Interval:
        return self.__mul__(Interval.of(other).inverse())

    def __rtruediv__(self, other: Any) -> Interval:
        return self.inverse().__mul__(other)

    def sqrt(self) -> Interval:
        if not self.lo >= 0:
            raise Undefined("sqrt of an interval holding negative values")
        return Interval(_low(self.lo.sqrt()), _high(self.hi.sqrt()))

    def __pow__(self, k: int) -> Interval:
        if not isinstance(k, int):
            return NotImplemented
        if k < 0:
            return self.__pow__(-k).inverse()
        out = Interval.of(load_flint().arb(1))
        for _ in range(k):
            out = out.__mul__(self)
        return out


def intervals(bounds: Sequence[tuple[Fraction, Fraction]]) -> list[Interval]:
    """One Interval per coordinate of a box."""
    return [Interval(_low(exact_ball(lo)), _high(exact_ball(hi))) for lo, hi in bounds]

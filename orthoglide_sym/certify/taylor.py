"""Second-order Taylor models over a box: what the generated arb code computes when fed boxes.

A `Taylor` value over the box c + [-h, h] (free coordinates only) stands for a function f with

    f(c + d) = v + g . d + 1/2 d^T H d + e(d),   |e(d)| <= r   for every |d_k| <= h_k,

where the balls v, g_k, H_kl contain the exact value, gradient and Hessian of f at c and r bounds
the Taylor remainder of order three. The class implements +, -, *, /, integer powers and .sqrt(),
the operations the generated code uses, so `generated.enclosures.gram_from_joints(*variables(box))`
returns the Taylor model of M = J^-1 J^-T over the box: the coefficients by exact (automatic)
differentiation in ball arithmetic, the remainder by the Lagrange form of each operation on the
range of its argument. An operation whose argument's range meets its singularity (1/x at 0,
sqrt at x <= 0) raises `Undefined`: the box must be split, or is not in the function's domain.

Compared with plain ball evaluation over the box (error O(h), blown up by dependency) and with
the first-order mean-value form (error O(h^2) with a constant inflated by every operation), the
quadratic part is exact at the centre, so on the boxes where the bounds are decided the error is
close to the function's true curvature.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from functools import cache
from typing import Any

from .balls import exact_ball, load_flint


class Undefined(ArithmeticError):
    """An operation of the model is not defined on the whole box (1/x with 0 in range, sqrt of x <= 0)."""


@cache
def _pairs(n: int) -> tuple[tuple[int, int], ...]:
    return tuple((i, j) for i in range(n) for j in range(i, n))


def _magnitude(x: Any) -> Any:
    return x.abs_upper()


class Taylor:
    """A second-order Taylor model (see the module docstring). All models of one evaluation share `h`."""

    __slots__ = ("v", "g", "H", "r", "h", "_lin", "_quad")

    def __init__(self, v: Any, g: tuple[Any, ...], H: tuple[Any, ...], r: Any, h: tuple[Any, ...]) -> None:
        self.v, self.g, self.H, self.r, self.h = v, g, H, r, h
        self._lin: Any = None
        self._quad: Any = None

    # ---------------------------------------------------------------- magnitudes over the box

    def lin(self) -> Any:
        """Upper bound of |g . d| over the box."""
        if self._lin is None:
            s = self.r * 0
            for a, hk in zip(self.g, self.h):
                s += _magnitude(a) * hk
            self._lin = s
        return self._lin

    def quad(self) -> Any:
        """Upper bound of |1/2 d^T H d| over the box."""
        if self._quad is None:
            s = self.r * 0
            for (i, j), a in zip(_pairs(len(self.h)), self.H):
                term = _magnitude(a) * self.h[i] * self.h[j]
                s += term if i == j else 2 * term
            self._quad = s / 2
        return self._quad

    def spread(self) -> Any:
        """Upper bound of |f(c + d) - v| over the box."""
        return self.lin() + self.quad() + self.r

    def enclosure(self) -> Any:
        """A ball containing f over the whole box."""
        flint = load_flint()
        return self.v + flint.arb(0, self.spread())

    # ---------------------------------------------------------------- arithmetic

    def _constant(self, c: Any) -> Taylor:
        zero = self.r * 0
        return Taylor(_ball(c), tuple(zero for _ in self.g), tuple(zero for _ in self.H), zero, self.h)

    def __add__(self, other: Any) -> Taylor:
        if not isinstance(other, Taylor):
            return Taylor(self.v + _ball(other), self.g, self.H, self.r, self.h)
        return Taylor(
            self.v + other.v,
            tuple(a + b for a, b in zip(self.g, other.g)),
            tuple(a + b for a, b in zip(self.H, other.H)),
            self.r + other.r,
            self.h,
        )

    __radd__ = __add__

    def __neg__(self) -> Taylor:
        return Taylor(-self.v, tuple(-a for a in self.g), tuple(-a for a in self.H), self.r, self.h)

    def __pos__(self) -> Taylor:
        return self

    def __sub__(self, other: Any) -> Taylor:
        return self.__add__(-other)

    def __rsub__(self, other: Any) -> Taylor:
        return self.__neg__().__add__(other)

    def __mul__(self, other: Any) -> Taylor:
        if not isinstance(other, Taylor):
            c = _ball(other)
            return Taylor(self.v * c, tuple(a * c for a in self.g), tuple(a * c for a in self.H), self.r * _magnitude(c), self.h)
        f0, g0 = self.v, other.v
        gradient = tuple(f0 * b + g0 * a for a, b in zip(self.g, other.g))
        hessian = tuple(
            f0 * hb + g0 * ha + self.g[i] * other.g[j] + self.g[j] * other.g[i] for (i, j), ha, hb in zip(_pairs(len(self.h)), self.H, other.H)
        )
        lf, qf, rf = self.lin(), self.quad(), self.r
        lg, qg, rg = other.lin(), other.quad(), other.r
        # the terms of order three and more of (P_f + e_f)(P_g + e_g)
        rem = lf * qg + qf * lg + qf * qg + (_magnitude(f0) + lf + qf) * rg + (_magnitude(g0) + lg + qg) * rf + rf * rg
        return Taylor(f0 * g0, gradient, hessian, rem, self.h)

    __rmul__ = __mul__

    def _compose(self, p0: Any, p1: Any, p2: Any, third: Any) -> Taylor:
        """phi(f) from phi, phi', phi'' at v and `third` >= sup |phi'''|/6 over the range of f."""
        lin, qr = self.lin(), self.quad() + self.r
        delta = lin + qr
        gradient = tuple(p1 * a for a in self.g)
        hessian = tuple(p1 * ha + p2 * self.g[i] * self.g[j] for (i, j), ha in zip(_pairs(len(self.h)), self.H))
        rem = _magnitude(p1) * self.r + _magnitude(p2) * qr * (2 * lin + qr) / 2 + third * delta * delta * delta
        return Taylor(p0, gradient, hessian, rem, self.h)

    def _range_magnitude(self) -> Any:
        """The smallest |f| over the box (as an exact ball), or Undefined if the range meets 0."""
        flint = load_flint()
        spread = self.spread()
        lo, hi = flint.arb((self.v - spread).lower()), flint.arb((self.v + spread).upper())
        if lo > 0:
            return lo
        if hi < 0:
            return -hi
        raise Undefined("the range of a denominator or radicand meets 0 on the box")

    def inverse(self) -> Taylor:
        m = self._range_magnitude()
        i = 1 / self.v
        return self._compose(i, -i * i, 2 * i * i * i, 1 / (m * m * m * m))

    def __truediv__(self, other: Any) -> Taylor:
        if not isinstance(other, Taylor):
            return self.__mul__(1 / _ball(other))
        return self.__mul__(other.inverse())

    def __rtruediv__(self, other: Any) -> Taylor:
        return self.inverse().__mul__(other)

    def sqrt(self) -> Taylor:
        m = self._range_magnitude()
        if not self.v > 0:
            raise Undefined("sqrt of a range holding negative values")
        s = self.v.sqrt()
        return self._compose(s, 1 / (2 * s), -1 / (4 * s * self.v), 1 / (16 * m * m * m.sqrt()))

    def __pow__(self, k: int) -> Taylor:
        if not isinstance(k, int):
            return NotImplemented
        if k < 0:
            return self.__pow__(-k).inverse()
        if k == 0:
            return self._constant(1)
        out = self
        for _ in range(k - 1):
            out = out * self
        return out


def _ball(x: Any) -> Any:
    flint = load_flint()
    if isinstance(x, flint.arb):
        return x
    if isinstance(x, Fraction):
        return exact_ball(x)
    return flint.arb(x)


def variables(centre: Sequence[Fraction], half_widths: Sequence[Fraction]) -> list[Any]:
    """The coordinates of the box c + [-h, h] as Taylor models over its free coordinates; a coordinate of
    width 0 is an exact ball (the box is a face, an edge or a point there)."""
    flint = load_flint()
    free = [k for k, hk in enumerate(half_widths) if hk]
    h = tuple(exact_ball(half_widths[k]) for k in free)
    zero, one = flint.arb(0), flint.arb(1)
    n = len(free)
    hessian = tuple(zero for _ in _pairs(n))
    out: list[Any] = []
    for k, c in enumerate(centre):
        if k in free:
            i = free.index(k)
            out.append(Taylor(exact_ball(c), tuple(one if j == i else zero for j in range(n)), hessian, zero, h))
        else:
            out.append(exact_ball(c))
    return out

"""Second-order Taylor models over a box, with arb coefficients, and forward-mode gradients of them.

A `TaylorModel` of f over the box x = c + r u, u in [-1, 1]^n, is a quadratic polynomial in u with ball
coefficients and a remainder bound R such that for every u in the box

    f(c + r u) in  c0 + sum_j c1_j u_j + sum_{j <= k} c2_jk u_j u_k + [-R, R].

The polynomial keeps the first- and second-order dependence on every variable exactly (ball arithmetic
on the coefficients), so the overestimation of plain interval evaluation (the same variable treated as
independent each time it occurs) is pushed into R, which shrinks like the cube of the box width. This is
the Taylor-model arithmetic of Berz and Makino at order 2:

* sums are exact; a product keeps the terms of degree <= 2 and bounds the others by the sums of the
  coefficient magnitudes (|u_j| <= 1);
* 1/x and sqrt(x) expand around the constant coefficient a: g(a + h) = g(a) + g'(a) h + g''(a)/2 h^2 + R3,
  |R3| <= max |g'''| / 6 |h|^3 with g''' enclosed over a + [-|h|, |h|] (an error when that leaves the domain).

`Gradient` carries a value and its partial derivatives through the same operations (the product,
quotient and chain rules), on any of arb balls, arb series or Taylor models: with Taylor-model entries
it gives models of the derivatives over the whole box, from which their ranges follow.

Everything here is generic: the functions evaluated are the generated ones (`generated/propositions.py`),
which use only +, -, *, /, integer powers and square roots.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from itertools import combinations_with_replacement
from typing import Any

from .balls import load_flint


def _arb(x: Any) -> Any:
    flint = load_flint()
    return x if isinstance(x, flint.arb) else flint.arb(x)


def magnitude(x: Any) -> Any:
    """An upper bound of |x| for a ball (or a number), as a ball."""
    return abs(_arb(x)).upper()


_PAIRS: dict[int, list[tuple[int, int]]] = {}


def pairs(n: int) -> list[tuple[int, int]]:
    """The monomials u_j u_k, j <= k, in the order of `TaylorModel.c2`."""
    if n not in _PAIRS:
        _PAIRS[n] = list(combinations_with_replacement(range(n), 2))
    return _PAIRS[n]


class TaylorModel:
    """f over the box c + r u, u in [-1, 1]^n, as c0 + c1.u + sum c2_jk u_j u_k + [-rem, rem]."""

    __slots__ = ("n", "c0", "c1", "c2", "rem")

    def __init__(self, n: int, c0: Any, c1: list[Any], c2: list[Any], rem: Any) -> None:
        self.n, self.c0, self.c1, self.c2, self.rem = n, c0, c1, c2, rem

    @classmethod
    def constant(cls, n: int, value: Any) -> TaylorModel:
        zero = _arb(0)
        return cls(n, _arb(value), [zero] * n, [zero] * len(pairs(n)), zero)

    @classmethod
    def variable(cls, n: int, j: int, centre: Any, radius: Any) -> TaylorModel:
        """The j-th coordinate c + r u_j of the box."""
        zero = _arb(0)
        c1 = [zero] * n
        c1[j] = _arb(radius)
        return cls(n, _arb(centre), c1, [zero] * len(pairs(n)), zero)

    # ------------------------------------------------------------------ bounds

    def _linear_size(self) -> Any:
        return sum((magnitude(c) for c in self.c1), _arb(0))

    def _quadratic_size(self) -> Any:
        return sum((magnitude(c) for c in self.c2), _arb(0))

    def size(self) -> Any:
        """An upper bound of |f| over the box."""
        return magnitude(self.c0) + self._linear_size() + self._quadratic_size() + self.rem

    def range(self) -> Any:
        """A ball containing f over the box (u_j^2 ranges over [0, 1], u_j u_k over [-1, 1])."""
        flint = load_flint()
        value = self.c0 + sum((flint.arb(0, magnitude(c)) for c in self.c1), _arb(0))
        for (j, k), c in zip(pairs(self.n), self.c2):
            value += c / 2 + flint.arb(0, magnitude(c) / 2) if j == k else flint.arb(0, magnitude(c))
        return value + flint.arb(0, self.rem)

    def at_corner(self, signs: Sequence[int]) -> Any:
        """The affine part c0 + c1.u at the corner u = signs (each +-1)."""
        return self.c0 + sum((s * c for s, c in zip(signs, self.c1)), _arb(0))

    def nonlinear_size(self) -> Any:
        """An upper bound of |f - (c0 + c1.u)| over the box: the quadratic part and the remainder."""
        return self._quadratic_size() + self.rem

    # ------------------------------------------------------------------ arithmetic

    def __add__(self, other: Any) -> TaylorModel:
        if not isinstance(other, TaylorModel):
            return TaylorModel(self.n, self.c0 + other, self.c1, self.c2, self.rem)
        return TaylorModel(
            self.n, self.c0 + other.c0, [x + y for x, y in zip(self.c1, other.c1)], [x + y for x, y in zip(self.c2, other.c2)], self.rem + other.rem
        )

    __radd__ = __add__

    def __neg__(self) -> TaylorModel:
        return TaylorModel(self.n, -self.c0, [-x for x in self.c1], [-x for x in self.c2], self.rem)

    def __sub__(self, other: Any) -> TaylorModel:
        return self.__add__(-other)

    def __rsub__(self, other: Any) -> TaylorModel:
        return self.__neg__().__add__(other)

    def _scaled(self, s: Any) -> TaylorModel:
        return TaylorModel(self.n, self.c0 * s, [x * s for x in self.c1], [x * s for x in self.c2], self.rem * magnitude(s))

    def __mul__(self, other: Any) -> TaylorModel:
        if not isinstance(other, TaylorModel):
            return self._scaled(other)
        a0, a1, a2, b0, b1, b2 = self.c0, self.c1, self.c2, other.c0, other.c1, other.c2
        c1 = [a0 * y + b0 * x for x, y in zip(a1, b1)]
        c2 = []
        for index, (j, k) in enumerate(pairs(self.n)):
            cross = a1[j] * b1[k] + a1[k] * b1[j] if j != k else a1[j] * b1[j]
            c2.append(a0 * b2[index] + b0 * a2[index] + cross)
        la, lb, qa, qb = self._linear_size(), other._linear_size(), self._quadratic_size(), other._quadratic_size()
        dropped = la * qb + qa * lb + qa * qb  # the terms of degree 3 and 4
        pa, pb = magnitude(a0) + la + qa, magnitude(b0) + lb + qb
        return TaylorModel(self.n, a0 * b0, c1, c2, dropped + self.rem * (pb + other.rem) + other.rem * pa)

    __rmul__ = __mul__

    def __pow__(self, exponent: int) -> TaylorModel:
        if not isinstance(exponent, int):
            raise TypeError("Taylor models take integer powers only")
        if exponent < 0:
            return 1 / self**-exponent
        out = TaylorModel.constant(self.n, 1)
        base = self
        while exponent:
            if exponent & 1:
                out = out * base
            exponent >>= 1
            if exponent:
                base = base * base
        return out

    def _compose(self, g0: Any, g1: Any, g2: Any, third: Callable[[Any], Any]) -> TaylorModel:
        """g(self) from g(a), g'(a), g''(a) at a = c0 and `third`, an enclosure of g''' over a ball (not finite: outside the domain)."""
        flint = load_flint()
        h = TaylorModel(self.n, _arb(0), self.c1, self.c2, self.rem)
        spread = h.size()
        g3 = third(self.c0 + flint.arb(0, spread))
        if not g3.is_finite():
            raise ValueError("a Taylor model leaves the domain of 1/x or sqrt(x)")
        out: TaylorModel = h * g1 + (h * h) * (g2 / 2) + g0
        out.rem += magnitude(g3) / 6 * spread**3
        return out

    def sqrt(self) -> TaylorModel:
        a = self.c0
        if not a > 0:
            raise ValueError("the square root of a Taylor model that is not positive")
        root = a.sqrt()

        def third(x: Any) -> Any:
            return 3 / (8 * x * x * x.sqrt()) if x > 0 else _arb("nan")

        return self._compose(root, 1 / (2 * root), -1 / (4 * a * root), third)

    def reciprocal(self) -> TaylorModel:
        a = self.c0
        if a.contains(0):
            raise ValueError("the reciprocal of a Taylor model that may vanish")

        def third(x: Any) -> Any:
            return -6 / x**4 if not x.contains(0) else _arb("nan")

        return self._compose(1 / a, -1 / (a * a), 2 / (a * a * a), third)

    def __truediv__(self, other: Any) -> TaylorModel:
        if isinstance(other, TaylorModel):
            return self * other.reciprocal()
        return self._scaled(1 / _arb(other))

    def __rtruediv__(self, other: Any) -> TaylorModel:
        return self.reciprocal().__mul__(other)


def box_models(centres: Sequence[Any], radii: Sequence[Any]) -> list[TaylorModel]:
    """The coordinates of the box c + r u as Taylor models."""
    n = len(centres)
    return [TaylorModel.variable(n, j, c, r) for j, (c, r) in enumerate(zip(centres, radii))]


class Gradient:
    """A value and its partial derivatives with respect to chosen inputs (forward mode)."""

    __slots__ = ("value", "partials")

    def __init__(self, value: Any, partials: list[Any]) -> None:
        self.value, self.partials = value, partials

    @classmethod
    def seed(cls, value: Any, index: int | None, count: int) -> Gradient:
        """An input: its own derivative is 1 in position `index` (None: a parameter, all derivatives 0)."""
        return cls(value, [1 if i == index else 0 for i in range(count)])

    def __add__(self, other: Any) -> Gradient:
        if not isinstance(other, Gradient):
            return Gradient(self.value + other, self.partials)
        return Gradient(self.value + other.value, [x + y for x, y in zip(self.partials, other.partials)])

    __radd__ = __add__

    def __neg__(self) -> Gradient:
        return Gradient(-self.value, [-x for x in self.partials])

    def __sub__(self, other: Any) -> Gradient:
        return self.__add__(-other)

    def __rsub__(self, other: Any) -> Gradient:
        return self.__neg__().__add__(other)

    def __mul__(self, other: Any) -> Gradient:
        if not isinstance(other, Gradient):
            return Gradient(self.value * other, [x * other for x in self.partials])
        return Gradient(self.value * other.value, [x * other.value + self.value * y for x, y in zip(self.partials, other.partials)])

    __rmul__ = __mul__

    def __truediv__(self, other: Any) -> Gradient:
        if not isinstance(other, Gradient):
            return self.__mul__(1 / other)
        inverse = 1 / other.value
        quotient = self.value * inverse
        return Gradient(quotient, [(x - quotient * y) * inverse for x, y in zip(self.partials, other.partials)])

    def __rtruediv__(self, other: Any) -> Gradient:
        inverse = 1 / self.value
        quotient = other * inverse
        return Gradient(quotient, [-(quotient * inverse) * x for x in self.partials])

    def __pow__(self, exponent: int) -> Gradient:
        if not isinstance(exponent, int):
            raise TypeError("gradients take integer powers only")
        if exponent == 0:
            return Gradient(self.value * 0 + 1, [x * 0 for x in self.partials])
        if exponent < 0:
            return 1 / self**-exponent
        lower = self.value ** (exponent - 1)
        return Gradient(lower * self.value, [exponent * lower * x for x in self.partials])

    def sqrt(self) -> Gradient:
        root = self.value.sqrt()
        half = 1 / (2 * root)
        return Gradient(root, [x * half for x in self.partials])

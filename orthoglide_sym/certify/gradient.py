"""Forward-mode gradients carried through the generated functions, over any arithmetic they accept.

`Gradient` holds a value and its partial derivatives with respect to chosen inputs and propagates them
by the sum, product and quotient rules and the chain rule for integer powers and square roots: the
operations the generated arb code uses. Its entries may be arb balls, arb power series or the Taylor
models of `taylor`; with Taylor-model entries over a box it gives Taylor models of the derivatives
over the whole box, whose enclosures bound the derivatives there (the ranges a mean-value argument
from a point of the box needs).
"""

from __future__ import annotations

from typing import Any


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

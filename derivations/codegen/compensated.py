"""Compensated evaluation: a polynomial in exact doubles, evaluated in double-double arithmetic.

Every sum and product is carried as an unevaluated pair hi + lo (Knuth's TwoSum, Dekker's
TwoProduct with Veltkamp's split), so that the result, rounded once at the end, is correct to a
few units in its last place even where its terms cancel (relative error about 4 eps + n eps^2
times the sum of the terms' magnitudes over the result). The printers turn the operations below
into calls of small helper functions, one set a target (`HELPERS` documents them); the splitting
needs products below 2^996 in magnitude and no fused multiply-add contraction of the helpers.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

HELPERS = {
    "two_sum": "(s, e) with s = fl(a + b) and s + e = a + b exactly (Knuth)",
    "two_product": "(p, e) with p = fl(a b) and p + e = a b exactly (Dekker, Veltkamp's split)",
    "dd_add_d": "the double-double x plus the double b",
    "dd_add": "the sum of the double-doubles x and y",
    "dd_mul_d": "the double-double x times the double b",
    "dd_mul": "the product of the double-doubles x and y",
    "dd_scale": "the double-double x times c, a power of two (exact)",
}

SPLITTER = 134217729.0  # 2^27 + 1: Veltkamp's split of a double into two 26-bit halves


@dataclass(frozen=True)
class Op:
    """`target` = helper(args); an argument is the name of a double-double (str) or an exact double (expression)."""

    target: str
    helper: str
    args: tuple[str | sp.Expr, ...]


Item = tuple[str, str | sp.Expr]  # ("dd", name) or ("d", exact double expression)


def expand(value: sp.Expr, prefix: str) -> tuple[list[Op], Item]:
    """The operations evaluating `value` in double-double, and the item holding the result.

    Symbols and integers below 2^53 are exact doubles; sums, products, integer coefficients and
    positive integer powers are the only operations accepted.
    """
    temps, (top,) = sp.cse([value], symbols=sp.numbered_symbols(prefix + "c"), optimizations="basic", order="canonical")
    ops: list[Op] = []
    names = (f"{prefix}{k}" for k in range(10**6))
    memo: dict[sp.Symbol, Item] = {}

    def emit(helper: str, *args: Item | sp.Expr) -> Item:
        name = next(names)
        ops.append(Op(name, helper, tuple(a[1] if isinstance(a, tuple) else a for a in args)))
        return ("dd", name)

    def add(a: Item, b: Item) -> Item:
        if a[0] == "d" and b[0] == "d":
            return emit("two_sum", a, b)
        if a[0] == "d":
            a, b = b, a
        return emit("dd_add_d" if b[0] == "d" else "dd_add", a, b)

    def mul(a: Item, b: Item) -> Item:
        if a[0] == "d" and b[0] == "d":
            return emit("two_product", a, b)
        if a[0] == "d":
            a, b = b, a
        return emit("dd_mul_d" if b[0] == "d" else "dd_mul", a, b)

    def scale(a: Item, c: sp.Integer) -> Item:
        if c == 1:
            return a
        if a[0] == "d" and abs(c) == 1:
            return ("d", -a[1])  # type: ignore[operator]
        if abs(c) & (abs(c) - 1) == 0:  # a power of two: exact
            return ("d", c * a[1]) if a[0] == "d" else emit("dd_scale", a, c)  # type: ignore[operator]
        return mul(a, ("d", c))

    def power(a: Item, n: int) -> Item:
        if n == 1:
            return a
        half = power(a, n // 2)
        square = mul(half, half)
        return mul(square, a) if n % 2 else square

    def ev(e: sp.Expr) -> Item:
        if e.is_Symbol:
            return memo.get(e, ("d", e))
        if e.is_Integer:
            if abs(e) >= 2**53:
                raise ValueError(f"compensated evaluation: the integer {e} is not an exact double")
            return ("d", e)
        if e.is_Add:
            items = [ev(a) for a in sp.Add.make_args(e)]
            acc = items[0]
            for item in items[1:]:
                acc = add(acc, item)
            return acc
        if e.is_Mul:
            coeff, rest = e.as_coeff_Mul()
            if not coeff.is_Integer:
                raise ValueError(f"compensated evaluation takes integer coefficients only, got {coeff} in {e}")
            items = [ev(f) for f in sp.Mul.make_args(rest)]
            acc = items[0]
            for item in items[1:]:
                acc = mul(acc, item)
            return scale(acc, coeff)
        if e.is_Pow and e.exp.is_Integer and e.exp > 0:
            return power(ev(e.base), int(e.exp))
        raise ValueError(f"compensated evaluation prints polynomials with integer coefficients only, got {e}")

    for sym, v in temps:
        memo[sym] = ev(v)
    return ops, ev(top)

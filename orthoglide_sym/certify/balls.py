"""Balls of python-flint's arb: exact end points, outward-rounded decimals, balls around exact intervals.

python-flint is an optional dependency (extra `certify`): importing this module does not need it; the
first certificate asked for does (FlintMissingError otherwise).
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from decimal import ROUND_CEILING, ROUND_FLOOR, Decimal, localcontext
from fractions import Fraction
from typing import Any

from ..errors import OrthoglideError

DECIMALS = 70  # decimals of the outward-rounded bounds


class FlintMissingError(OrthoglideError):
    """python-flint is not installed."""


def load_flint() -> Any:
    try:
        import flint
    except ImportError:
        raise FlintMissingError("certification needs python-flint: pip install 'orthoglide-sym[certify]'") from None
    return flint


# --------------------------------------------------------------------------------- decimal output


def _fraction(x: Any) -> Fraction:
    man, exp = (int(v) for v in x.man_exp())
    return Fraction(man) * Fraction(2) ** exp


def bounds(x: Any) -> tuple[Fraction, Fraction]:
    """Exact (lower, upper) end points of the ball x."""
    mid, rad = _fraction(x.mid()), _fraction(x.rad())
    return mid - rad, mid + rad


def decimal(value: Fraction, upward: bool, places: int = DECIMALS) -> str:
    """value rounded outward (down or up) to `places` decimals."""
    scaled = value * 10**places
    n = -((-scaled.numerator) // scaled.denominator) if upward else scaled.numerator // scaled.denominator
    sign, n = ("-" if n < 0 else ""), abs(n)
    whole, frac = divmod(n, 10**places)
    return f"{sign}{whole}.{frac:0{places}d}"


def scientific_up(value: Fraction, digits: int = 2) -> str:
    """value rounded up to `digits` significant digits, in scientific notation ("3.2E-17"); "0" for 0."""
    return _scientific(value, digits, ROUND_CEILING)


def scientific_down(value: Fraction, digits: int = 2) -> str:
    """value rounded down to `digits` significant digits, in scientific notation; "0" for 0."""
    return _scientific(value, digits, ROUND_FLOOR)


def _scientific(value: Fraction, digits: int, rounding: str) -> str:
    if value == 0:
        return "0"
    with localcontext() as ctx:
        ctx.prec, ctx.rounding = digits, rounding
        return f"{Decimal(value.numerator) / Decimal(value.denominator):E}"


@contextmanager
def precision(bits: int) -> Iterator[None]:
    """Run the block with python-flint's working precision set to `bits` (restored afterwards)."""
    flint = load_flint()
    old = flint.ctx.prec
    flint.ctx.prec = bits
    try:
        yield
    finally:
        flint.ctx.prec = old


def exact_ball(value: Fraction) -> Any:
    """The ball of the rational value: exact when it is dyadic and fits the precision, else a tight ball around it."""
    flint = load_flint()
    return flint.arb(flint.fmpq(value.numerator, value.denominator))


def ball(lo: Fraction, hi: Fraction) -> Any:
    """A ball containing the interval [lo, hi]."""
    flint = load_flint()
    mid, rad = (lo + hi) / 2, (hi - lo) / 2
    return exact_ball(mid) + flint.arb(0, exact_ball(rad)) if rad else exact_ball(mid)


def fraction(x: Any) -> Fraction:
    """The exact value of a ball's midpoint (a dyadic rational)."""
    return _fraction(x.mid())

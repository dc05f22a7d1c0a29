"""Balls of python-flint's arb: exact end points, outward-rounded decimals, balls around exact intervals.

python-flint is an optional dependency (extra `certify`): importing this module does not need it; the
first certificate asked for does (FlintMissingError otherwise).
"""

from __future__ import annotations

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


def decimal(value: Fraction, upward: bool) -> str:
    """value rounded outward (down or up) to DECIMALS decimals."""
    scaled = value * 10**DECIMALS
    n = -((-scaled.numerator) // scaled.denominator) if upward else scaled.numerator // scaled.denominator
    sign, n = ("-" if n < 0 else ""), abs(n)
    whole, frac = divmod(n, 10**DECIMALS)
    return f"{sign}{whole}.{frac:0{DECIMALS}d}"


def ball(lo: Fraction, hi: Fraction) -> Any:
    """A ball containing the interval [lo, hi]."""
    flint = load_flint()
    mid, rad = (lo + hi) / 2, (hi - lo) / 2
    return flint.arb(flint.fmpq(mid.numerator, mid.denominator)) + flint.arb(0, flint.arb(flint.fmpq(rad.numerator, rad.denominator)))


def square(x: Any) -> Any:
    """x^2; for a ball, clipped at 0 (x * x of a ball around 0 is not)."""
    y = x * x
    return y.nonnegative_part() if isinstance(y, load_flint().arb) else y


def constant_term(x: Any) -> Any:
    """The ball of x, or the constant coefficient of a power series."""
    return x if isinstance(x, load_flint().arb) else x.coeffs()[0]

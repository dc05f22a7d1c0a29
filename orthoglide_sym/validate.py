"""Argument checks shared by the API and the command line. Each names the argument it rejects."""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Collection
from fractions import Fraction
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from .errors import InputError

MAX_LENGTH = 1e150
"""Largest accepted length (L, a cube edge): squares and products of lengths stay finite."""


def real(name: str, value: Any) -> float:
    """A finite real number."""
    if isinstance(value, (bool, np.bool_)):
        raise InputError(f"{name} must be a number, got {value!r}")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number, got {_show(value)}") from None
    except OverflowError:
        raise InputError(f"{name} must be finite, got {_show(value)}") from None
    if not math.isfinite(x):
        raise InputError(f"{name} must be finite, got {x}")
    return x


def positive(name: str, value: Any) -> float:
    x = real(name, value)
    if x <= 0:
        raise InputError(f"{name} must be positive, got {x:g}")
    return x


def length(name: str, value: Any) -> float:
    """A positive length of at most MAX_LENGTH."""
    x = positive(name, value)
    if x > MAX_LENGTH:
        raise InputError(f"{name} must be at most {MAX_LENGTH:g} (its squares would overflow), got {x:g}")
    return x


def in_interval(name: str, value: Any, lo: float, hi: float, *, closed: bool = False) -> float:
    """A real in (lo, hi), or in [lo, hi] when closed."""
    x = real(name, value)
    inside = lo <= x <= hi if closed else lo < x < hi
    if not inside:
        brackets = "[]" if closed else "()"
        raise InputError(f"{name} must lie in {brackets[0]}{lo:g}, {hi:g}{brackets[1]}, got {x:g}")
    return x


def integer(name: str, value: Any, lo: int, hi: int) -> int:
    """An integer (not a bool, not a float) in [lo, hi]."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral) or not lo <= int(value) <= hi:
        raise InputError(f"{name} must be an integer from {lo} to {hi}, got {_show(value)}")
    return int(value)


def one_of(name: str, value: Any, allowed: Collection[Any]) -> Any:
    """One of the allowed values (compared by type and value: True is not 1)."""
    if not any(type(value) is type(a) and value == a for a in allowed):
        raise InputError(f"{name} must be one of {', '.join(map(repr, allowed))}, got {_show(value)}")
    return value


def sign(name: str, value: Any) -> int:
    """+1 or -1, as an int (numpy integers accepted)."""
    if isinstance(value, np.integer):
        value = int(value)
    return int(one_of(name, value, (1, -1)))


def callback(name: str, value: Any) -> Callable[..., Any] | None:
    """None or a callable."""
    if value is None:
        return None
    if not callable(value):
        raise InputError(f"{name} must be a function or None, got {_show(value)}")
    return cast(Callable[..., Any], value)


def exact(name: str, value: Any) -> Fraction:
    """A finite real as an exact rational: a Fraction, an integer or a finite float (no text)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Rational, float, np.floating)):
        raise InputError(f"{name} must be a Fraction, an integer or a finite float, got {_show(value)}")
    if isinstance(value, numbers.Integral):
        return Fraction(int(value))  # numpy integers too: Fraction keeps their type otherwise
    return Fraction(value) if isinstance(value, numbers.Rational) else Fraction(real(name, value))


def vectors(name: str, value: Any) -> NDArray[np.float64]:
    """An array of shape (..., 3) of finite reals."""
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise InputError(f"{name} must be an array of numbers of shape (..., 3)") from None
    if a.ndim == 0 or a.shape[-1] != 3:
        raise InputError(f"{name} must have shape (..., 3), got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise InputError(f"{name} must be finite, got {a.tolist() if a.size <= 9 else 'non-finite entries'}")
    return a


def _show(value: Any) -> str:
    """A short repr for messages (one line, at most 60 characters)."""
    text = " ".join(repr(value).split())
    return text if len(text) <= 60 else text[:57] + "..."

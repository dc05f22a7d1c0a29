"""Argument checks shared by the API and the command line. Each names the argument it rejects.

A message names an argument through `label(name)`: its name in the API, or what the caller of
`labelled` calls it (the command line: the flag the user typed, `--mu` for `mu`).
"""

from __future__ import annotations

import math
import numbers
import reprlib
from collections.abc import Callable, Collection, Iterator, Mapping
from contextlib import contextmanager
from contextvars import ContextVar
from fractions import Fraction
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from .errors import InputError
from .generated import checks as _checks

MAX_LENGTH: float = _checks.MAX_LENGTH
"""Largest accepted length (L, a cube edge): squares and products of lengths stay finite."""

SHOWN = 60
"""Longest value shown in a message (characters): a longer one loses its middle, as in reprlib."""

NOT_NUMBERS = (str, bytes, bytearray, memoryview, bool, np.bool_)
"""Accepted by float() or numpy, refused here: text is not parsed, and a bool is not a number."""

_LABELS: ContextVar[Mapping[str, str] | None] = ContextVar("labels", default=None)


@contextmanager
def labelled(labels: Mapping[str, str]) -> Iterator[None]:
    """Within the block, messages name the argument `name` as labels[name] (the others by their name)."""
    token = _LABELS.set(labels)
    try:
        yield
    finally:
        _LABELS.reset(token)


def label(name: str) -> str:
    """How messages name the argument `name` (see `labelled`)."""
    return (_LABELS.get() or {}).get(name, name)


def real(name: str, value: Any) -> float:
    """A finite real number (not text, not a bool)."""
    name = label(name)
    if isinstance(value, NOT_NUMBERS) or (isinstance(value, np.ndarray) and value.dtype.kind not in "iuf"):
        raise InputError(f"{name} must be a number, got {show(value)}")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number, got {show(value)}") from None
    except OverflowError:
        raise InputError(f"{name} must be finite, got {show(value)}") from None
    if not math.isfinite(x):
        raise InputError(f"{name} must be finite, got {x}")
    return x


def positive(name: str, value: Any) -> float:
    x = real(name, value)
    if x <= 0:
        raise InputError(f"{label(name)} must be positive, got {x:g}")
    return x


def length(name: str, value: Any) -> float:
    """A positive length of at most MAX_LENGTH."""
    x = positive(name, value)
    if x > MAX_LENGTH:
        raise InputError(f"{label(name)} must be at most {MAX_LENGTH:g} (its squares would overflow), got {x:g}")
    return x


def in_interval(name: str, value: Any, lo: float, hi: float, *, closed: bool = False) -> float:
    """A real in (lo, hi), or in [lo, hi] when closed."""
    x = real(name, value)
    inside = lo <= x <= hi if closed else lo < x < hi
    if not inside:
        brackets = "[]" if closed else "()"
        raise InputError(f"{label(name)} must lie in {brackets[0]}{lo:g}, {hi:g}{brackets[1]}, got {x:g}")
    return x


def integer(name: str, value: Any, lo: int, hi: int) -> int:
    """An integer (not a bool, not a float) in [lo, hi]."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral) or not lo <= int(value) <= hi:
        raise InputError(f"{label(name)} must be an integer from {lo} to {hi}, got {show(value)}")
    return int(value)


def one_of(name: str, value: Any, allowed: Collection[Any]) -> Any:
    """One of the allowed values (compared by type and value: True is not 1)."""
    if not any(type(value) is type(a) and value == a for a in allowed):
        raise InputError(f"{label(name)} must be one of {', '.join(map(repr, allowed))}, got {show(value)}")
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
        raise InputError(f"{label(name)} must be a function or None, got {show(value)}")
    return cast(Callable[..., Any], value)


def exact(name: str, value: Any) -> Fraction:
    """A finite real as an exact rational: a Fraction, an integer or a finite float (no text)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Rational, float, np.floating)):
        raise InputError(f"{label(name)} must be a Fraction, an integer or a finite float, got {show(value)}")
    if isinstance(value, numbers.Integral):
        return Fraction(int(value))  # numpy integers too: Fraction keeps their type otherwise
    return Fraction(value) if isinstance(value, numbers.Rational) else Fraction(real(name, value))


def reals(name: str, value: Any, shape: str = "any shape") -> NDArray[np.float64]:
    """An array of reals (no text, no bools: not even one entry), finite or not; `shape` for the message."""
    try:
        entries = value if isinstance(value, np.ndarray) else np.asarray(value, dtype=object)
        if entries.dtype.kind in "iuf" or (entries.dtype.kind == "O" and not any(isinstance(v, NOT_NUMBERS) for v in entries.flat)):
            return np.asarray(entries, dtype=float)
    except (TypeError, ValueError, OverflowError):
        pass
    raise InputError(f"{label(name)} must be an array of numbers of {shape}, got {show(value)}")


def vectors(name: str, value: Any) -> NDArray[np.float64]:
    """An array of shape (..., 3) of finite reals."""
    a = reals(name, value, "shape (..., 3)")
    name = label(name)
    if a.ndim == 0 or a.shape[-1] != 3:
        raise InputError(f"{name} must have shape (..., 3), got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise InputError(f"{name} must be finite, got {show(a.tolist()) if a.size <= 9 else 'non-finite entries'}")
    return a


def show(value: Any) -> str:
    """The repr of a value for a message (a Fraction as p/q), as reprlib abbreviates it: one line, at most SHOWN characters."""
    try:
        text = str(value) if isinstance(value, Fraction) else _REPR.repr(value)
    except Exception:  # a huge int (Python limits the digits it prints), a broken __repr__
        text = f"<an integer of {value.bit_length()} bits>" if isinstance(value, int) else f"<a {type(value).__name__}>"
    return cut(text)


def cut(text: str) -> str:
    """`text` on one line; beyond SHOWN characters its middle is replaced by '...' (reprlib's rule)."""
    text = " ".join(text.split())
    if len(text) <= SHOWN:
        return text
    head = (SHOWN - 3) // 2
    return text[:head] + "..." + text[len(text) - (SHOWN - 3 - head) :]


_REPR = reprlib.Repr()
_REPR.maxstring = _REPR.maxlong = _REPR.maxother = SHOWN

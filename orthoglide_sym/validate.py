"""Argument checks shared by the API and the command line. Each names the argument it rejects."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .errors import InputError


def real(name: str, value: Any) -> float:
    """A finite real number."""
    if isinstance(value, bool):
        raise InputError(f"{name} must be a number, got {value!r}")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(x):
        raise InputError(f"{name} must be finite, got {x}")
    return x


def positive(name: str, value: Any) -> float:
    x = real(name, value)
    if x <= 0:
        raise InputError(f"{name} must be positive, got {x:g}")
    return x


def in_interval(name: str, value: Any, lo: float, hi: float, *, closed: bool = False) -> float:
    """A real in (lo, hi), or in [lo, hi] when closed."""
    x = real(name, value)
    inside = lo <= x <= hi if closed else lo < x < hi
    if not inside:
        brackets = "[]" if closed else "()"
        raise InputError(f"{name} must lie in {brackets[0]}{lo:g}, {hi:g}{brackets[1]}, got {x:g}")
    return x


def vectors(name: str, value: Any) -> NDArray[np.float64]:
    """An array of shape (..., 3) of finite reals."""
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be an array of numbers of shape (..., 3)") from None
    if a.ndim == 0 or a.shape[-1] != 3:
        raise InputError(f"{name} must have shape (..., 3), got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise InputError(f"{name} must be finite, got {a.tolist() if a.size <= 9 else 'non-finite entries'}")
    return a

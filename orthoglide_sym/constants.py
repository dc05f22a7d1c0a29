"""The paper's named constants (Sections 5.2-5.3), computed by the derivations at 60 digits."""

from __future__ import annotations

from typing import TYPE_CHECKING

from .errors import InputError
from .generated import global_indices as _gen
from .validate import integer, label, show

if TYPE_CHECKING:
    import mpmath

__all__ = ["value", "constants", "STORED_DIGITS"]

STORED_DIGITS = len(_gen.mu_star) - 2  # '0.' + digits


def value(name: str) -> mpmath.mpf:
    """The constant `name` as an mpmath number at the stored precision."""
    import mpmath  # here: the commands that need no constant start without it

    if not isinstance(name, str) or name not in _gen.CONSTANTS:  # `in` would compare an array element-wise
        raise InputError(f"{label('name')} must be one of the constants {', '.join(_gen.CONSTANTS)}; got {show(name)}")
    with mpmath.workdps(STORED_DIGITS + 5):
        return mpmath.mpf(getattr(_gen, name))


def constants(digits: int = 30) -> dict[str, str]:
    """Every named constant as a decimal string of `digits` significant digits (1 to 60)."""
    digits = integer("digits", digits, 1, STORED_DIGITS)
    import mpmath

    with mpmath.workdps(STORED_DIGITS + 5):
        return {name: mpmath.nstr(value(name), digits, min_fixed=-mpmath.inf, max_fixed=mpmath.inf) for name in _gen.CONSTANTS}

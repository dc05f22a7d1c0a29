"""A dexterity specification (Sections 4 and 5): bounds on the velocity transmission factors, a lower
bound on the manipulability, or an upper bound on the condition number.

`criterion` is the one parser of a specification, for the Q-axis technique (`qaxis`) and the design
strategies (`design`). `mu` gives the symmetric bounds [mu, 1/mu] of (35), `mu_min` with `mu_max` the
general ones of (15); `transmission` is another name for `mu`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .errors import InputError
from .validate import in_interval, label

__all__ = ["Criterion", "criterion", "NAMES"]

NAMES = ("mu", "mu_min", "mu_max", "manipulability", "condition", "transmission")


@dataclass(frozen=True)
class Criterion:
    """A dexterity specification: transmission bounds [low, high], w >= low, or cond <= high."""

    index: str  # "transmission", "manipulability" or "condition"
    low: float | None = None
    high: float | None = None
    names: str = ""  # the arguments that gave it, for messages

    @property
    def symmetric(self) -> bool:
        """Symmetric transmission bounds [mu, 1/mu] (eq. 35), for which (36) is closed-form."""
        return self.index == "transmission" and self.low is not None and self.high is not None and abs(self.low * self.high - 1) < 1e-15

    @property
    def bounds(self) -> tuple[float, ...]:
        """(Delta,) of (10), (delta,) of (12), or (lambda_min, lambda_max) of (15)."""
        if self.index == "manipulability":
            return (float(self.low),)  # type: ignore[arg-type]
        if self.index == "condition":
            return (float(self.high),)  # type: ignore[arg-type]
        return (float(self.low), float(self.high))  # type: ignore[arg-type]

    def to_dict(self) -> dict[str, float]:
        """The bounds by the names of `criterion`: mu_min and mu_max, manipulability, or condition."""
        if self.index == "transmission":
            return {"mu_min": float(self.low), "mu_max": float(self.high)}  # type: ignore[arg-type]
        return {self.index: self.bounds[0]}

    def holds(self, low: float, high: float, tolerance: float = 0.0) -> bool:
        """Does an index range [low, high] meet the specification (up to a relative tolerance)?"""
        return (self.low is None or low >= self.low * (1 - tolerance)) and (self.high is None or high <= self.high * (1 + tolerance))

    def describe(self) -> str:
        if self.index == "transmission":
            return f"transmission factors in [{self.low:g}, {self.high:g}]"
        if self.index == "manipulability":
            return f"manipulability >= {self.low:g}"
        return f"condition number <= {self.high:g}"


def criterion(
    *,
    mu: Any = None,
    mu_min: Any = None,
    mu_max: Any = None,
    manipulability: Any = None,
    condition: Any = None,
    transmission: Any = None,
) -> Criterion:
    """Exactly one specification: mu (or transmission: [mu, 1/mu]), mu_min with mu_max, manipulability, or condition."""
    given = {
        k: v
        for k, v in dict(mu=mu, transmission=transmission, mu_min=mu_min, mu_max=mu_max, manipulability=manipulability, condition=condition).items()
        if v is not None
    }
    kinds = ({"mu", "transmission"} & given.keys(), {"mu_min", "mu_max"} & given.keys(), {"manipulability"} & given.keys(), {"condition"} & given.keys())
    if sum(bool(k) for k in kinds) != 1 or given.keys() >= {"mu", "transmission"}:
        one = "{} (or {}), {} with {}, {}, or {}".format(*map(label, ("mu", "transmission", "mu_min", "mu_max", "manipulability", "condition")))
        raise InputError(f"give exactly one criterion: {one} (got {', '.join(map(label, given)) or 'none'})")
    for name in ("mu", "transmission"):
        if name in given:
            m = in_interval(name, given[name], 0.0, 1.0)
            return Criterion("transmission", m, 1.0 / m, label(name))
    if "manipulability" in given:
        return Criterion("manipulability", low=in_interval("manipulability", given["manipulability"], 0.0, 1.0), names=label("manipulability"))
    if "condition" in given:
        return Criterion("condition", high=in_interval("condition", given["condition"], 1.0, np.inf), names=label("condition"))
    if given.keys() != {"mu_min", "mu_max"}:
        raise InputError(f"{label('mu_min')} and {label('mu_max')} must be given together (got {', '.join(map(label, given))})")
    low, high = in_interval("mu_min", given["mu_min"], 0.0, 1.0), in_interval("mu_max", given["mu_max"], 1.0, np.inf)
    return Criterion("transmission", low, high, f"{label('mu_min')} and {label('mu_max')}")

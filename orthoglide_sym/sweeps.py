"""Results of many inputs at once: one result per input, in order, with flat records for a table.

A `Sweep` is a tuple of results (designs, global indices) that also gives `to_records()`, a list of
flat dicts of numbers, strings, booleans and None, one row per record of each result (a design has one
per strategy), all rows with the same keys: `pandas.DataFrame(sweep.to_records())` takes it as it is,
and `to_json()` is the same list as JSON (`pandas.read_json` reads it). Nothing here needs pandas.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any, Protocol, TypeVar

import numpy as np

from .errors import InputError
from .validate import label

Scalar = float | int | str | bool | None


class Result(Protocol):
    def to_dict(self) -> dict[str, Any]: ...

    def records(self) -> list[dict[str, Scalar]]: ...


R = TypeVar("R", bound=Result)


class Sweep(tuple[R, ...]):
    """One result per input, in order (a tuple), with flat records for a DataFrame."""

    def to_records(self) -> list[dict[str, Scalar]]:
        """Flat rows (same keys in every row), one per record of each result, in order."""
        return [row for result in self for row in result.records()]

    def to_json(self) -> str:
        """`to_records()` as a JSON list (strict JSON: no NaN)."""
        return json.dumps(self.to_records(), allow_nan=False)


def swept(value: Any) -> bool:
    """Is the argument a sequence (or an array of at least one dimension), not one value?"""
    if isinstance(value, np.ndarray):
        return value.ndim > 0
    return isinstance(value, Sequence) and not isinstance(value, (str, bytes))


def values(name: str, value: Any) -> list[Any]:
    """The values of a swept argument: a number (one value), or a non-empty 1-d sequence or array of them."""
    if not swept(value):
        return [value]
    try:
        shape = np.shape(value)
    except ValueError:
        raise InputError(f"{label(name)} must be a number or a flat sequence of numbers") from None
    if len(shape) != 1:
        raise InputError(f"{label(name)} must be a number or a flat sequence of numbers, got shape {shape}")
    if not shape[0]:
        raise InputError(f"{label(name)} must hold at least one value")
    return list(value)


def broadcast(given: dict[str, Any]) -> tuple[int, dict[str, list[Any]]]:
    """(n, {name: n values}): the swept arguments (None: not given) repeated to a common length n; one value repeats."""
    lists = {name: values(name, v) for name, v in given.items() if v is not None}
    lengths = {len(v) for v in lists.values()} - {1}
    if len(lengths) > 1:
        counts = ", ".join(f"{len(v)} for {label(k)}" for k, v in lists.items())
        raise InputError(f"{' and '.join(label(k) for k in lists)} must give the same number of values, or one: got {counts}")
    n = lengths.pop() if lengths else 1
    return n, {name: v * n if len(v) == 1 else v for name, v in lists.items()}

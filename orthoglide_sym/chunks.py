"""The generated checked programs over arrays of points, `CHUNK` points at a time.

Each program of generated/ returns its outputs and a status per point (0, or the code of the first
check the point failed: generated/checks.py). Run chunk by chunk, the temporaries stay in cache and
the memory beyond the input and the result is bounded, whatever the number of points; `raise_for`
turns the statuses into the API's exceptions, naming the first point that failed.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .errors import InputError, OrthoglideError, OutsideWorkspaceError, SingularPoseError
from .generated import checks as _checks

CHUNK = 1 << 14
"""Points per call of a generated program: small enough for its temporaries to stay in cache."""

ERRORS: dict[int, type[OrthoglideError]] = {
    _checks.INVALID_INPUT: InputError,
    _checks.OUTSIDE_WORKSPACE: OutsideWorkspaceError,
    _checks.SERIAL_SINGULARITY: SingularPoseError,
    _checks.PARALLEL_SINGULARITY: SingularPoseError,
}
"""The exception of each status code, in the order they are reported (a point outside before a singular one)."""

Array = NDArray[np.float64]
Program = Callable[..., tuple[Any, ...]]


def run(program: Program, columns: Array, *scalars: float, width: int) -> tuple[Array, NDArray[np.int8]]:
    """(outputs (n, width), status (n,)) of `program` at the points of `columns` (n, k), `scalars` appended to each call."""
    n = len(columns)
    out = np.empty((n, width))
    status = np.empty(n, dtype=np.int8)
    for start in range(0, n, CHUNK):
        stop = min(start + CHUNK, n)
        *values, status[start:stop] = program(*(np.ascontiguousarray(c) for c in columns[start:stop].T), *scalars)
        for k, v in enumerate(values):
            out[start:stop, k] = v
    return out, status


def raise_for(status: NDArray[np.int8], messages: Mapping[int, Callable[[int], str]]) -> None:
    """Raise the exception of the first status code (in the order of ERRORS) that some point has, its message
    `messages[code](index of its first point)`; nothing when every status is 0."""
    if not status.any():
        return
    for code, error in ERRORS.items():
        failed = np.flatnonzero(status == code)
        if failed.size:
            raise error(messages[code](int(failed[0])))

"""Rigorous bounds on the eigenvalues of symmetric matrices whose entries are arb balls.

A "ball matrix" A stands for every symmetric matrix whose entries lie in its balls; each bound
below holds for all of them.

* `positive_definite(A)`: Sylvester's criterion. PROVED if every leading principal minor is > 0
  (computed as the pivots of symmetric Gaussian elimination, D_k / D_(k-1)), REFUTED if a leading
  minor is certainly < 0 (then A is not even semidefinite), else UNDECIDED.
* `largest_upper(A)`: an s >= lambda_max(A): Sylvester on s_C I - C for the exact midpoint matrix C,
  s_C a float estimate of the eigenvalue (numpy: a guess, never trusted) plus a slack that grows
  until the proof succeeds, plus ||radii||_F for the balls (Weyl). `smallest_lower(A)` likewise.
* `largest_lower(A)`, `smallest_upper(A)`: the Rayleigh quotient u^T A u / u^T u of an
  approximate eigenvector u (exact rationals): lambda_min <= it <= lambda_max for every u.
* `exceeds(A, delta)`: lambda_min(A) > delta, by Sylvester on the point matrix A - delta I.
* `weyl_lower_bound(A_c, deviation)`: Weyl's inequality lambda_k(A(x)) >= lambda_k(A(c)) -
  ||A(x) - A(c)||_2 >= lambda_min(A(c)) - ||A(x) - A(c)||_F, for a deviation bound on a box.

Matrices are tuples of rows (as the generated code returns them); any small size works.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from .balls import load_flint
from .logic import Outcome

Matrix = Sequence[Sequence[Any]]
SLACKS = (1e-15, 1e-13, 1e-11, 1e-9, 1e-7, 1e-5, 1e-3)  # relative slacks tried for the Sylvester bounds


def pivots(a: Matrix) -> list[Any]:
    """Pivots of symmetric Gaussian elimination without exchanges: the k-th is D_k / D_(k-1), D_k the k-th
    leading principal minor. Stops (short list) at a pivot whose ball holds 0."""
    n = len(a)
    work = [list(row) for row in a]
    out = []
    for k in range(n):
        p = work[k][k]
        out.append(p)
        if p.contains(0):
            break
        for i in range(k + 1, n):
            f = work[i][k] / p
            for j in range(k + 1, i + 1):
                work[i][j] = work[i][j] - f * work[k][j]
                work[j][i] = work[i][j]
    return out


def positive_definite(a: Matrix) -> Outcome:
    """Sylvester's criterion on the ball matrix a (see the module docstring)."""
    ps = pivots(a)
    if len(ps) == len(a) and all(p > 0 for p in ps):
        return Outcome.PROVED
    # the leading minors D_k = p_1 ... p_k; a certainly negative one refutes
    minor = ps[0] * 0 + 1
    for p in ps:
        minor = minor * p
        if minor < 0:
            return Outcome.REFUTED
    return Outcome.UNDECIDED


def shifted(a: Matrix, s: Any, sign: int = 1) -> list[list[Any]]:
    """sign (A - s I)."""
    n = len(a)
    return [[sign * (a[i][j] - (s if i == j else 0)) for j in range(n)] for i in range(n)]


def _midpoints(a: Matrix) -> np.ndarray:
    return np.array([[float(e.mid()) for e in row] for row in a])


def _scale(a: Matrix) -> float:
    return max(1.0, float(np.abs(_midpoints(a)).max()))


def largest_upper(a: Matrix) -> Any:
    """An exact ball s with lambda_max(A) <= s for every matrix of the ball matrix a (or +inf if none is found).

    a = C + R with C the exact midpoints and |R_ij| <= rad_ij: lambda_max(A) <= lambda_max(C) + ||rad||_F (Weyl),
    and lambda_max(C) < s_C is proved by Sylvester on s_C I - C."""
    flint = load_flint()
    if not all(e.is_finite() for row in a for e in row):
        return flint.arb("inf")
    centre = [[flint.arb(e.mid()) for e in row] for row in a]
    radius = frobenius([[flint.arb(e.rad()) for e in row] for row in a])
    estimate = float(np.linalg.eigvalsh(_midpoints(a))[-1])
    scale = _scale(a)
    for slack in SLACKS:
        s = flint.arb(estimate + slack * scale)
        if positive_definite(shifted(centre, s, -1)) is Outcome.PROVED:
            return flint.arb((s + radius).upper())
    return flint.arb("inf")


def smallest_lower(a: Matrix) -> Any:
    """An exact ball s with lambda_min(A) > s for every matrix of the ball matrix a (or -inf)."""
    return -largest_upper([[-e for e in row] for row in a])


def _rayleigh(a: Matrix, column: int) -> Any:
    flint = load_flint()
    _, vectors = np.linalg.eigh(_midpoints(a))
    u = [flint.arb(float(x)) for x in vectors[:, column]]
    n = len(a)
    return sum((u[i] * a[i][j] * u[j] for i in range(n) for j in range(n)), flint.arb(0)) / sum((x * x for x in u), flint.arb(0))


def largest_lower(a: Matrix) -> Any:
    """A ball whose lower end is <= lambda_max(A) for every matrix of a: a Rayleigh quotient."""
    return _rayleigh(a, -1)


def smallest_upper(a: Matrix) -> Any:
    """A ball whose upper end is >= lambda_min(A) for every matrix of a: a Rayleigh quotient."""
    return _rayleigh(a, 0)


def exceeds(a: Matrix, delta: Any) -> Outcome:
    """lambda_min(A) > delta for every matrix of a: Sylvester on the point matrix A - delta I."""
    return positive_definite(shifted(a, delta))


def frobenius(entries: Matrix) -> Any:
    """||E||_F for a matrix of non-negative magnitude bounds (as balls): an upper bound."""
    flint = load_flint()
    return sum((e * e for row in entries for e in row), flint.arb(0)).sqrt()


def weyl_lower_bound(a_centre: Matrix, deviation: Any) -> Any:
    """A lower bound of lambda_min(A(x)) for every x with ||A(x) - A(c)||_F <= deviation (Weyl's inequality)."""
    return smallest_lower(a_centre) - deviation

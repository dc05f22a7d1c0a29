"""The formulas the certificates evaluate, on arb balls or arb power series (L = 1)."""

from __future__ import annotations

from typing import Any

from .balls import load_flint


def _sqrt(x: Any) -> Any:
    return x.sqrt()


def r_minus_bound(m: Any) -> Any:
    """Lower joint limit from R- for [mu, 1/mu], eq. (36b): mu / sqrt((mu - 1)^2 + 1)."""
    return m / _sqrt((m - 1) * (m - 1) + 1)


def q_minus_bound(m: Any) -> Any:
    """Lower joint limit from Q- for [mu, 1/mu], eq. (36b): (3mu - 1) / sqrt(2((mu - 1)^2 + 2mu^2))."""
    return (3 * m - 1) / _sqrt(2 * ((m - 1) * (m - 1) + 2 * m * m))


def q_plus_bound(m: Any) -> Any:
    """Upper joint limit from Q+ for [mu, 1/mu], eq. (36a): (3 - mu) / sqrt(2mu^2 - 4mu + 6)."""
    return (3 - m) / _sqrt(2 * m * m - 4 * m + 6)


def s_largest(r: Any) -> Any:
    """Largest singular value of J^-1 at S- = (a, 0, 0), a = r - 1 (eq. 26), for r < 1.

    J^-1 = [[1,0,0],[-s,1,0],[-s,0,1]], s = a/sqrt(1 - a^2) < 0; on span(e1, e2 + e3) J^-1 J^-T
    is [[1, -sqrt2 s], [-sqrt2 s, 1 + 2s^2]], largest eigenvalue 1 + s^2 + |s| sqrt(2 + s^2).
    """
    a = r - 1
    s = a / _sqrt(1 - a * a)
    return _sqrt(1 + s * s - s * _sqrt(2 + s * s))


def r_largest(r: Any) -> Any:
    """Largest singular value of J^-1 at R- = (a, a, 0), a = (r - sqrt(2 - r^2))/2 (eq. 22).

    J^-1 = [[1,-t,0],[-t,1,0],[-u,-u,1]], t = a/sqrt(1 - a^2), u = a/sqrt(1 - 2a^2); on
    e1 - e2 the singular value is |1 + t| <= 1, on span(e1 + e2, e3) J^-T J^-1 has trace
    T = (1 - t)^2 + 2u^2 + 1 and determinant (1 - t)^2: largest eigenvalue (T + sqrt(T^2 - 4(1 - t)^2))/2.
    """
    a = (r - _sqrt(2 - r * r)) / 2
    t = a / _sqrt(1 - a * a)
    u = a / _sqrt(1 - 2 * a * a)
    d = (1 - t) * (1 - t)
    trace = d + 2 * u * u + 1
    return _sqrt((trace + _sqrt(trace * trace - 4 * d)) / 2)


def q_largest(r: Any) -> Any:
    """Largest singular value 1 + 2chi of J^-1 at Q- = (a, a, a), 3a = r - sqrt(3 - 2r^2) (eq. 7, 17)."""
    x = r - _sqrt(3 - 2 * r * r)
    return 1 - 2 * x / _sqrt(9 - 2 * x * x)


def strategy1_excess(m: Any) -> Any:
    """1 + p(Q+) - sqrt(3/2), chi = (mu - 1)/2, p(chi) = -chi/sqrt(1 + 2chi^2) (Section 5.3)."""
    c = (m - 1) / 2
    return 1 - c / _sqrt(1 + 2 * c * c) - (load_flint().arb(3) / 2).sqrt()

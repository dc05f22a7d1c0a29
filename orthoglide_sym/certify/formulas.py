"""The formulas the certificates evaluate, on arb balls or arb power series (L = 1)."""

from __future__ import annotations

from typing import Any

from .balls import constant_term, load_flint, square


def _sqrt(x: Any) -> Any:
    return x.sqrt()


def qaxis_p_of_chi(c: Any) -> Any:
    """Q-axis coordinate of the point with parameter chi, p = -chi/sqrt(1 + 2chi^2) (Section 3.2)."""
    return -c / _sqrt(1 + 2 * square(c))


def q_coordinate(r: Any) -> Any:
    """Cartesian coordinate a of the Q point (a, a, a) at joint value r, eq. (17): (r - sqrt(3 - 2r^2))/3."""
    return (r - _sqrt(3 - 2 * square(r))) / 3


def r_antisymmetric(r: Any) -> Any:
    """|1 + t|, the singular value of J^-1 on e1 - e2 at R- = (a, a, 0), a = (r - sqrt(2 - r^2))/2, t = a/sqrt(1 - a^2) (eq. 22)."""
    a = (r - _sqrt(2 - r * r)) / 2
    return abs(1 + a / _sqrt(1 - a * a))


def gram(p: tuple[Any, Any, Any]) -> list[list[Any]] | None:
    """M = J^-1 J^-T at p (L = 1, joints rho_i = p_i + w_i, w_i = sqrt(1 - p_j^2 - p_k^2)), or None on a serial singularity.

    Rows of J^-1 are (p - rho_i e_i)/(p_i - rho_i) (eq. 1): 1 on the diagonal, -p_j/w_i off it, so
    M_ii = 1/w_i^2 and M_ij = -p_i/w_j - p_j/w_i + p_k^2/(w_i w_j).
    """
    sq = [square(v) for v in p]
    w2 = [1 - sq[1] - sq[2], 1 - sq[0] - sq[2], 1 - sq[0] - sq[1]]
    if not all(constant_term(v) > 0 for v in w2):
        return None
    w = [v.sqrt() for v in w2]
    m = [[None] * 3 for _ in range(3)]
    for i in range(3):
        m[i][i] = 1 / w2[i]
        for j in range(i + 1, 3):
            k = 3 - i - j
            m[i][j] = m[j][i] = -p[i] / w[j] - p[j] / w[i] + sq[k] / (w[i] * w[j])
    return m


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

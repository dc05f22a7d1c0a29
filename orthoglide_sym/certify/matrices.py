"""Enclosures of the matrix functions the proofs need, over points and boxes, from the generated arb code.

A matrix function takes one value per coordinate (an arb ball, an arb power series, or a Taylor
model) and returns a symmetric matrix as a tuple of rows; each is a generated function of
`generated/enclosures.py` (L = 1), possibly composed with a change of coordinates:

    gram_cartesian(p)      M = J^-1 J^-T at the tool point p (eq. 3, s = +1)
    inverse_cartesian(p)   N = J^T J at p
    gram_joint(rho)        M at the joint values rho (eq. 4, mode m = -1)
    inverse_joint(rho)     N at rho
    *_reciprocal(u)        the same of rho = 1/u (boxes in u = 1/rho keep the enclosures tight at small rho)

lambda_max(M)^(-1/2) is the smallest velocity transmission factor and lambda_max(N)^(1/2) the largest
(Section 4.3), det J^-1 (eq. 6) the manipulability.

What each primitive proves (for every point x of the box, c its centre, h its half-widths):
* `at_point(f, x)`: a ball matrix containing f(x) (x exact rationals).
* `derivatives(f, box)`: ball matrices containing d f / d x_k at every point of the box, one arb
  power series variable at a time, the other coordinates as balls over the box.
* `mean_value_deviation(f, box)`: ||f(x) - f(c)||_F <= the returned bound: the mean-value form in
  all variables, |f_ij(x) - f_ij(c)| <= sum_k |d f_ij / d x_k (box)| h_k.
* `taylor_model(f, box)`: f(x) = A(c) + sum_k G_k d_k + E(d), |E_ij(d)| <= E_ij, with A(c), G_k ball
  matrices containing f(c) and the partial derivatives at c, E the second-order and remainder terms
  of the Taylor models of `taylor`. Raises `Undefined` where the box leaves the function's domain
  (a singularity inside it, or enclosures too wide to exclude one).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from functools import cache
from typing import Any

from .balls import exact_ball, load_flint
from .boxes import Box, cube
from .intervals import Interval, intervals
from .spectra import frobenius
from .taylor import Taylor, Undefined, variables

MatrixFunction = Callable[[Sequence[Any]], Sequence[Sequence[Any]]]


@cache
def generated() -> Any:
    load_flint()
    from ..generated import enclosures

    return enclosures


def gram_cartesian(p: Sequence[Any]) -> Sequence[Sequence[Any]]:
    """M = J^-1 J^-T at the tool point p (generated: gram_from_point)."""
    return generated().gram_from_point(*p)  # type: ignore[no-any-return]


def inverse_cartesian(p: Sequence[Any]) -> Sequence[Sequence[Any]]:
    """N = J^T J at the tool point p (generated: inverse_gram_from_point)."""
    return generated().inverse_gram_from_point(*p)  # type: ignore[no-any-return]


def root_of_margin(margin: Any) -> Any:
    """s = sqrt(margin) of eq. (4); raises Undefined where the margin may be <= 0 (outside R_L, or too wide)."""
    if isinstance(margin, (Taylor, Interval)):
        return margin.sqrt()
    constant = margin.coeffs()[0] if isinstance(margin, load_flint().arb_series) else margin
    if not constant > 0:
        raise Undefined("the assembly margin of eq. (4) is not positive throughout")
    return margin.sqrt()


def _joint(name: str, rho: Sequence[Any]) -> Any:
    g = generated()
    return getattr(g, name)(*rho, root_of_margin(g.assembly_margin(*rho)))


def inside_cylinders(lo: Fraction, hi: Fraction) -> bool:
    """Is the cube [lo, hi]^3 inside the cylinders C_L of eq. (3), off the serial singularities: (rho_i - p_i)^2 > 0 everywhere?
    The squares (generated axial_squares_from_point, 1 - p_j^2 - p_k^2) are concave, so smallest at the corners."""
    g = generated()
    corners = cube(lo, hi).corners()
    return all(all(v > 0 for v in g.axial_squares_from_point(*(exact_ball(c) for c in corner))) for corner in corners)


def assembly_margin_at(rho: Sequence[Fraction]) -> Any:
    """A ball containing the assembly margin (B^2 - 4AC)/B^2 of eq. (4) at the exact joint values rho."""
    return generated().assembly_margin(*(exact_ball(v) for v in rho))


def assembly_margin_over(box: Box, reciprocal: bool = False) -> Any:
    """A ball containing the assembly margin over the joint box (over rho = 1/u for a box of u if `reciprocal`)."""
    try:
        x = variables(box.centre(), box.half_widths())
        m = generated().assembly_margin(*([1 / v for v in x] if reciprocal else x))
        return m.enclosure() if isinstance(m, Taylor) else m
    except Undefined:  # the box is too wide for the Taylor model: intervals
        x = intervals(box.bounds)
        return generated().assembly_margin(*([1 / v for v in x] if reciprocal else x)).ball()


JOINT_FUNCTIONS = {"M": "gram_from_joints", "N": "inverse_gram_from_joints", "w": "inverse_jacobian_det_from_joints", "K": ""}


def clipped_joint(kind: str, box: Box, reciprocal: bool = False) -> list[list[Any]] | None:
    """A ball matrix containing M ("M"), N ("N"), M (x) N ("K") or [[det J^-1]] ("w") over the assemblable part of the joint box
    (rho = 1/u for a box of u if `reciprocal`), or None when no point of the box is assemblable (margin < 0 on it).

    Plain ball evaluation with s = sqrt(margin) replaced by the ball [0, sqrt(max margin)]: valid on the part of
    the box inside R_L, where 0 <= s <= sqrt(max margin); loose (first order), for boxes straddling its boundary.
    """
    flint = load_flint()
    n = {"w": 1, "K": 9}.get(kind, 3)
    margin = assembly_margin_over(box, reciprocal)
    if margin < 0:
        return None
    if not margin.is_finite():
        return [[flint.arb("inf")] * n for _ in range(n)]
    high = flint.arb(margin.upper())
    s = flint.arb(0).union(high.sqrt()) if high > 0 else flint.arb(0)
    balls = box.balls()
    rho = [1 / v for v in balls] if reciprocal else list(balls)
    g = generated()
    try:
        if kind == "K":
            value = kronecker(g.gram_from_joints(*rho, s), g.inverse_gram_from_joints(*rho, s))
        else:
            value = getattr(g, JOINT_FUNCTIONS[kind])(*rho, s)
    except (ZeroDivisionError, ValueError):  # a denominator's ball holds 0: unbounded on the box
        return [[flint.arb("inf")] * n for _ in range(n)]
    out = [[value]] if kind == "w" else [list(row) for row in value]
    return out if _finite(out) else [[flint.arb("inf")] * n for _ in range(n)]


def gram_joint(rho: Sequence[Any]) -> Sequence[Sequence[Any]]:
    """M at the joint values rho (generated: gram_from_joints, s = sqrt(assembly_margin))."""
    return _joint("gram_from_joints", rho)  # type: ignore[no-any-return]


def inverse_joint(rho: Sequence[Any]) -> Sequence[Sequence[Any]]:
    """N at the joint values rho (generated: inverse_gram_from_joints)."""
    return _joint("inverse_gram_from_joints", rho)  # type: ignore[no-any-return]


def gram_joint_reciprocal(u: Sequence[Any]) -> Sequence[Sequence[Any]]:
    """M at the joint values rho = 1/u."""
    return gram_joint([1 / v for v in u])


def inverse_joint_reciprocal(u: Sequence[Any]) -> Sequence[Sequence[Any]]:
    """N at the joint values rho = 1/u."""
    return inverse_joint([1 / v for v in u])


def manipulability_cartesian(p: Sequence[Any]) -> Sequence[Sequence[Any]]:
    """[[det J^-1]] at the tool point p, a 1 x 1 matrix (generated: inverse_jacobian_det_from_point)."""
    return ((generated().inverse_jacobian_det_from_point(*p),),)


def manipulability_joint(rho: Sequence[Any]) -> Sequence[Sequence[Any]]:
    """[[det J^-1]] at the joint values rho (generated: inverse_jacobian_det_from_joints)."""
    return ((_joint("inverse_jacobian_det_from_joints", rho),),)


def manipulability_joint_reciprocal(u: Sequence[Any]) -> Sequence[Sequence[Any]]:
    return manipulability_joint([1 / v for v in u])


def kronecker(a: Sequence[Sequence[Any]], b: Sequence[Sequence[Any]]) -> tuple[tuple[Any, ...], ...]:
    """The Kronecker product a (x) b of two symmetric matrices (symmetric; each product computed once).

    For positive semidefinite a, b its eigenvalues are the products lambda_i(a) lambda_j(b), so
    lambda_max(M (x) N) = lambda_max(M) lambda_max(N) = cond(J^-1)^2 (eq. 13)."""
    n, m = len(a), len(b)
    size = n * m
    cache: dict[tuple[int, int], Any] = {}
    for r in range(size):
        for c in range(r, size):
            cache[r, c] = a[r // m][c // m] * b[r % m][c % m]
    return tuple(tuple(cache[min(r, c), max(r, c)] for c in range(size)) for r in range(size))


def condition_cartesian(p: Sequence[Any]) -> Sequence[Sequence[Any]]:
    """M (x) N at the tool point p: lambda_max is cond(J^-1)^2."""
    return kronecker(gram_cartesian(p), inverse_cartesian(p))


def condition_joint(rho: Sequence[Any]) -> Sequence[Sequence[Any]]:
    """M (x) N at the joint values rho (s = sqrt(margin) shared)."""
    g = generated()
    s = root_of_margin(g.assembly_margin(*rho))
    return kronecker(g.gram_from_joints(*rho, s), g.inverse_gram_from_joints(*rho, s))


def condition_joint_reciprocal(u: Sequence[Any]) -> Sequence[Sequence[Any]]:
    """M (x) N at the joint values rho = 1/u."""
    return condition_joint([1 / v for v in u])


# --------------------------------------------------------------------------- enclosures


def _finite(matrix: Sequence[Sequence[Any]]) -> bool:
    return all(e.is_finite() for row in matrix for e in row)


def at_point(f: MatrixFunction, x: Sequence[Fraction]) -> list[list[Any]] | None:
    """A ball matrix containing f(x), x exact; None where f is not defined (or not finite) at x."""
    try:
        a = [list(row) for row in f([exact_ball(v) for v in x])]
    except (ZeroDivisionError, ValueError, Undefined):
        return None
    return a if _finite(a) else None


def derivatives(f: MatrixFunction, box: Box) -> dict[int, list[list[Any]]] | None:
    """{k: ball matrix containing d f / d x_k over the box} for the free coordinates (None if undefined there)."""
    flint = load_flint()
    balls = box.balls()
    out = {}
    for k in box.free():
        args = [flint.arb_series([b, 1], prec=2) if i == k else b for i, b in enumerate(balls)]
        try:
            series = f(args)
        except (ZeroDivisionError, ValueError, Undefined):
            return None
        d = [[_coefficient(e, 1) for e in row] for row in series]
        if not _finite(d):
            return None
        out[k] = d
    return out


def _coefficient(e: Any, n: int) -> Any:
    """The n-th coefficient of a power series (0 for an entry that does not depend on the series variable)."""
    flint = load_flint()
    if not isinstance(e, flint.arb_series):
        return flint.arb(0)
    coeffs = e.coeffs()
    return coeffs[n] if len(coeffs) > n else flint.arb(0)


def mean_value_deviation(f: MatrixFunction, box: Box) -> Any:
    """A bound of ||f(x) - f(c)||_F over the box by the mean-value form in all variables (+inf if undefined)."""
    flint = load_flint()
    d = derivatives(f, box)
    if d is None:
        return flint.arb("inf")
    h = [exact_ball(v) for v in box.half_widths()]
    first = next(iter(d.values()), None)
    if first is None:
        return flint.arb(0)
    n = len(first)
    bound = [[sum((d[k][i][j].abs_upper() * h[k] for k in d), flint.arb(0)) for j in range(n)] for i in range(n)]
    return frobenius(bound)


@dataclass
class TaylorMatrix:
    """f(c + d) = centre + sum_k slopes[k] d_k + E(d), |E_ij| <= error[i][j], |d_k| <= h_k (k over the free coordinates)."""

    box: Box
    centre: list[list[Any]]
    slopes: dict[int, list[list[Any]]]
    error: list[list[Any]]

    def error_norm(self) -> Any:
        """||E(d)||_F <= this for every d of the box."""
        return frobenius(self.error)

    def linear(self, d: Sequence[Fraction]) -> list[list[Any]]:
        """The ball matrix centre + sum_k slopes[k] d_k at the offset d (exact) from the centre."""
        n = len(self.centre)
        out = [list(row) for row in self.centre]
        for k, s in self.slopes.items():
            if d[k]:
                dk = exact_ball(d[k])
                for i in range(n):
                    for j in range(n):
                        out[i][j] = out[i][j] + s[i][j] * dk
        return out

    def enclosure(self) -> list[list[Any]]:
        """A ball matrix containing f over the whole box."""
        flint = load_flint()
        h = [exact_ball(v) for v in self.box.half_widths()]
        n = len(self.centre)
        spread = [[self.error[i][j] + sum((s[i][j].abs_upper() * h[k] for k, s in self.slopes.items()), flint.arb(0)) for j in range(n)] for i in range(n)]
        return [[self.centre[i][j] + flint.arb(0, spread[i][j]) for j in range(n)] for i in range(n)]


def taylor_model(f: MatrixFunction, box: Box) -> TaylorMatrix:
    """The Taylor model of f over the box (see the module docstring); raises Undefined outside f's domain."""
    free = box.free()
    try:
        values = f(variables(box.centre(), box.half_widths()))
    except (ZeroDivisionError, ValueError) as exc:
        raise Undefined(str(exc)) from None
    n = len(values)
    centre = [[_value(values[i][j]) for j in range(n)] for i in range(n)]
    slopes = {k: [[_slope(values[i][j], m) for j in range(n)] for i in range(n)] for m, k in enumerate(free)}
    error = [[_error(values[i][j]) for j in range(n)] for i in range(n)]
    if not (_finite(centre) and _finite(error) and all(_finite(s) for s in slopes.values())):
        raise Undefined("the Taylor model is not finite on the box")
    return TaylorMatrix(box, centre, slopes, error)


def _value(e: Any) -> Any:
    return e.v if isinstance(e, Taylor) else e


def _slope(e: Any, m: int) -> Any:
    return e.g[m] if isinstance(e, Taylor) else load_flint().arb(0)


def _error(e: Any) -> Any:
    return e.quad() + e.r if isinstance(e, Taylor) else load_flint().arb(0)

"""Points approaching the serial and parallel singularities (eqs. 1, 3-8, 13, 15; Section 5.2).

Each property draws a point ON a singular surface -- a cylinder of C_L (a radicand of eq. 3
vanishes: the serial singularity), the border of R_L (B^2 = 4AC in eq. 4) or its Cartesian image
det J^-1 = 0 (eq. 6), the ends of the Q-axis interval chi in (-1/2, 1) -- and moves off it by t
in [1e-14, 1e-2] (relative to L), to either side. Every public function must then return finite
values agreeing with a 50-digit mpmath reference at the same float input, to a tolerance scaled
by the condition number, or raise the documented OrthoglideError, and that only within
SINGULAR_TOLERANCE of the surface. NaN and numpy warnings are failures (warnings are errors).
"""

import math
from typing import NamedTuple

import mpmath
import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from orthoglide_sym import indices, jacobian, kinematics, qaxis, workspace
from orthoglide_sym.errors import InputError, OrthoglideError, OutsideWorkspaceError, SingularPoseError

from . import mp_model
from .strategies import unit

pytestmark = pytest.mark.filterwarnings("error")

EPS = float(np.finfo(float).eps)
TOL = kinematics.SINGULAR_TOLERANCE
DPS = 50
C = 16  # rounding errors allowed, in units of eps times the condition number

lengths = st.floats(-3.0, 3.0).map(lambda e: 10.0**e)  # L in [1e-3, 1e3]
distances = st.floats(-14.0, -2.0).map(lambda e: 10.0**e)  # t, relative to L
sides = st.sampled_from((-1, 1))  # -1: towards the regular side (inside C_L, R_L or W0)
directions = st.tuples(*[st.floats(0.1, 1.0)] * 3)  # positive joint-space rays


# --- outcomes ---------------------------------------------------------------------------------


def outcome(call):
    """(result, None) or (None, the OrthoglideError subclass raised); any other exception propagates."""
    try:
        return call(), None
    except OrthoglideError as error:
        return None, type(error)


def allowed(measure, slack):
    """Outcomes documented for an exact regularity measure (a radicand of eq. 3 over L^2, |det J^-1|,
    the margin of eq. 4), the runtime's float estimate of it being within `slack`: a result (None)
    above TOL, SingularPoseError within TOL of 0, OutsideWorkspaceError below -TOL."""
    lo, hi = measure - slack, measure + slack
    return {kind for kind, ok in ((None, hi > TOL), (SingularPoseError, lo <= TOL and hi >= -TOL), (OutsideWorkspaceError, lo < -TOL)) if ok}


# --- 50-digit references ----------------------------------------------------------------------


class Pose(NamedTuple):
    """Exact quantities at a float tool point: the smallest radicand of eq. (3) over L^2, and (None
    outside C_L) J^-1 of eq. (5), its determinant (6), its singular values (descending)."""

    radicand: mpmath.mpf
    jinv: mpmath.matrix | None = None
    det: mpmath.mpf | None = None
    sigma: tuple[float, float, float] | None = None

    @property
    def condition(self):
        """Condition number of the pose: L^2 over the radicand (serial side), sigma1/sigma3 (parallel side)."""
        return max(float(1 / self.radicand), self.sigma[0] / self.sigma[2])


def pose(p, L):
    """The Pose at the float point p, branch (+1, +1, +1) of eq. (3)."""
    with mpmath.workdps(DPS):
        q, L2 = [mpmath.mpf(float(x)) for x in p], mpmath.mpf(L) ** 2
        radicands = [L2 - sum(q[j] ** 2 for j in range(3) if j != i) for i in range(3)]
        if min(radicands) <= 0:
            return Pose(min(radicands) / L2)
        rho = [q[i] + mpmath.sqrt(radicands[i]) for i in range(3)]
        jinv = mpmath.matrix([[(q[j] - (rho[i] if j == i else 0)) / (q[i] - rho[i]) for j in range(3)] for i in range(3)])
        sigma = sorted((float(s) for s in mpmath.svd_r(jinv, compute_uv=False)), reverse=True)
        return Pose(min(radicands) / L2, jinv, mpmath.det(jinv), tuple(sigma))


def direct(rho, L, m=-1):
    """Eq. (4) at 50 digits: (p, margin (B^2 - 4AC)/B^2, sum of |terms| of the margin)."""
    with mpmath.workdps(DPS):
        r, L = [mpmath.mpf(x) for x in rho], mpmath.mpf(L)
        A = (r[0] * r[1]) ** 2 + (r[0] * r[2]) ** 2 + (r[1] * r[2]) ** 2
        B = (r[0] * r[1] * r[2]) ** 2
        C4 = (sum(x**2 for x in r) - 4 * L**2) * B  # 4C
        t = (-B + m * mpmath.sqrt(max(B**2 - A * C4, 0))) / (2 * A)
        terms = [4 * L**2 / x**2 for x in r] + [-((r[i] / r[j]) ** 2) for i in range(3) for j in range(3) if i != j] + [-2]
        return [x / 2 + t / x for x in r], sum(terms), sum(abs(x) for x in terms)


def direct_det(rho, L, m=-1):
    """(margin, |det J^-1|) at the exact solution of eq. (4) for the doubles rho, L, at 50 digits (det 0 outside R_L)."""
    with mpmath.workdps(DPS):
        p, margin, _ = direct(rho, L, m)
        r = [mpmath.mpf(float(x)) for x in rho]
        numerator = r[0] * r[1] * r[2] * (sum(x / y for x, y in zip(p, r)) - 1)  # eq. (6)
        return margin, abs(numerator / mpmath.fprod(x - y for x, y in zip(p, r))) if margin >= 0 else mpmath.mpf(0)


def documented_dk(margin, det, scale):
    """Outcomes documented for eq. (4) at joint values whose exact margin and |det J^-1| these are: OutsideWorkspaceError
    outside R_L, SingularPoseError where |det J^-1| <= TOL, else a result; a band of C eps relative around TOL, and of
    1e-28 of the margin's terms around the border (the compensated evaluation's own error), allows either neighbour."""
    near = lambda a, b, band: abs(a - b) <= band
    outcomes = set()
    if margin < 0 or near(margin, 0, 1e-28 * scale):
        outcomes.add(OutsideWorkspaceError)
    if margin >= 0 or near(margin, 0, 1e-28 * scale):
        if det <= TOL or near(det, TOL, C * EPS * TOL):
            outcomes.add(SingularPoseError)
        if det > TOL or near(det, TOL, C * EPS * TOL):
            outcomes.add(None)
    return outcomes


def joint_sigma(rho):
    """Singular values of J^-1 (descending) at unit joint values rho, assembly mode m = -1."""
    with mpmath.workdps(DPS):
        p, _, _ = direct(rho, 1)
        jinv = mpmath.matrix([[(p[j] - (rho[i] if j == i else 0)) / (p[i] - rho[i]) for j in range(3)] for i in range(3)])
        return sorted(mpmath.svd_r(jinv, compute_uv=False), reverse=True)


def residual(p, rho, L):
    """Largest |(p - rho_i e_i)^2 - L^2| / L^2 of eq. (1) at float p, rho, exactly."""
    with mpmath.workdps(DPS):
        q, r, L2 = [mpmath.mpf(float(x)) for x in p], [mpmath.mpf(float(x)) for x in rho], mpmath.mpf(L) ** 2
        return float(max(abs(sum((q[j] - (r[i] if j == i else 0)) ** 2 for j in range(3)) - L2) for i in range(3)) / L2)


def documented(p, L, ref):
    """Outcomes documented for the functions of J at p: inverse_kinematics's (their first step), then,
    once J^-1 exists, a result unless |det J^-1| <= TOL (to rounding: C eps cond |det|)."""
    _, first = outcome(lambda: kinematics.inverse_kinematics(p, L))
    if first is not None or ref.det is None:
        return {first}
    return allowed(abs(ref.det), C * EPS * ref.condition * abs(ref.det))


def check_jacobians(p, L):
    """jacobian.inverse_jacobian and jacobian.jacobian at p: the documented outcomes, and if results, the exact
    J^-1 entrywise to C eps L^2/radicand (above the subnormal range) and the exact J normwise to C eps times
    the condition number."""
    ref = pose(p, L)
    jinv, error = outcome(lambda: jacobian.inverse_jacobian(p, L))
    assert error in documented(p, L, ref._replace(det=None))
    J, error = outcome(lambda: jacobian.jacobian(p, L))
    assert error in documented(p, L, ref), (p, L, ref.det)
    with mpmath.workdps(DPS):
        if jinv is not None:
            exact = np.array(ref.jinv.tolist(), dtype=float)
            assert np.all(np.abs(jinv - exact) <= C * EPS * float(1 / ref.radicand) * np.abs(exact) + np.finfo(float).tiny)
        if J is not None:
            exact = ref.jinv**-1
            assert float(mpmath.mnorm(mpmath.matrix(J.tolist()) - exact, "f") / mpmath.mnorm(exact, "f")) <= C * EPS * ref.condition


def check_factors(p, L):
    """workspace.transmission_factors at p: the documented outcome, and if a result, 1/sigma of the exact
    J^-1 to C eps times the condition number, and of numpy.linalg.svd of jacobian.inverse_jacobian to
    C eps sigma1/sigma (svd's own accuracy)."""
    ref = pose(p, L)
    factors, error = outcome(lambda: workspace.transmission_factors(p, L))
    assert error in documented(p, L, ref), (p, L, float(ref.radicand), ref.det)
    if factors is None:
        return None
    assert np.all(np.isfinite(factors)) and np.all(np.diff(factors) >= -C * EPS * ref.condition * factors[1:])  # ascending to rounding
    np.testing.assert_allclose(factors, 1 / np.array(ref.sigma), rtol=C * EPS * ref.condition)
    sigma = np.linalg.svd(jacobian.inverse_jacobian(p, L), compute_uv=False)
    assert np.all(np.abs(factors * sigma - 1) <= C * EPS * sigma[0] / sigma), (factors, 1 / sigma)
    return factors


# --- the surfaces -----------------------------------------------------------------------------


@st.composite
def cylinder_points(draw):
    """(surface, L, t, side): a point of the cylinder p_k^2 + p_l^2 = L^2 (axis j) inside the two others."""
    L, t, side, j = draw(lengths), draw(distances), draw(sides), draw(st.sampled_from(range(3)))
    phi = draw(st.floats(0.0, 2 * math.pi))
    surface = np.empty(3)
    surface[(j + 1) % 3], surface[(j + 2) % 3] = L * math.cos(phi), L * math.sin(phi)
    surface[j] = draw(unit) * L * min(abs(math.cos(phi)), abs(math.sin(phi)))
    return surface, L, t, side


def border(v, L):
    """The point s v of the border of R_L on the ray of direction v > 0: the margin of eq. (4) vanishes
    at s = 2L / sqrt(|v|^2 - 1/sum(v^-2))."""
    with mpmath.workdps(DPS):
        v = [mpmath.mpf(x) for x in v]
        s = 2 * mpmath.mpf(L) / mpmath.sqrt(sum(x**2 for x in v) - 1 / sum(1 / x**2 for x in v))
        return [s * x for x in v]


@st.composite
def flat_singularity_points(draw):
    """(surface, normal, L, t, side): a point of det J^-1 = 0 in the first octant (the image of the
    border of R_L, where both assembly modes meet) and the unit normal towards m = +1."""
    L, t, side = draw(lengths), draw(distances), draw(sides)
    with mpmath.workdps(DPS):
        surface, _, _ = direct(border(draw(directions), L), L)
        L2 = mpmath.mpf(L) ** 2

        def numerator(q):  # rx ry rz (px/rx + py/ry + pz/rz - 1) on the branch (+1, +1, +1): eq. (6), sign m
            rho = [q[i] + mpmath.sqrt(L2 - sum(q[j] ** 2 for j in range(3) if j != i)) for i in range(3)]
            return rho[0] * rho[1] * rho[2] * (sum(q[i] / rho[i] for i in range(3)) - 1)

        grad = [mpmath.diff(lambda h, i=i: numerator([x + h * (j == i) for j, x in enumerate(surface)]), 0) for i in range(3)]
        norm = mpmath.sqrt(sum(g**2 for g in grad))
        return surface, [g / norm for g in grad], L, t, side


def off_flat(surface, normal, L, t):
    """The float point at distance t L from the surface point along the normal."""
    with mpmath.workdps(DPS):
        return np.array([float(s + t * L * n) for s, n in zip(surface, normal)])


# --- serial singularity: the cylinders C_L ----------------------------------------------------


@given(cylinder_points(), st.tuples(*[sides] * 3))
def test_inverse_kinematics_near_the_cylinders(sample, branch):
    """Eq. (3): an answer exactly where every radicand exceeds TOL L^2 (to rounding), satisfying eq. (1)
    to rounding with rho_i - p_i of sign s_i; elsewhere SingularPoseError or OutsideWorkspaceError."""
    surface, L, t, side = sample
    p = surface * (1 + side * t)
    expected = allowed(pose(p, L).radicand, C * EPS)
    rho, error = outcome(lambda: kinematics.inverse_kinematics(p, L, branch))
    if error is not None:
        assert error in (SingularPoseError, OutsideWorkspaceError) and expected != {None}
        return
    assert None in expected
    assert np.all(np.isfinite(rho))
    assert residual(p, rho, L) <= C * EPS
    assert tuple(np.sign(rho - p)) == branch


@example(sample=(np.array([0.0, 1.0, 0.0]), 1.0, 1e-13, 1))  # found: OutsideWorkspaceError within the tolerance beyond L e_y
@given(cylinder_points())
def test_inverse_kinematics_names_the_singularity_within_its_tolerance(sample):
    """Eq. (3): SingularPoseError wherever the smallest radicand lies within TOL L^2 of 0, OutsideWorkspaceError
    only below -TOL L^2 (SINGULAR_TOLERANCE), whichever coordinate makes it so."""
    surface, L, t, side = sample
    p = surface * (1 + side * t)
    ref = pose(p, L)
    _, error = outcome(lambda: kinematics.inverse_kinematics(p, L))
    assert error in allowed(ref.radicand, C * EPS), (p, L, float(ref.radicand))


@given(cylinder_points())
def test_jacobians_near_the_cylinders(sample):
    """Eq. (5): J^-1 entrywise, and J = (J^-1)^-1 normwise, to C eps times the conditioning, where
    the row of the bar turning orthogonal to its axis grows like L/sqrt(radicand)."""
    surface, L, t, side = sample
    p = surface * (1 + side * t)
    check_jacobians(p, L)


@given(cylinder_points())
def test_smallest_factor_vanishes_at_the_cylinders(sample):
    """Section 4.3: lambda_min = 1/sigma_max(J^-1) -> 0 like sqrt(radicand) ~ sqrt(t): it halves when t is quartered."""
    surface, L, t, side = sample
    far = check_factors(surface * (1 + side * t), L)
    near, _ = outcome(lambda: workspace.transmission_factors(surface * (1 + side * t / 4), L))
    if far is not None and near is not None:
        assert near[0] < far[0]
        if t <= 1e-6:
            assert 0.45 < near[0] / far[0] < 0.55


# --- parallel singularity: the border of R_L and det J^-1 = 0 ---------------------------------


@given(directions, lengths, distances, sides, sides)
def test_direct_kinematics_near_the_border_of_r_l(v, L, t, side, mode):
    """Eq. (4) at rho = (1 + side t) rho_s, rho_s on the border of R_L: the documented outcome of the exact solution
    of the given doubles (SingularPoseError only where its |det J^-1| <= TOL, a quantity linear in the distance to the
    border); p equals that solution to C eps L (the discriminant is evaluated compensated), satisfies eq. (1) to
    rounding, lies on the side m = sgn(px/rx + py/ry + pz/rz - 1) asked for, and IK returns rho to rounding;
    InputError beyond rho = 2L."""
    with mpmath.workdps(DPS):
        rho = np.array([float(x * (1 + side * t)) for x in border(v, L)])
    exact, _, scale = direct(rho, L, mode)
    margin, det = direct_det(rho, L, mode)
    p, error = outcome(lambda: kinematics.direct_kinematics(rho, L, mode))
    if np.any(rho > 2 * L):  # beyond the joint limit (2), rho_s being close to it
        assert error is InputError
        return
    assert error in documented_dk(margin, det, scale), (rho, L, float(margin), float(det))
    if p is not None:
        assert np.all(np.isfinite(p))
        np.testing.assert_allclose(p, [float(x) for x in exact], rtol=0, atol=C * EPS * L)
        assert residual(p, rho, L) <= C * EPS
        assert np.sign(np.sum(p / rho) - 1) == mode
        back = kinematics.inverse_kinematics(p, L, tuple(int(s) for s in np.sign(rho - p)))
        np.testing.assert_allclose(back, rho, rtol=0, atol=4 * C * EPS * L)


@given(flat_singularity_points())
def test_jacobians_near_the_flat_singularity(sample):
    """Eqs. (5)-(6): J^-1 stays regular entrywise; J grows like 1/t and matches the exact inverse to
    C eps times cond(J^-1); SingularPoseError only where |det J^-1| <= TOL."""
    surface, normal, L, t, side = sample
    p = off_flat(surface, normal, L, side * t)
    check_jacobians(p, L)


@given(flat_singularity_points())
def test_largest_factor_grows_at_the_flat_singularity(sample):
    """Section 4.3: lambda_max = 1/sigma_min(J^-1) grows like 1/t on both sides: it doubles when t is halved."""
    surface, normal, L, t, side = sample
    far = check_factors(off_flat(surface, normal, L, side * t), L)
    near, _ = outcome(lambda: workspace.transmission_factors(off_flat(surface, normal, L, side * t / 2), L))
    if far is not None and near is not None:
        assert near[2] > far[2]
        if t <= 1e-6:
            assert 1.9 < near[2] / far[2] < 2.1


# --- global indices (Section 5.2) -------------------------------------------------------------


def point_indices(lo, hi):
    """(mu_min, mu_max) over those of the paper's points Q+-, R+-, S+- of the unit box that are assemblable
    (margin of eq. 4 > 0), at 50 digits."""
    with mpmath.workdps(DPS):
        points = [rho for r in (mpmath.mpf(lo), mpmath.mpf(hi)) for rho in ((r, r, r), mp_model.r_point(r), mp_model.s_point(r))]
        sigmas = [joint_sigma(rho) for rho in points if direct(rho, 1)[1] > 0]
        return min(1 / s[0] for s in sigmas), max(1 / s[2] for s in sigmas)


def in_box(result, where):
    """A point of the joint box, to the rounding of where = (unit joint values) L."""
    return all(result.rho_min * (1 - 4 * EPS) <= x <= result.rho_max * (1 + 4 * EPS) for x in where)


def check_mu_min(result, L, bound, conditioning):
    """mu_min is the smallest factor at where_min (in the box) and at most `bound`, the point-formula value,
    to 1e-9 plus C eps times `conditioning`, that of mu_min (d ln mu_min / d ln rho_max or rho_min)."""
    assert in_box(result, result.where_min)
    rel = 1e-9 + C * EPS * conditioning
    with mpmath.workdps(DPS):
        at = 1 / joint_sigma([mpmath.mpf(x) / L for x in result.where_min])[0]
    assert result.mu_min == pytest.approx(float(at), rel=rel)
    assert result.mu_min <= float(bound) * (1 + rel)


@settings(max_examples=20)
@given(st.floats(0.1, 0.99), lengths, distances, sides)
def test_global_indices_as_rho_max_approaches_the_flat_singularity(lo, L, t, side):
    """Claim sec5.2-singular: W_rho meets det J^-1 = 0 iff rho_max >= sqrt(3/2) L (Q+ reaches P2, Table 1).
    Below, mu_max ~ 1/sqrt(t) equals the point formula to 1e-6 plus C eps times its conditioning
    d ln mu_max / d ln rho_max ~ 1/(2t); above, mu_max is None and singular is True."""
    with mpmath.workdps(DPS):
        hi = float(mpmath.sqrt(1.5) * (1 + side * t) * L)
        unit_hi = mpmath.mpf(hi) / L
        beyond = unit_hi >= mpmath.sqrt(1.5)
        h = mpmath.mpf(10) ** -25
        (low, high), moved = point_indices(lo, unit_hi), point_indices(lo, unit_hi * (1 - h))
        conditioning = [float(abs(mpmath.log(b / a)) / h) for a, b in zip((low, high), moved)]
    result = indices.global_indices(lo * L, hi, L)
    check_mu_min(result, L, low, conditioning[0])
    assert result.singular == beyond
    if beyond:
        assert result.mu_max is None and result.critical_max is None and result.where_max is None
        return
    assert math.isfinite(result.mu_max) and in_box(result, result.where_max)
    assert result.mu_max == pytest.approx(float(high), rel=1e-6 + C * EPS * conditioning[1])


@settings(max_examples=20)
@given(st.floats(-2.0, 2.0), st.floats(1.01, 1.2), lengths)
def test_global_indices_as_rho_min_approaches_its_floor(exponent, hi, L):
    """Section 5.2 as rho_min -> 0: mu_min ~ sqrt(rho_min/L) (face point S-, bars y, z turning orthogonal
    to their axes) and mu_max ~ L/(sqrt(2) rho_min) (edge point R-), both finite down to
    RHO_MIN_FLOOR L and to 1e-6 of the references; InputError below the floor."""
    floor = indices.RHO_MIN_FLOOR
    lo = floor * 10**exponent * L  # from floor/100 to 100 floor, times L
    result, error = outcome(lambda: indices.global_indices(lo, hi * L, L))
    if abs(lo / (floor * L) - 1) > 1e-12:
        assert error is (InputError if lo < floor * L else None), (lo, L)
    if result is None:
        return
    low, high = point_indices(lo / L, hi)
    check_mu_min(result, L, low, 1)  # mu_min ~ sqrt(rho_min): conditioning 1/2
    assert result.mu_max == pytest.approx(float(high), rel=1e-6)
    if lo <= 1e-3 * L:
        assert 0.99 < result.mu_min / math.sqrt(lo / L) <= 1
        assert 0.70 < result.mu_max * lo / L < 0.71


# --- the ends of the Q-axis interval (Section 3.2, Table 1) -----------------------------------


ends = st.sampled_from(((-0.5, 1), (1.0, -1)))  # (end of the interval, direction into it)


@given(ends, distances, sides, lengths)
def test_qaxis_point_near_the_ends_of_the_interval(end, t, side, L):
    """chi -> -1/2 (P2: 1 + 2chi -> 0, lambda_max and cond ~ 1/t) and chi -> 1 (P1: rho -> 0, 1 - chi -> 0):
    eqs. (7), (8), (13), (15) match the singular values of the 50-digit matrix (7); (p, p, p), (rho, rho, rho)
    satisfy eq. (1); transmission_factors at (p, p, p) agrees where it answers. InputError at and beyond the ends."""
    value, inward = end
    chi = value - side * inward * t  # side -1: inside (-1/2, 1)
    point, error = outcome(lambda: qaxis.qaxis_point(chi, L))
    assert error is (None if -0.5 < chi < 1 else InputError)
    if point is None:
        return
    with mpmath.workdps(DPS):
        x = mpmath.mpf(chi)
        sigma = [float(s) for s in sorted(mpmath.svd_r(mpmath.matrix([[1 if i == j else x for j in range(3)] for i in range(3)]), compute_uv=False))]
    exact = {"transmission_min": 1 / sigma[2], "transmission_max": 1 / sigma[0], "condition": sigma[2] / sigma[0], "manipulability": math.prod(sigma)}
    for name, want in exact.items():
        assert getattr(point, name) == pytest.approx(want, rel=C * EPS), name
    assert residual([point.p] * 3, [point.rho] * 3, L) <= C * EPS and point.rho > 0
    factors = check_factors(np.full(3, point.p), L)
    if factors is not None:
        ref = pose(np.full(3, point.p), L)
        np.testing.assert_allclose(factors[[0, 2]], [point.transmission_min, point.transmission_max], rtol=C * EPS * ref.condition)


@example(end=(1.0, -1), t=0.01, L=1.0)  # found: lambda_max below lambda_mid by ~40 eps near P1
@given(ends, distances, lengths)
def test_transmission_factors_are_ascending_on_the_qaxis(end, t, L):
    """Section 4.3: the factors come ascending (documented), also where two coincide exactly: 1/(1 - chi) twice
    on the Q-axis (eq. 15), here towards P1 and P2."""
    value, inward = end
    p = qaxis.qaxis_point(value + inward * t, L).p
    factors, _ = outcome(lambda: workspace.transmission_factors(np.full(3, p), L))
    assert factors is None or np.all(np.diff(factors) >= 0), factors

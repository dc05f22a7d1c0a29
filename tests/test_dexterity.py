"""Section 4 (eqs. 8-16) against numpy.linalg.svd of the generated inverse Jacobian (5).

The whole-workspace statements (9), (11), (14) are Hypothesis properties over W0, asserting
what the derivations found to be true; the Q-axis formulas and the chi ranges are checked
against singular values at Q-axis points and against mpmath.polyroots of the cubic (10).
"""

import mpmath
import numpy as np
import sympy as sp
from hypothesis import example, given, target
from hypothesis import strategies as st
from orthoglide_sym.generated import dexterity as gd
from orthoglide_sym.generated import jacobian as gj
from orthoglide_sym.generated import kinematics as gk

from derivations import printed
from orthoglide_sym import claims

from .binding import qaxis_binding
from .strategies import link_lengths, workspace_points

qaxis_chi = st.floats(-0.49, 0.99, allow_nan=False)
below_one = st.floats(0.01, 0.99, allow_nan=False)
above_one = st.floats(1.01, 20.0, allow_nan=False)
near_p0 = st.tuples(*[st.floats(-0.28, 0.28, allow_nan=False)] * 3)  # |p| < L/2, inside W0


def inverse_jacobian(p, rho):
    return gj.inverse_jacobian(*p, *rho)


def singular_values(p, rho):
    """Descending singular values of J^-1 at (p, rho): the reference for every check here."""
    return np.linalg.svd(inverse_jacobian(p, rho), compute_uv=False)


def qaxis_pose(chi, L=1.0):
    return np.full(3, gj.qaxis_p_from_chi(chi, L)), np.full(3, gj.qaxis_rho_from_chi(chi, L))


def pose(p, L=1.0):
    return np.asarray(p, float), np.array(gk.inverse_kinematics(*p, L, 1, 1, 1))


def away_from_p0(sample, radius=1e-3):
    p, rho, L = sample
    return np.linalg.norm(p) > radius * L


# A W0 point close to the sphere corner L(-1,1,1)/sqrt(3), where sigma_min(J^-1) -> 1 (eq14 evidence)
NEAR_CORNER = (*pose(0.999 * np.array([-1.0, 1.0, 1.0]) / np.sqrt(3)), 1.0)


# eq. (8)-(10): manipulability


@given(qaxis_chi, link_lengths)
def test_qaxis_manipulability_is_the_product_of_singular_values(chi, L):
    np.testing.assert_allclose(gd.qaxis_manipulability(chi), np.prod(singular_values(*qaxis_pose(chi, L))), rtol=1e-11)


@given(qaxis_chi.filter(lambda c: abs(c) > 1e-3))
def test_manipulability_on_the_qaxis_is_below_one_except_at_the_isotropic_point(chi):
    """eq9, domain-restricted: true on the Q-axis."""
    assert np.prod(singular_values(*qaxis_pose(chi))) < 1
    np.testing.assert_allclose(np.prod(singular_values(*qaxis_pose(0.0))), 1, rtol=1e-15)


@given(st.floats(0.01, 0.7), link_lengths)
def test_manipulability_exceeds_one_off_the_qaxis(a, L):
    """eq9 counterexamples: det J^-1 > 1 at p = (a, -a, 0) L, where px py + px pz + py pz < 0."""
    assert np.prod(singular_values(*pose(np.array([a, -a, 0]) * L, L))) > 1


@given(st.floats(-0.99, 0.99), st.sampled_from(range(3)))
def test_manipulability_is_one_on_the_coordinate_axes(a, axis):
    p = np.zeros(3)
    p[axis] = a
    np.testing.assert_allclose(np.prod(singular_values(*pose(p))), 1, rtol=1e-12)


@given(near_p0, link_lengths)
def test_manipulability_near_p0_is_a_saddle(u, L):
    """det J^-1 = 1 - (px py + px pz + py pz)/L^2 + O(|p|^3): the Hessian found for eq9."""
    p = np.array(u) * L
    quadratic = 1 - (p[0] * p[1] + p[0] * p[2] + p[1] * p[2]) / L**2
    r = np.linalg.norm(u)
    assert abs(np.prod(singular_values(*pose(p, L))) - quadratic) <= 2 * r**3 + 1e-12


@given(st.floats(0.001, 0.999))
def test_manipulability_chi_range_matches_mpmath_polyroots(Delta):
    """Reference: the roots of 2 chi^3 - 3 chi^2 + (1 - Delta) by mpmath.polyroots (50 digits)."""
    with mpmath.workdps(50):
        roots = sorted(float(mpmath.re(r)) for r in mpmath.polyroots([2, -3, 0, 1 - mpmath.mpf(Delta)], maxsteps=200, extraprec=200))
    inside = [r for r in roots if -0.5 < r < 1]
    assert len(inside) == 2 and roots[2] > 1
    np.testing.assert_allclose(gd.chi_range_from_manipulability(Delta), inside, rtol=0, atol=1e-12)


@given(st.floats(0.001, 0.999))
def test_manipulability_reaches_delta_at_both_ends(Delta):
    for chi in gd.chi_range_from_manipulability(Delta):
        np.testing.assert_allclose(np.prod(singular_values(*qaxis_pose(chi))), Delta, rtol=1e-9)


def test_printed_chi2_is_the_root_beyond_the_singularity():
    """eq10-roots: the printed 0.5 + cos(phi/3 - pi/3) is a root of (10), but in (1, 1.5)."""
    Delta = np.linspace(0.01, 0.99, 50)
    phi = np.arccos(1 - 2 * Delta)
    printed_chi2 = 0.5 + np.cos(phi / 3 - np.pi / 3)
    np.testing.assert_allclose(2 * printed_chi2**3 - 3 * printed_chi2**2 + 1 - Delta, 0, atol=1e-12)
    assert np.all((printed_chi2 > 1) & (printed_chi2 < 1.5))


# eq. (11)-(13): condition number


@given(workspace_points())
def test_condition_number_exceeds_one_off_p0_in_w0(sample):
    """eq11 within W0."""
    if away_from_p0(sample):
        sigma = singular_values(*sample[:2])
        assert sigma[0] / sigma[-1] > 1 + 1e-9


def test_second_isotropic_pose_lies_outside_the_sphere():
    """eq11 evidence: p = (2L/3)(1,1,1), rho = (L,L,L) is isotropic (all singular values 3), |p| > L, m = +1."""
    L = 2.0
    p, rho = np.full(3, 2 * L / 3), np.full(3, L)
    np.testing.assert_allclose(gk.inverse_kinematics(*p, L, 1, 1, 1), rho, rtol=1e-15)
    np.testing.assert_allclose(singular_values(p, rho), 3, rtol=1e-14)
    assert p @ p > L**2 and gj.parallel_singularity_numerator(*p, *rho) > 0


@given(qaxis_chi)
def test_qaxis_condition_number_is_the_singular_value_ratio(chi):
    sigma = singular_values(*qaxis_pose(chi))
    np.testing.assert_allclose(gd.qaxis_condition_number(chi), sigma[0] / sigma[-1], rtol=1e-11)


@given(above_one)
def test_condition_number_reaches_delta_at_both_ends_and_stays_below_inside(delta):
    chi1, chi2 = gd.chi_range_from_condition(delta)
    for chi in (chi1, chi2):
        sigma = singular_values(*qaxis_pose(chi))
        np.testing.assert_allclose(sigma[0] / sigma[-1], delta, rtol=1e-10)
    for chi in np.linspace(chi1, chi2, 11)[1:-1]:
        sigma = singular_values(*qaxis_pose(chi))
        assert sigma[0] / sigma[-1] < delta


# eq. (14)-(16): velocity transmission factors


@given(workspace_points())
@example(NEAR_CORNER)  # sigma_min -> 1 at the sphere corner L(-1,1,1)/sqrt(3): the tightest case in W0
def test_transmission_factors_straddle_one_off_p0_in_w0(sample):
    """eq14: min_e lambda = 1/sigma_max < 1 < 1/sigma_min = max_e lambda."""
    if away_from_p0(sample):
        sigma = singular_values(*sample[:2])
        target(float(sigma[-1]), label="sigma_min (want it below 1)")
        assert sigma[-1] < 1 < sigma[0]


def test_sigma_min_is_one_at_the_sphere_corner():
    """eq14 evidence: at L(-1,1,1)/sqrt(3), rho_x = 0 and J^-1 = [[1,-1,-1],[1,1,-1],[1,-1,1]]."""
    p, rho = pose(np.array([-1.0, 1.0, 1.0]) / np.sqrt(3))
    np.testing.assert_allclose(rho, [0, 2 / np.sqrt(3), 2 / np.sqrt(3)], atol=1e-15)
    np.testing.assert_allclose(inverse_jacobian(p, rho), [[1, -1, -1], [1, 1, -1], [1, -1, 1]], atol=1e-14)
    np.testing.assert_allclose(singular_values(p, rho), [2, 2, 1], rtol=1e-14)


@given(qaxis_chi)
def test_qaxis_eigenvectors_are_along_and_across_the_axis(chi):
    """eq15: eigenvalue 1 + 2chi on (1,1,1), 1 - chi on its orthogonal plane; factors |J^-1 e|^-1."""
    A = inverse_jacobian(*qaxis_pose(chi))
    axis = np.ones(3) / np.sqrt(3)
    across = np.array([[1, -1, 0], [1, 1, -2]]) / np.sqrt([[2], [6]])
    np.testing.assert_allclose(A @ axis, (1 + 2 * chi) * axis, atol=1e-14)
    np.testing.assert_allclose(across @ A.T, (1 - chi) * across, atol=1e-14)
    along_factor, across_factor = gd.qaxis_transmission_factors(chi)
    np.testing.assert_allclose(1 / np.linalg.norm(A @ axis), along_factor, rtol=1e-13)
    np.testing.assert_allclose(1 / np.linalg.norm(across @ A.T, axis=1), across_factor, rtol=1e-13)


@given(below_one, above_one)
@example(1 / 3, 1.5)  # the printed (16) fails here: its chi1 = -1/3 gives the factor 3 > 1.5
def test_transmission_chi_range_is_the_largest_admissible_interval(lam_min, lam_max):
    """Both factors 1/sigma lie in [lam_min, lam_max] at the ends, and each end touches the bound that fixes it."""
    binding = qaxis_binding(lam_min, lam_max)
    for end, chi in zip("+-", gd.chi_range_from_transmission(lam_min, lam_max)):
        factors = 1 / singular_values(*qaxis_pose(float(chi)))
        assert factors.min() >= lam_min * (1 - 1e-12) and factors.max() <= lam_max * (1 + 1e-12)
        if binding[end] == "min":
            assert np.isclose(factors.min(), lam_min, rtol=1e-10), end
        else:
            assert np.isclose(factors.max(), lam_max, rtol=1e-10), end


def _printed_eq16():
    return sp.lambdify((printed.lam_min, printed.lam_max), [e.rewrite(sp.Piecewise) for e in printed.EQ16], "numpy")


@given(below_one)
def test_printed_eq16_agrees_for_symmetric_bounds(mu):
    np.testing.assert_allclose(_printed_eq16()(mu, 1 / mu), gd.chi_range_from_transmission(mu, 1 / mu), rtol=1e-14)


def test_printed_eq16_violates_general_bounds():
    """eq16 erratum: for lambda in [1/3, 1.5] the printed chi1 = -1/3 gives the factor 1/(1 + 2chi1) = 3."""
    chi1, _ = _printed_eq16()(1 / 3, 1.5)
    np.testing.assert_allclose(chi1, -1 / 3, rtol=1e-15)
    assert (1 / singular_values(*qaxis_pose(float(chi1)))).max() > 1.5


# The claim record


def test_section_4_corrections_and_domains():
    """The corrected forms and the domain of Section 4's errata and restricted claims (their verdicts: test_verdicts.py)."""
    record = {c["id"]: c for c in claims.claims()}
    assert record["eq9"]["domain"].startswith("the Q-axis")
    assert "cos(phi/3 + pi/3)" in record["eq10-roots"]["corrected"]
    assert "(lambda_min - 1)/lambda_min" in record["eq16"]["corrected"]  # 1 - 1/lambda_min

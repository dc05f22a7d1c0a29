"""The inverse Jacobian (5)-(7) against finite differences of the inverse kinematics, and Table 1."""

import tracemalloc

import numpy as np
import pytest
from hypothesis import given
from orthoglide_sym.generated import jacobian as gj

from orthoglide_sym import chunks, jacobian, kinematics
from orthoglide_sym.errors import SingularPoseError

from .strategies import workspace_points


@given(workspace_points(margin=1e-2))
def test_inverse_jacobian_matches_central_differences_of_ik(sample):
    """Independent of eq. (5): d rho/d p by central differences of the generated inverse kinematics."""
    p, rho, L = sample
    h = 1e-6 * L
    fd = np.empty((3, 3))
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        fd[:, j] = (kinematics.inverse_kinematics(p + e, L) - kinematics.inverse_kinematics(p - e, L)) / (2 * h)
    np.testing.assert_allclose(jacobian.inverse_jacobian(p, L), fd, rtol=1e-5, atol=1e-5)


@given(workspace_points(margin=1e-2))
def test_jacobian_is_the_inverse_of_the_inverse_jacobian(sample):
    p, rho, L = sample
    np.testing.assert_allclose(jacobian.jacobian(p, L) @ jacobian.inverse_jacobian(p, L), np.eye(3), atol=1e-8)


@given(workspace_points(margin=1e-2))
def test_generated_matrices_equal_the_checked_programs_entry_by_entry(sample):
    """The generated J^-1 and J (eq. 5, printed as matrices) and the checked programs the runtime calls (printed as
    steps, and proved equal to eq. 5: claim eq5-checked) are two printings of one derivation: equal entry by entry,
    which neither the singular values nor the determinant see of a transposed or negated matrix."""
    p, rho, L = sample
    np.testing.assert_allclose(gj.inverse_jacobian(*p, *rho), jacobian.inverse_jacobian(p, L), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(gj.jacobian(*p, *rho), jacobian.jacobian(p, L), rtol=1e-10, atol=1e-10 * np.abs(jacobian.jacobian(p, L)).max())


@given(workspace_points())
def test_determinant_formula_matches_numpy(sample):
    p, rho, L = sample
    np.testing.assert_allclose(gj.inverse_jacobian_det(*p, *rho), np.linalg.det(gj.inverse_jacobian(*p, *rho)), rtol=1e-9)


def test_qaxis_parametrisation_round_trips():
    chi = np.linspace(-0.49, 0.99, 41)
    for L in (1.0, 2.5):
        p = gj.qaxis_p_from_chi(chi, L)
        rho = gj.qaxis_rho_from_chi(chi, L)
        np.testing.assert_allclose(gj.qaxis_chi_from_p(p, L), chi, atol=1e-12)
        np.testing.assert_allclose(gj.qaxis_chi_from_rho(rho, L), chi, atol=1e-9)
        np.testing.assert_allclose(kinematics.inverse_kinematics(np.stack([p] * 3, -1), L), np.stack([rho] * 3, -1), rtol=1e-12)
        assert np.all(np.diff(p) < 0) and np.all(np.diff(rho) < 0)  # monotone, Section 3.2


def test_chi_from_rho_is_regular_where_the_naive_formula_divides_by_zero():
    # rho = L/sqrt(2) makes 2 rho^2 - L^2 vanish; chi = 1/4 there
    np.testing.assert_allclose(gj.qaxis_chi_from_rho(np.sqrt(0.5), 1.0), 0.25, rtol=1e-14)


def test_table1_points_from_the_numeric_functions():
    """Independent of the claim record: P1, O, P2 singular or isotropic as printed; P3 is not singular."""
    chi = np.array([1.0, 0.0, -0.5, -1.0])
    p, rho = gj.qaxis_p_from_chi(chi, 1.0), gj.qaxis_rho_from_chi(chi, 1.0)
    np.testing.assert_allclose(p, [-np.sqrt(1 / 3), 0, np.sqrt(1 / 6), np.sqrt(1 / 3)], atol=1e-15)
    np.testing.assert_allclose(rho, [0, 1, np.sqrt(1.5), np.sqrt(4 / 3)], atol=1e-15)
    det = gj.inverse_jacobian_det(p, p, p, rho, rho, rho)
    np.testing.assert_allclose(det[1:], [1, 0, -4], atol=1e-12)  # P3: det J = -1/4, not infinite


def test_jacobian_refuses_the_parallel_singularity():
    p2 = np.full(3, np.sqrt(1 / 6))
    with pytest.raises(SingularPoseError, match="parallel singularity"):
        jacobian.jacobian(p2)


@pytest.mark.parametrize("function", [jacobian.inverse_jacobian, jacobian.jacobian])
def test_jacobians_memory_is_bounded_by_the_chunk(function):
    """Beyond the (N, 3, 3) result, the peak allocation does not grow with N (CHUNK points at a time)."""
    peaks = []
    for n in (3 * chunks.CHUNK, 12 * chunks.CHUNK):
        p = np.random.default_rng(2).uniform(-0.4, 0.4, (n, 3))
        tracemalloc.start()
        result = function(p)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        peaks.append(peak - result.nbytes - p.nbytes // 8)
    assert peaks[1] < 1.1 * peaks[0]

"""Inverse and direct kinematics (eqs. 3-4): round trips, branches, errors, 50-digit references."""

import tracemalloc

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given
from hypothesis import strategies as st
from orthoglide_sym.generated import jacobian as gj
from orthoglide_sym.generated import kinematics as gk

from derivations import kinematics as dkin
from derivations.model import L as L_
from derivations.model import px, py, pz, rx, ry, rz
from orthoglide_sym import chunks, kinematics, workspace
from orthoglide_sym.errors import InputError, OutsideWorkspaceError, SingularPoseError

from .strategies import PELL, branch_points, workspace_points


@given(workspace_points())
def test_dk_of_ik_is_identity_in_w0(sample):
    p, rho, L = sample
    back = kinematics.direct_kinematics(kinematics.inverse_kinematics(p, L), L)
    np.testing.assert_allclose(back, p, rtol=0, atol=1e-9 * L)


@given(branch_points())
def test_dk_of_ik_is_identity_on_every_branch(sample):
    """Every s in {+-1}^3 wherever its joint values are positive (eq. 2; all eight in G_L).

    The assembly index m is read off the sign of px/rx + py/ry + pz/rz - 1 (eq4-index-m)."""
    p, s, L = sample
    rho = np.array(gk.inverse_kinematics(*p, L, *s))
    assume(np.all(rho > 1e-3 * L))
    side = gj.parallel_singularity_numerator(*p, *rho) / np.prod(rho)
    assume(abs(side) > 1e-6)
    back = np.array(gk.direct_kinematics(*rho, L, 1 if side > 0 else -1))
    np.testing.assert_allclose(back, p, rtol=0, atol=1e-7 * L)


@pytest.mark.parametrize("s", [(a, b, c) for a in (1, -1) for b in (1, -1) for c in (1, -1)])
def test_all_eight_branches_are_feasible_and_invertible_in_g_l(s):
    """eq3-branch: in G_L (first octant, |p| > L) every branch meets 0 < rho <= 2L and DK recovers p."""
    p = np.array([0.6, 0.6, 0.6])
    rho = np.array(gk.inverse_kinematics(*p, 1.0, *s))
    assert np.all((rho > 0) & (rho <= 2))
    side = gj.parallel_singularity_numerator(*p, *rho) / np.prod(rho)
    np.testing.assert_allclose(gk.direct_kinematics(*rho, 1.0, 1 if side > 0 else -1), p, atol=1e-12)


@given(st.tuples(*[st.floats(0.3, 1.2)] * 3), st.floats(0.5, 5.0))
def test_ik_of_dk_is_identity_on_the_isotropic_assembly_mode(unit_rho, L):
    rho = np.array(unit_rho) * L
    if gk.direct_kinematics_margin(*rho, L) < 1e-6:
        return
    p = kinematics.direct_kinematics(rho, L)
    np.testing.assert_allclose(kinematics.inverse_kinematics(p, L), rho, rtol=1e-9)


def test_isotropic_point_and_its_second_assembly_mode():
    np.testing.assert_allclose(kinematics.direct_kinematics([1, 1, 1]), [0, 0, 0], atol=1e-15)
    # the other root of A t^2 + B t + C at rho0: p = (2/3)(1,1,1), which also satisfies eq. (1)
    other = kinematics.direct_kinematics([1, 1, 1], mode=1)
    np.testing.assert_allclose(other, [2 / 3] * 3, rtol=1e-14)
    assert np.allclose(np.sum((other - np.eye(3)) ** 2, axis=1), 1.0)


def test_vectorised_over_arrays_of_points():
    p = np.array([[0.1, 0.2, -0.3], [0.0, 0.0, 0.0], [-0.2, 0.1, 0.05]])
    rho = kinematics.inverse_kinematics(p, 2.0)
    assert rho.shape == (3, 3)
    np.testing.assert_allclose(rho[1], [2, 2, 2])
    np.testing.assert_allclose(kinematics.direct_kinematics(rho, 2.0), p, atol=1e-12)


@pytest.mark.parametrize(
    "call, error, words",
    [
        (lambda: kinematics.inverse_kinematics([0.9, 0.9, 0]), OutsideWorkspaceError, "outside the cylinders"),
        (lambda: kinematics.inverse_kinematics([0, 0.6, 0.8]), SingularPoseError, "serial singularity"),
        (lambda: kinematics.inverse_kinematics([np.nan, 0, 0]), InputError, "p must be finite"),
        (lambda: kinematics.inverse_kinematics([0, 0, 0], L=-1), InputError, "L must be positive"),
        (lambda: kinematics.inverse_kinematics([0, 0], L=1), InputError, "shape"),
        (lambda: kinematics.direct_kinematics([2, 2, 2]), OutsideWorkspaceError, "outside the region R_L"),
        (lambda: kinematics.direct_kinematics([6, 24, 24], L=17), SingularPoseError, "parallel singularity"),  # exactly on the border of R_L
        (lambda: kinematics.direct_kinematics([0, 1, 1]), InputError, "rho must be positive"),
        (lambda: kinematics.direct_kinematics([1, 1, 1], mode=0), InputError, "mode"),
    ],
)
def test_bad_input_gets_a_named_error(call, error, words):
    with pytest.raises(error, match=words):
        call()


@pytest.mark.parametrize("point", [(0.1, -0.2, 0.3), (-0.5, 0.1, 0.2), (0.0, 0.3, -0.6)])
def test_generated_kinematics_match_50_digit_references(point):
    """mpmath lambdify of the derived expressions (50 digits) against the generated numpy code."""
    L = 1.3
    ik = sp.lambdify((px, py, pz, L_), list(dkin.inverse_kinematics().subs(dict.fromkeys(dkin.S, 1))), modules="mpmath")
    dk = sp.lambdify((rx, ry, rz, L_), list(dkin.direct_kinematics().subs(dkin.m, -1)), modules="mpmath")
    with mpmath.workdps(50):
        rho_ref = ik(*map(mpmath.mpf, point), mpmath.mpf(L))
        p_ref = dk(*rho_ref, mpmath.mpf(L))
        assert max(abs(a - mpmath.mpf(b)) for a, b in zip(p_ref, point)) < mpmath.mpf(10) ** -45
    rho = gk.inverse_kinematics(*point, L, 1, 1, 1)
    np.testing.assert_allclose(rho, [float(v) for v in rho_ref], rtol=1e-14)
    np.testing.assert_allclose(gk.direct_kinematics(*rho, L, -1), point, atol=1e-14)


def _exact_dk(n, k):
    """(margin, |det J^-1|, p) of eq. (4) at rho = (k, k, k), L = n, at 60 digits (det and p None outside R_L)."""
    with mpmath.workdps(60):
        r, L = mpmath.mpf(k), mpmath.mpf(n)
        margin = 4 * (3 * L**2 - 2 * r**2) / r**2
        if margin < 0:
            return margin, None, None
        t = (-mpmath.sqrt(margin) - 1) * r**2 / 6  # (m root - 1)/(2T), T = 3/r^2, m = -1
        p = r / 2 + t / r
        return margin, abs(r**3 * (3 * p / r - 1) / (p - r) ** 3), p


@pytest.mark.parametrize("scale", [1.0, 2.0**-43])  # L of 1e13, and L in [1/2, 1): the same doubles scaled exactly
@pytest.mark.parametrize("n, k", PELL)
def test_direct_kinematics_refuses_exactly_the_documented_zone(n, k, scale):
    """SingularPoseError where |det J^-1| of the exact solution is <= SINGULAR_TOLERANCE, however close the doubles
    are to the border of R_L; a result (the exact solution to rounding) where it is above; OutsideWorkspaceError outside."""
    margin, det, p_exact = _exact_dk(n, k)
    rho, L = np.full(3, k * scale), n * scale
    if margin < 0:
        with pytest.raises(OutsideWorkspaceError, match="outside the region R_L"):
            kinematics.direct_kinematics(rho, L)
    elif det <= kinematics.SINGULAR_TOLERANCE:
        with pytest.raises(SingularPoseError, match="parallel singularity"):
            kinematics.direct_kinematics(rho, L)
    else:
        np.testing.assert_allclose(kinematics.direct_kinematics(rho, L), [float(p_exact) * scale] * 3, rtol=1e-15)


def test_the_pell_poses_lie_on_both_sides_of_the_tolerance():
    """The cases above test both sides: refused within 20% of SINGULAR_TOLERANCE, answered within 40% above it."""
    dets = [float(_exact_dk(n, k)[1]) for n, k in PELL if _exact_dk(n, k)[1] is not None]
    tol = kinematics.SINGULAR_TOLERANCE
    assert any(0.8 * tol < d <= tol for d in dets) and any(tol < d < 1.4 * tol for d in dets)


def test_direct_kinematics_answers_a_regular_pose_next_to_the_border():
    """Found by a hostile run: rounding of the discriminant of (4) refused this pose (|det J^-1| = 2e-6 at its
    solution, which transmission_factors accepts); the compensated discriminant answers it, to 1e-15 of the exact p."""
    rho = np.array([1.9946431976703711, 0.13934432260150106, 0.08519173995343472])
    p = kinematics.direct_kinematics(rho)
    assert np.all(np.isfinite(workspace.transmission_factors(p)))
    np.testing.assert_allclose(kinematics.inverse_kinematics(p), rho, rtol=1e-13)


@pytest.mark.parametrize("function", [kinematics.inverse_kinematics, kinematics.direct_kinematics])
def test_kinematics_memory_is_bounded_by_the_chunk(function):
    """Beyond the (N, 3) result, the peak allocation does not grow with N (CHUNK points at a time)."""
    peaks = []
    for n in (3 * chunks.CHUNK, 12 * chunks.CHUNK):
        x = np.random.default_rng(2).uniform(-0.4, 0.4, (n, 3))
        x = kinematics.inverse_kinematics(x) if function is kinematics.direct_kinematics else x  # joint values of W0
        tracemalloc.start()
        result = function(x)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        peaks.append(peak - result.nbytes - x.nbytes // 8)  # the result, and a boolean mask of the input's size (its check)
    assert peaks[1] < 1.1 * peaks[0]

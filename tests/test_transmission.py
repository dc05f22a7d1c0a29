"""The closed-form transmission-factor kernels (generated/transmission.py) against numpy.linalg.svd,
against 50-digit references, at double eigenvalues and near both singular surfaces."""

import json
import shutil
import subprocess
import sys
import tracemalloc
from pathlib import Path

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, example, given, target
from hypothesis import strategies as st
from orthoglide_sym.generated import jacobian as gj
from orthoglide_sym.generated import kinematics as gk

from derivations import jacobian as djac
from derivations import transmission as dtr
from derivations.model import px, py, pz, rx, ry, rz
from orthoglide_sym import jacobian, workspace
from orthoglide_sym.errors import InputError, OutsideWorkspaceError, SingularPoseError

from .strategies import workspace_points

EPS = np.finfo(float).eps


def _pose(p):
    p = np.asarray(p, dtype=float)
    return p, np.array(gk.inverse_kinematics(*p, 1.0, 1, 1, 1))


def _kernel(p, rho):
    return np.array(workspace.factors_from_pose(*(np.atleast_1d(np.asarray(v, dtype=float)) for v in (*p, *rho))))[:, 0]


def _svd(p, rho):
    return np.sort(1 / np.linalg.svd(gj.inverse_jacobian(*p, *rho), compute_uv=False))


@st.composite
def near_parallel_points(draw):
    """(p, rho): a point of W0 at relative distance delta in [1e-4, 1e-1] from the flat singularity.

    Along a ray from p0 into the first octant (where the flat surface lies), the crossing r_f
    of det J^-1 = 0 is bisected and p = (1 - delta) r_f u. Closer than 1e-4 the inputs
    themselves carry relative error eps/delta into the smallest singular value, for any method."""
    u = np.array([draw(st.floats(0.05, 1.0)) for _ in range(3)])
    u /= np.linalg.norm(u)

    def numerator(r):
        return gj.parallel_singularity_numerator(*(r * u), *_pose(r * u)[1])

    assume(numerator(1 - 1e-9) > 0)  # the ray meets the flat surface inside the sphere
    lo, hi = 0.0, 1 - 1e-9
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if numerator(mid) < 0 else (lo, mid)
    delta = 10 ** draw(st.floats(-4, -1))
    return _pose((1 - delta) * lo * u)


@st.composite
def near_serial_points(draw):
    """(p, rho): a point of W0 whose bar i is within m of orthogonal to its axis: 1 - p_j^2 - p_k^2 = m.

    m in [1e-8, 1e-2]; then J^-1 has one row of norm 1/sqrt(m) (its largest singular value)."""
    i = draw(st.sampled_from((0, 1, 2)))
    m = 10 ** draw(st.floats(-8, -2))
    angle = draw(st.floats(0, 2 * np.pi))
    p = np.empty(3)
    p[i] = draw(st.floats(-0.9, 0.9)) * np.sqrt(m)
    p[(i + 1) % 3], p[(i + 2) % 3] = np.sqrt(1 - m) * np.cos(angle), np.sqrt(1 - m) * np.sin(angle)
    p, rho = _pose(p)
    assume(gj.parallel_singularity_numerator(*p, *rho) < 0)  # W0 (assembly mode m = -1)
    return p, rho


def _assert_agrees_with_svd(p, rho):
    ours, reference = _kernel(p, rho), _svd(p, rho)
    error = float(np.max(np.abs(ours - reference) / reference))
    target(error)
    assert error <= 1e-10, (p, ours, reference)


@given(workspace_points(margin=1e-6, L=1.0))
@example((np.zeros(3), np.ones(3), 1.0))  # M = I: a triple root, T2 = 0
@example((np.full(3, 0.1), _pose(np.full(3, 0.1))[1], 1.0))  # Q-axis: lambda_min = lambda_mid exactly
@example((np.full(3, -0.3), _pose(np.full(3, -0.3))[1], 1.0))  # Q-axis: lambda_mid = lambda_max exactly
@example((np.array([0.527, -0.139, -0.139]), _pose([0.527, -0.139, -0.139])[1], 1.0))  # near-double lower pair
@example((np.array([-0.05, 0.569, 0.569]), _pose([-0.05, 0.569, 0.569])[1], 1.0))  # near-double upper pair
def test_kernel_matches_svd_in_w0(sample):
    p, rho, _ = sample
    _assert_agrees_with_svd(p, rho)


@given(workspace_points(margin=1e-2, L=1.0))
def test_the_generated_stages_compose_to_the_factors_as_their_module_says(sample):
    """generated/transmission.py's staged functions (row scales, split, invariants, roots, factors), composed as its
    docstring shows, give the singular values of J away from the singularities, where no repair is needed."""
    from orthoglide_sym.generated import transmission as gt

    p, rho, _ = sample
    ux, uy, uz = gt.row_scales(*p, *rho)
    d = gj.inverse_jacobian_det(*p, *rho)
    c1, *split = gt.gram_split(*p, ux, uy, uz)
    sigma1, sigma2 = gt.largest_roots(c1, *gt.deviator_invariants(*split), d**2)
    assume(sigma1 < 1e3 * sigma2)
    factors = np.array(gt.transmission_factors_from_roots(sigma1, sigma2, d**2), dtype=float)
    np.testing.assert_allclose(np.sort(factors), _svd(p, rho), rtol=1e-9)


@given(near_parallel_points())
def test_kernel_matches_svd_near_the_parallel_singularity(sample):
    _assert_agrees_with_svd(*sample)


@given(near_serial_points())
def test_kernel_matches_svd_near_the_serial_singularity(sample):
    p, rho = sample
    sigma = np.linalg.svd(gj.inverse_jacobian(*p, *rho), compute_uv=False)
    assume(sigma[0] / sigma[-1] < 1e5)  # where numpy's own relative error (~eps cond) is below 1e-11
    _assert_agrees_with_svd(p, rho)


def _reference(p, rho):
    """Singular values of J, ascending, from the derived eq. (5) at the given floats, 50 digits (mpmath.svd_r)."""
    J = sp.lambdify((px, py, pz, rx, ry, rz), djac.inverse_jacobian(), modules="mpmath")
    with mpmath.workdps(50):
        s = mpmath.svd_r(mpmath.matrix(J(*(mpmath.mpf(float(v)) for v in (*p, *rho)))), compute_uv=False)
        return sorted(1 / v for v in s), max(s) / min(s)


@pytest.mark.parametrize(
    "point",
    [
        (0.0, 0.0, 0.0),
        (0.2, 0.2, 0.2),
        (0.0, 0.0, 0.4),
        (0.3, -0.2, -0.2),
        (0.527, -0.139, -0.139),
        (0.0, 0.6 * np.sqrt(1 - 1e-12), -0.8 * np.sqrt(1 - 1e-12)),  # serial: bar x within 1e-12 of orthogonal
        (1e-7, -0.6, -0.8 * np.sqrt(1 - 1e-6)),
        (-0.5773, -0.5773, -0.5773),  # next to P1 (rho -> 0), lambda_mid = lambda_max
        (0.40824829, 0.40824829, 0.40824829),  # next to P2 on the flat singularity
    ],
)
def test_kernel_error_is_within_the_conditioning_of_its_inputs(point):
    """Against the exact singular values of the float inputs: at most 16 eps cond(J^-1) + 1e-14 relative,
    the bound a backward-stable method meets; here by closed-form roots, at double roots too."""
    p, rho = _pose(point)
    reference, cond = _reference(p, rho)
    ours = _kernel(p, rho)
    bound = 16 * EPS * float(cond) + 1e-14
    assert max(abs(float(o) - float(r)) / float(r) for o, r in zip(ours, reference)) <= bound


ULPS = 32  # in units u = 2^-53: the measured worst is 13 (benchmarks/transmission.py), svd's reaches 1e10


@given(st.one_of(workspace_points(margin=1e-9, L=1.0).map(lambda s: s[:2]), near_parallel_points(), near_serial_points()))
@example((np.full(3, -0.5773), _pose(np.full(3, -0.5773))[1]))  # next to P1 (rho -> 0): every 2x2 minor small
@example((np.full(3, 0.40824829), _pose(np.full(3, 0.40824829))[1]))  # next to P2, on the flat singularity
def test_kernel_is_within_a_few_units_in_the_last_place_of_the_exact_factors(sample):
    """Against the exact singular values of J^-1 at the given doubles (50 digits): within ULPS u for every factor,
    near both singular surfaces too (the numerator of (6) compensated where it cancels, sigma2 by the form of
    smaller error or from adj M), where numpy.linalg.svd loses eps cond(J^-1)."""
    p, rho = sample
    exact, _ = _reference(p, rho)
    ours = _kernel(p, rho)
    error = max(abs(float(o) - float(r)) / float(r) for o, r in zip(ours, exact)) / 2.0**-53
    target(error)
    assert error <= ULPS, (p, rho, ours)


def test_root_formulas_are_exact_at_50_digits_on_both_routes():
    """The derived stages, evaluated in mpmath, give the eigenvalues of M = J^-1 J^-T (mpmath.eigsy);
    sigma_2 both from the gap and as the largest root of adj M over sigma_1."""
    entries = dtr.inverse_jacobian_entries()
    point_args = (px, py, pz, *dtr.ROW_SCALES)

    def lam(args, exprs):
        return sp.lambdify(args, [e.xreplace(entries) for e in exprs], modules="mpmath")

    gram, adjugate = lam(point_args, dtr.gram_split()), lam(point_args, dtr.adjugate_split())
    deviator = lam(dtr.SPLIT[1:], dtr.deviator_invariants())
    roots = lam((dtr.trace, *dtr.ROOT_INPUTS), dtr.roots())
    det = lam((px, py, pz, rx, ry, rz), [djac.inverse_jacobian_det()])
    J = sp.lambdify((px, py, pz, rx, ry, rz), djac.inverse_jacobian(), modules="mpmath")
    with mpmath.workdps(50):
        for point in [(0.1, -0.2, 0.3), (0.2, 0.2, 0.2), (-0.4, 0.1, 0.05), (0.0, 0.59, -0.79), (-0.57, -0.57, -0.57)]:
            p = [mpmath.mpf(v) for v in point]
            rho = [p[i] + mpmath.sqrt(1 - sum(p[j] ** 2 for j in range(3) if j != i)) for i in range(3)]
            scales = [1 / (p[i] - rho[i]) for i in range(3)]
            c3 = det(*p, *rho)[0] ** 2
            c1, *b = gram(*p, *scales)
            s1, s2 = roots(c1, *deviator(*b), c3)
            c2, *b_adj = adjugate(*p, *scales)
            product, _ = roots(c2, *deviator(*b_adj), c3**2)
            R = mpmath.matrix(J(*p, *rho))
            exact = sorted(mpmath.eigsy(R * R.T, eigvals_only=True), reverse=True)
            tol = mpmath.mpf(10) ** -35
            assert abs(s1 - exact[0]) < tol and abs(s2 - exact[1]) < tol and abs(c3 / (s1 * s2) - exact[2]) < tol
            assert abs(product - exact[0] * exact[1]) < tol


def test_transmission_factors_agrees_with_the_svd_path_on_arrays():
    p = np.random.default_rng(1).uniform(-0.5, 0.5, (2, 500, 3))
    svd = 1.0 / np.linalg.svd(jacobian.inverse_jacobian(p, 2.0), compute_uv=False)  # descending sigma: ascending factors
    np.testing.assert_allclose(workspace.transmission_factors(p, 2.0), svd, rtol=1e-10)


def test_transmission_factors_memory_is_bounded_by_the_chunk():
    """Beyond the (N, 3) input copy and result, the peak allocation does not grow with N."""
    peaks = []
    for n in (3 * workspace.CHUNK, 12 * workspace.CHUNK):
        p = np.random.default_rng(2).uniform(-0.4, 0.4, (n, 3))
        tracemalloc.start()
        workspace.transmission_factors(p)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        peaks.append(peak - p.nbytes)  # the result has the size of the input
    assert peaks[1] < 1.1 * peaks[0]


@pytest.mark.parametrize(
    "point, error, words",
    [
        ([np.nan, 0, 0], InputError, "p must be finite"),
        ([0.9, 0.9, 0.0], OutsideWorkspaceError, "outside the cylinders"),
        ([np.sqrt(1 / 6)] * 3, SingularPoseError, "parallel singularity"),
    ],
)
def test_transmission_factors_refuses_bad_points(point, error, words):
    with pytest.raises(error, match=words):
        workspace.transmission_factors(point)


def test_benchmark_script_runs_and_reports_points_per_second():
    """benchmarks/transmission.py at a small size: its JSON keys, agreement and accuracy (no timing is asserted)."""
    root = Path(__file__).resolve().parent.parent
    run = subprocess.run(
        [sys.executable, str(root / "benchmarks" / "transmission.py"), "--points", "3000", "--reference", "30", "--repeat", "1", "--json"],
        capture_output=True,
        text=True,
        check=True,
    )
    data = json.loads(run.stdout)
    assert data["points"] == 3000 and data["kernel_points_per_s"] > 0 and data["svd_points_per_s"] > 0
    assert data["ratio"] == pytest.approx(data["kernel_points_per_s"] / data["svd_points_per_s"])
    assert data["max_relative_difference"] < 1e-9
    if shutil.which("cc"):
        assert data["c_points_per_s"] > 0 and data["c_ratio"] == pytest.approx(data["c_points_per_s"] / data["svd_points_per_s"])
        assert data["c_max_relative_difference"] < 1e-9
    else:
        assert data["c_points_per_s"] is None and data["c_ratio"] is None
    for errors in data["error_in_u_against_exact"].values():
        assert max(errors["kernel"]) < 64  # units u = 2^-53 of the exact singular values of the given doubles
    worst = data["largest_difference_against_svd"]
    assert worst["points"] == 20 and max(worst["error_in_u"]["kernel"]) < 64 and worst["largest_condition_number"] > 1
    assert set(data["peak_bytes_beyond_result"]) == {"inverse_kinematics", "jacobian", "transmission_factors"}

"""The proof engine of orthoglide_sym.certify: boxes, Taylor models, matrix enclosures, spectra, definiteness.

Every enclosure is tested against values computed without it: numpy (the generated numpy kinematics and
numpy.linalg), 50-digit mpmath, or finite differences, at sampled points of the boxes.
"""

import itertools
from fractions import Fraction

import flint
import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from orthoglide_sym.generated import enclosures as ge
from orthoglide_sym.generated import jacobian as gj
from orthoglide_sym.generated import kinematics as gk

from orthoglide_sym.certify import matrices as mx
from orthoglide_sym.certify import spectra
from orthoglide_sym.certify.balls import exact_ball, precision
from orthoglide_sym.certify.boxes import Box, Cut, Domain, grid, hull
from orthoglide_sym.certify.definite import taylor_definite, weyl_definite
from orthoglide_sym.certify.logic import Outcome
from orthoglide_sym.certify.taylor import Taylor, Undefined, variables
from tests import mp_model

F = Fraction
rng = np.random.default_rng(20240613)


def _numpy_gram_at_joints(rho):
    p = np.array(gk.direct_kinematics(*rho, 1.0, -1))
    j = gj.inverse_jacobian(*p, *rho)
    return j @ j.T


def _numpy_gram_at_point(p):
    rho = np.array(gk.inverse_kinematics(*p, 1.0, 1, 1, 1))
    j = gj.inverse_jacobian(*p, *rho)
    return j @ j.T


def _floats(a):
    return np.array([[float(e.mid()) for e in row] for row in a])


def _contains(ball, value, slack=0.0):
    return float(ball.lower()) - slack <= value <= float(ball.upper()) + slack


def _samples(box, n=60):
    lo = np.array([float(a) for a, _ in box.bounds])
    hi = np.array([float(b) for _, b in box.bounds])
    corners = [np.array([float(v) for v in c]) for c in box.corners()]
    return corners + [lo + (hi - lo) * t for t in rng.random((n, box.dimension))]


# --------------------------------------------------------------------------- boxes and domains


def test_split_and_grid_cover_the_box_exactly():
    box = Box.of([(F(1, 3), F(1)), (F(0), F(2))])
    a, b = box.split(0)
    assert a.bounds[0] == (F(1, 3), F(2, 3)) and b.bounds[0] == (F(2, 3), F(1)) and a.bounds[1] == b.bounds[1] == box.bounds[1]
    cells = grid(box, [[F(1, 2)], [F(1, 4), F(1), F(7, 4)]])
    assert len(cells) == 2 * 4 and hull(cells) == box
    assert sum(np.prod([float(c.width(k)) for k in range(2)]) for c in cells) == pytest.approx(float(box.width(0) * box.width(1)))


def test_fundamental_region_needs_the_whole_chain():
    """x <= y <= z is met only if some chain fits: [5, 6] x [0, 10] x [0, 1] passes both pairwise tests but holds none."""
    domain = Domain(Box.of([(0, 10)] * 3), symmetric=(0, 1, 2))
    assert not domain.meets(Box.of([(5, 6), (0, 10), (0, 1)]))
    assert domain.meets(Box.of([(5, 6), (0, 10), (0, 7)]))
    assert not domain.meets(Box.of([(2, 3), (0, 1), (5, 6)]))


def test_cut_vertices_are_feasible_and_include_the_plane_crossings():
    domain = Domain(Box.of([(0, 1)] * 3), Cut((0, 1, 2), F(3, 2)))
    box = domain.box
    vertices = domain.vertices(box)
    assert all(sum(v) <= F(3, 2) for v in vertices)
    assert (F(1), F(1, 2), F(0)) in vertices and (F(1, 2), F(1), F(0)) in vertices and (F(0), F(0), F(0)) in vertices
    assert (F(1), F(1), F(0)) not in vertices
    # a linear function's maximum over the cut box is its maximum over these vertices (checked on samples)
    c = np.array([0.3, -1.0, 2.0])
    best = max(float(c @ np.array([float(x) for x in v])) for v in vertices)
    points = rng.random((4000, 3))
    points = points[points.sum(axis=1) <= 1.5]
    assert (points @ c).max() <= best + 1e-12


# --------------------------------------------------------------------------- Taylor models


def _taylor_contains(f_taylor, f_exact, box):
    """Every sampled f(c + d) lies in v + g.d + 1/2 d^T H d +- r."""
    c = np.array([float(v) for v in box.centre()])
    free = box.free()
    for x in _samples(box):
        d = x - c
        dd = [d[k] for k in free]
        value = float(f_taylor.v.mid()) + sum(float(g.mid()) * dk for g, dk in zip(f_taylor.g, dd))
        idx = 0
        for i in range(len(free)):
            for j in range(i, len(free)):
                term = float(f_taylor.H[idx].mid()) * dd[i] * dd[j]
                value += term / 2 if i == j else term
                idx += 1
        assert abs(f_exact(x) - value) <= float(f_taylor.r.upper()) + 1e-12 * (1 + abs(value)), (x, f_exact(x), value)


def test_taylor_model_of_rational_and_root_functions_contains_them():
    box = Box.of([(F(3, 10), F(4, 10)), (F(11, 10), F(12, 10))])
    with precision(128):
        x, y = variables(box.centre(), box.half_widths())
        model = (x * y + 1 / x) ** 2 / (3 - y).sqrt() - 2 * x / y
    _taylor_contains(model, lambda p: (p[0] * p[1] + 1 / p[0]) ** 2 / np.sqrt(3 - p[1]) - 2 * p[0] / p[1], box)


def test_taylor_coefficients_are_the_derivatives_at_the_centre():
    """Gradient and Hessian of the model of M_01 = gram_from_joints match arb_series derivatives at the centre."""
    box = Box.of([(F(1, 2), F(51, 100)), (F(6, 10), F(61, 100)), (F(9, 10), F(91, 100))])
    with precision(128):
        model = mx.gram_joint(variables(box.centre(), box.half_widths()))[0][1]
        c = [exact_ball(v) for v in box.centre()]
        for k in range(3):
            args = [flint.arb_series([v, 1], prec=3) if i == k else v for i, v in enumerate(c)]
            series = mx.gram_joint(args)[0][1].coeffs()
            assert model.g[k].overlaps(series[1])
            diagonal = {0: 0, 1: 3, 2: 5}[k]  # H stored upper-triangular row by row
            assert model.H[diagonal].overlaps(2 * series[2])


def test_taylor_model_refuses_a_box_where_a_denominator_vanishes():
    box = Box.of([(F(-1, 10), F(1, 10))])
    with precision(128):
        (x,) = variables(box.centre(), box.half_widths())
        with pytest.raises(Undefined):
            _ = 1 / x
        with pytest.raises(Undefined):
            _ = x.sqrt()
        assert isinstance(x * x + 1, Taylor)


# --------------------------------------------------------------------------- matrices


@settings(max_examples=25)
@given(st.tuples(*[st.floats(0.3, 1.2)] * 3))
def test_gram_and_inverse_gram_at_joints_match_numpy(rho):
    rho = np.array(rho)
    if gk.direct_kinematics_margin(*rho, 1.0) < 1e-3:
        return
    with precision(128):
        exact = tuple(F(v) for v in rho)
        m = mx.at_point(mx.gram_joint, exact)
        n = mx.at_point(mx.inverse_joint, exact)
    reference = _numpy_gram_at_joints(rho)
    np.testing.assert_allclose(_floats(m), reference, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(_floats(n), np.linalg.inv(reference), rtol=1e-8, atol=1e-8)


@settings(max_examples=25)
@given(st.tuples(*[st.floats(-0.45, 0.3)] * 3))
def test_gram_at_point_matches_numpy(p):
    with precision(128):
        m = mx.at_point(mx.gram_cartesian, tuple(F(v) for v in p))
    np.testing.assert_allclose(_floats(m), _numpy_gram_at_point(np.array(p)), rtol=1e-9, atol=1e-9)


def test_largest_factor_at_joints_matches_the_50_digit_model():
    rho = (F(6, 10), F(7, 10), F(9, 10))
    with mpmath.workdps(50), precision(200):
        s = mp_model.singular_values([mpmath.mpf(v.numerator) / v.denominator for v in rho])
        n = mx.at_point(mx.inverse_joint, rho)
        m = mx.at_point(mx.gram_joint, rho)
        top_n, top_m = spectra.largest_upper(n), spectra.largest_upper(m)
        low_n, low_m = spectra.largest_lower(n), spectra.largest_lower(m)
        # largest eigenvalue of N = 1/s_min^2, of M = s_max^2
        for low, top, exact in ((low_n, top_n, 1 / s[-1] ** 2), (low_m, top_m, s[0] ** 2)):
            assert mpmath.mpf(low.lower().str(60, radius=False)) <= exact <= mpmath.mpf(top.upper().str(60, radius=False))
            assert float(top.upper() - low.lower()) < 1e-13  # the upper bound rests on a double-precision estimate plus slack


def test_taylor_model_of_gram_encloses_it_over_the_box():
    box = Box.of([(F(24, 100), F(26, 100)), (F(24, 100), F(26, 100)), (F(45, 100), F(47, 100))])
    with precision(128):
        model = mx.taylor_model(mx.gram_joint, box)
        c = np.array([float(v) for v in box.centre()])
        for x in _samples(box, 40):
            lin = _floats(model.linear([F(v) for v in x - c]))
            err = np.abs(_numpy_gram_at_joints(x) - lin)
            assert np.all(err <= _floats(model.error) + 1e-10)


def test_mean_value_deviation_bounds_the_deviation_and_derivatives_contain_differences():
    box = Box.of([(F(1, 2), F(52, 100)), (F(6, 10), F(62, 100)), (F(9, 10), F(92, 100))])
    with precision(128):
        bound = float(mx.mean_value_deviation(mx.gram_joint, box).upper())
        d = mx.derivatives(mx.gram_joint, box)
    c = np.array([float(v) for v in box.centre()])
    centre = _numpy_gram_at_joints(c)
    for x in _samples(box):
        assert np.linalg.norm(_numpy_gram_at_joints(x) - centre) <= bound
    h = 1e-6
    for k in range(3):
        e = np.eye(3)[k] * h
        difference = (_numpy_gram_at_joints(c + e) - _numpy_gram_at_joints(c - e)) / (2 * h)
        lo = np.array([[float(v.lower()) for v in row] for row in d[k]])
        hi = np.array([[float(v.upper()) for v in row] for row in d[k]])
        assert np.all(lo - 1e-6 <= difference) and np.all(difference <= hi + 1e-6)


def test_joint_functions_refuse_boxes_beyond_the_assembly_region():
    outside = Box.of([(F(125, 100), F(126, 100))] * 3)
    with precision(128):
        assert mx.at_point(mx.gram_joint, outside.centre()) is None
        with pytest.raises(Undefined):
            mx.taylor_model(mx.gram_joint, outside)
        assert mx.clipped_joint("M", outside) is None
        straddling = Box.of([(F(122, 100), F(123, 100))] * 3)  # sqrt(3/2) = 1.2247...
        enclosure = mx.clipped_joint("M", straddling)
    assert enclosure is not None and all(e.is_finite() for row in enclosure for e in row)


# --------------------------------------------------------------------------- spectra


@settings(max_examples=40)
@given(st.lists(st.floats(-3, 3), min_size=6, max_size=6), st.floats(0, 1e-3))
def test_eigenvalue_bounds_enclose_numpy_for_every_matrix_of_the_ball(entries, radius):
    a, b, c, d, e, f = entries
    mid = np.array([[a, d, e], [d, b, f], [e, f, c]])
    with precision(128):
        ball = [[flint.arb(mid[i, j]) + flint.arb(0, radius) for j in range(3)] for i in range(3)]
        top, bottom = spectra.largest_upper(ball), spectra.smallest_lower(ball)
    for _ in range(20):  # members of the ball matrix
        noise = rng.uniform(-radius, radius, (3, 3))
        member = mid + (noise + noise.T) / 2
        w = np.linalg.eigvalsh(member)
        assert float(bottom.lower()) - 1e-12 <= w[0] and w[-1] <= float(top.upper()) + 1e-12
    w = np.linalg.eigvalsh(mid)
    assert float(top.upper()) - w[-1] <= 3 * 3 * radius + 1e-9 * max(1, abs(w[-1]))


def test_sylvester_is_three_valued():
    with precision(128):
        pd = [[flint.arb(2), flint.arb(1)], [flint.arb(1), flint.arb(2)]]
        indefinite = [[flint.arb(1), flint.arb(3)], [flint.arb(3), flint.arb(1)]]
        unclear = [[flint.arb(0, 1e-3), flint.arb(0)], [flint.arb(0), flint.arb(1)]]
        assert spectra.positive_definite(pd) is Outcome.PROVED
        assert spectra.positive_definite(indefinite) is Outcome.REFUTED
        assert spectra.positive_definite(unclear) is Outcome.UNDECIDED
        assert spectra.exceeds(pd, flint.arb("0.99")) is Outcome.PROVED  # eigenvalues 1 and 3
        assert spectra.exceeds(pd, flint.arb("1.01")) is Outcome.REFUTED
    with pytest.raises(TypeError):
        bool(Outcome.PROVED)


def test_weyl_lower_bound_holds_on_perturbed_matrices():
    mid = np.array([[2.0, 0.3, 0.1], [0.3, 1.5, -0.2], [0.1, -0.2, 1.0]])
    with precision(128):
        a = [[flint.arb(v) for v in row] for row in mid]
        bound = float(spectra.weyl_lower_bound(a, flint.arb("0.05")).upper())
    for _ in range(200):
        e = rng.normal(size=(3, 3))
        e = (e + e.T) / 2
        e *= 0.05 / np.linalg.norm(e)
        assert np.linalg.eigvalsh(mid + e)[0] >= bound - 1e-12


# --------------------------------------------------------------------------- definiteness over boxes


def test_bounds_proved_on_an_inner_box_of_the_prop1_cube_and_refuted_beyond():
    """At mu = 1/2 the factors stay in (1/2, 2) near the centre of the cube: M - mu^2 I and mu^-2 I - M are positive definite."""
    inner = Box.of([(F(-1, 20), F(0)), (F(0), F(1, 20)), (F(-1, 40), F(1, 40))])
    quarter, four = flint.arb(1) / 4, flint.arb(4)
    for test in (weyl_definite, taylor_definite):
        assert test(mx.gram_cartesian, inner, quarter, 1) is Outcome.PROVED
        assert test(mx.gram_cartesian, inner, four, -1) is Outcome.PROVED
    # near Q- = (-0.4082, ...) for mu = 1/2 the smallest factor reaches 1/2: at p = (-0.45, ...) it is below
    beyond = Box.of([(F(-46, 100), F(-44, 100))] * 3)
    assert taylor_definite(mx.gram_cartesian, beyond, four, -1) is Outcome.REFUTED
    assert weyl_definite(mx.gram_cartesian, beyond, four, -1) is Outcome.REFUTED


def test_a_four_variable_mu_t_box_works_like_a_three_variable_one():
    """(mu, t) boxes of Proposition 1: p = p_min(mu) + t (p_max(mu) - p_min(mu)); 1/mu^2 I - M > 0 inside, away from Q+ and Q-."""

    def shifted_gram(x):
        mu, t = x[0], x[1:]
        p_min, p_max = ge.prop1_upper_cube(mu)
        m = mx.gram_cartesian([p_min + v * (p_max - p_min) for v in t])
        return [[(1 / (mu * mu) if i == j else 0) - m[i][j] for j in range(3)] for i in range(3)]

    box = Box.of([(F(6, 10), F(601, 1000)), (F(4, 10), F(41, 100)), (F(45, 100), F(46, 100)), (F(5, 10), F(51, 100))])
    with precision(128):
        model = mx.taylor_model(shifted_gram, box)
    assert set(model.slopes) == {0, 1, 2, 3}
    assert taylor_definite(shifted_gram, box, flint.arb(0), 1) is Outcome.PROVED
    assert weyl_definite(shifted_gram, box, flint.arb(0), 1) is Outcome.PROVED


def test_vertices_of_all_corners_bound_a_convex_largest_eigenvalue():
    """lambda_max of an affine family is convex: its maximum over a box is at a corner (the optimiser relies on it)."""
    a0 = np.array([[2.0, 0.1, 0.0], [0.1, 1.0, 0.3], [0.0, 0.3, 0.5]])
    g = [rng.normal(size=(3, 3)) for _ in range(3)]
    g = [(x + x.T) / 2 for x in g]
    corners = [np.linalg.eigvalsh(a0 + sum(s * gk for s, gk in zip(c, g)))[-1] for c in itertools.product((-1, 1), repeat=3)]
    inside = [np.linalg.eigvalsh(a0 + sum(s * gk for s, gk in zip(d, g)))[-1] for d in rng.uniform(-1, 1, (500, 3))]
    assert max(inside) <= max(corners) + 1e-12

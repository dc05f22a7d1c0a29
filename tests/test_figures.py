"""The data behind each figure (not pixels), and the files the figures command writes."""

import numpy as np
import pytest
from orthoglide_sym.generated import dexterity as dex
from orthoglide_sym.generated import global_indices as gi
from orthoglide_sym.generated import jacobian as gj

from orthoglide_sym.constants import value
from orthoglide_sym.indices import global_indices
from orthoglide_sym.plotting import data as fd
from orthoglide_sym.plotting import figures


def test_fig3_q_axis_leaves_w0_at_the_flat_singularity_p2_and_the_sphere_at_p1():
    t = np.array([0.0, 0.40, 0.42, -0.57, -0.58])  # P2 at 1/sqrt(6) = 0.4082, P1 at -1/sqrt(3) = -0.5774
    assert fd.in_singularity_free_workspace(np.stack([t, t, t], -1)).tolist() == [True, True, False, True, False]


def test_fig3_slices_pass_through_the_q_axis_with_table1_points():
    for s in fd.fig3_slices(41):
        assert s.mask.shape == (41, 41) and s.mask[20, 20]  # the origin is in W0
        s_p2, t_p2 = s.points["P2"]
        assert np.hypot(s_p2, t_p2) == pytest.approx(np.sqrt(3) / np.sqrt(6))
        # the part of the disc outside W0 is cut off by the flat singularity, beyond P2 only
        outside = (np.hypot(*np.meshgrid(s.s, s.t)) < 0.99) & ~s.mask
        assert outside.any()
        assert not outside[np.hypot(*np.meshgrid(s.s, s.t)) < np.hypot(s_p2, t_p2) * 0.95].any()


TOL = 1e-9


@pytest.mark.parametrize(
    "data, index, meets",
    [
        (fd.fig5_manipulability(0.5, 50), lambda c: [dex.qaxis_manipulability(c)], lambda v: v >= 0.5 * (1 - TOL)),
        (fd.fig6_condition(2.0, 50), lambda c: [dex.qaxis_condition_number(c)], lambda v: v <= 2.0 * (1 + TOL)),
        (fd.fig7_transmission(0.5, 50), lambda c: list(dex.qaxis_transmission_factors(c)),
         lambda v: (v >= 0.5 * (1 - TOL)) & (v <= 2.0 * (1 + TOL))),
    ],
    ids=["fig5", "fig6", "fig7"],
)
def test_fig5_to_7_joint_limits_sit_on_the_bound_and_the_curves_meet_it_between(data, index, meets):
    chi = gj.qaxis_chi_from_rho(np.array([data.rho_min, data.rho_max]), 1.0)
    values = np.array(index(chi))  # (curves, 2): the index at rho_min and at rho_max
    assert np.logical_or.reduce([np.isclose(values, b, rtol=TOL).any(axis=0) for b in data.bounds]).all()
    curves = np.array(list(data.curves.values()))
    inside = (data.rho >= data.rho_min) & (data.rho <= data.rho_max)
    assert meets(curves[:, inside]).all() and not meets(curves[:, ~inside]).all(axis=0).any()
    assert data.rho_min < 1 < data.rho_max


def test_fig7_limits_at_mu_half_are_the_section6_joint_space():
    data = fd.fig7_transmission(0.5, 10)
    assert (data.rho_min, data.rho_max) == pytest.approx((np.sqrt(6) / 6, 5 * np.sqrt(2) / 6))


@pytest.fixture(scope="module")
def contours():
    return fd.fig9_contours(5, 4)


def test_fig9_values_are_the_exact_global_indices(contours):
    for i in range(contours.rho_max.size):
        for j in range(contours.rho_min.size):
            g = global_indices(contours.rho_min[j], contours.rho_max[i])
            assert contours.mu_min[i, j] == pytest.approx(g.mu_min, rel=1e-6)
            assert contours.mu_max[i, j] == pytest.approx(g.mu_max, rel=1e-6)


def test_fig9_marks_the_point_formula_overestimate_below_rho_rq_only(contours):
    rho_rq = float(value("rho_RQ"))
    columns = contours.rho_min < rho_rq
    assert contours.off[:, columns].any() and not contours.off[:, ~columns].any()
    assert (contours.mu_min_points[contours.off] > contours.mu_min[contours.off]).all()


def test_fig9_region_borders_separate_the_critical_points():
    a, b = (float(v) for v in gi.qq_curve(0.1))
    assert global_indices(a - 0.01, b).critical_min == "Q-" and global_indices(a + 0.01, b).critical_min == "Q+"
    a, b = (float(v) for v in gi.rq_curve(-0.2))
    assert global_indices(a, b - 0.01).critical_max == "R-" and global_indices(a, b + 0.01).critical_max == "Q+"
    sr, rq = float(value("rho_SR")), float(value("rho_RQ"))
    assert [global_indices(x, 1.1).critical_min for x in (sr / 2, (sr + rq) / 2, 0.5)] == ["S-", "R-", "Q-"]


def test_fig9_and_fig11_symmetric_lines_meet_the_bounds_at_mu_half():
    lines = fd.symmetric_lines(301)
    mu, lo, hi = lines["W_rho, eq. (36)"]
    k = int(np.argmin(np.abs(mu - 0.5)))
    g = global_indices(lo[k], hi[k])
    assert min(g.mu_min, 1 / g.mu_max) == pytest.approx(mu[k], rel=1e-6)  # eq. (35) holds with equality
    mu_q, lo_q, hi_q = lines["Q-axis only, eq. (16)"]
    # below mu* the Q-axis limits let W_rho out of specification; above it the two lines agree
    assert global_indices(lo_q[k], hi_q[k]).mu_max > 1 / mu_q[k] * 1.01
    star = float(value("mu_star"))
    above = mu > star + 0.01
    assert np.allclose(lo[above], lo_q[above]) and np.allclose(hi, hi_q)


def test_fig10_one_sided_limits_meet_their_bound_and_no_smaller_rho_min_does():
    data = fd.fig10_one_sided([0.3, 0.8])
    for k, b in enumerate(data.bound):
        lo, hi = data.lower[0][k], data.lower[1][k]
        assert global_indices(lo, hi).mu_min == pytest.approx(b, rel=1e-6)
        assert global_indices(lo - 1e-3, hi).mu_min < b
        lo, hi = data.upper[0][k], data.upper[1][k]
        assert global_indices(lo, hi).mu_max == pytest.approx(1 / b, rel=1e-6)
        assert global_indices(lo - 1e-3, hi).mu_max > 1 / b
    # eq. (34): R- gives rho_min >= 1/sqrt(2 mu_max^2 - 2 mu_max + 1)
    m = 1 / data.bound
    assert data.upper[0] == pytest.approx(1 / np.sqrt(2 * m**2 - 2 * m + 1), rel=1e-8)


def test_every_figure_has_a_caption_and_a_drawing():
    assert list(figures.FIGURES) == list(fd.CAPTIONS)


def test_write_figures_writes_png_and_svg_whole(tmp_path):
    """One figure here; tests/test_report.py draws them all through the report command."""
    written = figures.write_figures(tmp_path, "fig5", figures.DRAFT)
    assert [p.name for p in written] == ["fig5.png", "fig5.svg"]
    assert written[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and written[1].read_bytes().startswith(b"<?xml")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig5.png", "fig5.svg"]  # no temporary files left

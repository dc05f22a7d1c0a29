"""The data behind each figure (not pixels), and the files the figures command writes."""

import subprocess
import sys

import numpy as np
import pytest
from orthoglide_sym.generated import dexterity as dex
from orthoglide_sym.generated import global_indices as gi
from orthoglide_sym.generated import jacobian as gj

from orthoglide_sym.constants import value
from orthoglide_sym.indices import global_indices, point_formula_indices
from orthoglide_sym.plotting import data as fd
from orthoglide_sym.plotting import figures


def test_fig3_q_axis_leaves_w0_at_the_flat_singularity_p2_and_the_sphere_at_p1():
    t = np.array([0.0, 0.40, 0.42, -0.57, -0.58])  # P2 at 1/sqrt(6) = 0.4082, P1 at -1/sqrt(3) = -0.5774
    assert fd.in_singularity_free_workspace(np.stack([t, t, t], -1)).tolist() == [True, True, False, True, False]


def test_fig3_border_is_the_zero_contour_of_a_continuous_margin():
    """Interpolating the margin along the Q-axis finds P2 (1/sqrt(6)) far finer than the grid: no staircase from a mask."""
    t = np.linspace(0.0, 0.6, 13)  # grid step 0.05
    margin = fd.workspace_margin(np.stack([t, t, t], -1))
    k = int(np.flatnonzero(margin[:-1] * margin[1:] < 0)[0])
    crossing = t[k] - margin[k] * (t[k + 1] - t[k]) / (margin[k + 1] - margin[k])
    assert abs(crossing - 6**-0.5) < 2e-3 and np.all(np.abs(np.diff(margin)) < 0.5)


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
    return fd.fig9_contours((6, 4), (3, 3))


def test_fig9_values_are_the_exact_global_indices(contours):
    """Fine grid: closed forms (mu_min NaN below POINT_FORMULA_EXACT_FROM); searched grid: mu_min below it."""
    for i, hi in enumerate(contours.rho_max):
        for j, lo in enumerate(contours.rho_min):
            g = global_indices(lo, hi)
            assert contours.mu_max[i, j] == pytest.approx(g.mu_max, rel=1e-6)
            if lo >= fd.POINT_FORMULA_EXACT_FROM:
                assert contours.mu_min[i, j] == pytest.approx(g.mu_min, rel=1e-6)
            else:
                assert np.isnan(contours.mu_min[i, j])
    s = contours.searched
    assert s.rho_min[-1] == fd.POINT_FORMULA_EXACT_FROM and fd.point_formula_switch() in s.rho_min
    for i, hi in enumerate(s.rho_max):
        for j, lo in enumerate(s.rho_min):
            assert s.z[i, j] == pytest.approx(global_indices(lo, hi).mu_min, rel=1e-6)


def test_the_point_formula_is_off_up_to_its_switch_a_little_above_rho_rq():
    """The exact mu_min leaves the edge through R- for Q- at ~0.2398, not at the paper's rho_RQ = 0.2240."""
    switch, rho_rq = fd.point_formula_switch(), float(value("rho_RQ"))
    assert rho_rq + 0.01 < switch < fd.POINT_FORMULA_EXACT_FROM
    for hi in (1.01, 1.1, 1.2):
        below, above = global_indices(switch - 1e-3, hi), global_indices(switch + 1e-3, hi)
        assert below.critical_min == "R-" and above.critical_min == "Q-"
        assert float(point_formula_indices(switch - 1e-3, hi)[0]) > below.mu_min + 1e-5
        assert float(point_formula_indices(switch + 1e-3, hi)[0]) == pytest.approx(above.mu_min, rel=1e-9)
        assert fd.exact_mu_min(rho_rq + 1e-3, hi) == pytest.approx(global_indices(rho_rq + 1e-3, hi).mu_min, rel=1e-9)


def test_fig9_shades_the_point_formula_overestimate_up_to_the_switch(contours):
    """A continuous margin (point formula minus exact, less the tolerance): positive below the switch, negative above
    (near rho_min = 0 the formula nears the exact value)."""
    over, switch = contours.overestimate, fd.point_formula_switch()
    assert (over.z[:, over.rho_min > switch] < 0).all() and (over.z[:, over.rho_min < switch] > 1e-4).any()
    assert np.abs(over.z[:, over.rho_min == switch]).max() < 1e-5  # the switch moves little with rho_max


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
    data = fd.fig10_one_sided([0.3, 0.42, 0.8])  # 0.42: rho_min between rho_RQ and the switch, where (27) is off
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


def test_every_figure_has_a_caption_a_drawing_and_its_settings():
    assert list(figures.FIGURES) == list(fd.CAPTIONS) == list(figures.DRAFT)


def test_importing_the_plotting_api_imports_no_matplotlib():
    code = ("import sys, orthoglide_sym.plotting as p\n"
            "assert 'matplotlib' not in sys.modules\n"
            "assert callable(p.fig5) and 'matplotlib' in sys.modules and 'matplotlib.pyplot' not in sys.modules\n")
    assert subprocess.run([sys.executable, "-c", code], cwd="/").returncode == 0


def test_each_figure_draws_into_the_axes_given_and_returns_its_figure():
    import matplotlib.pyplot as plt

    from orthoglide_sym import plotting

    fig, axes = plt.subplots(1, 3)
    try:
        assert plotting.fig5(axes[0], n=20) is fig and plotting.fig11b(ax=axes[1], n=20) is fig
        assert plotting.fig3(axes=[axes[2], axes[0]], n=21) is fig
        assert axes[1].get_xlabel() == "$\\mu$" and len(axes[1].lines) == 5  # four limits and mu*
    finally:
        plt.close(fig)
    new = plotting.fig7(n=20)  # a pyplot figure, so that Jupyter and plt.show() display it
    assert plt.fignum_exists(new.number)
    plt.close(new)


def _drawn(name):
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    with figures.detached():
        fig = figures.FIGURES[name](**figures.DRAFT[name])
    FigureCanvasAgg(fig).draw()
    return fig


def _texts(fig):
    """Every piece of text drawn: titles, axis and tick labels in view, annotations and contour labels, legends."""
    texts = [fig._suptitle] if fig._suptitle else []
    for ax in fig.axes:
        (x0, x1), (y0, y1) = sorted(ax.get_xlim()), sorted(ax.get_ylim())
        texts += [ax.title, ax.xaxis.label, ax.yaxis.label, *ax.texts]
        texts += [t for t in ax.get_xticklabels() if x0 <= t.get_position()[0] <= x1]
        texts += [t for t in ax.get_yticklabels() if y0 <= t.get_position()[1] <= y1]
        if ax.get_legend():
            texts += ax.get_legend().get_texts()
    return [t for t in texts if t.get_visible() and t.get_text().strip()]


@pytest.fixture(scope="module")
def drawn():
    return {name: _drawn(name) for name in figures.FIGURES}


@pytest.mark.parametrize("name", list(fd.CAPTIONS))
def test_no_text_overlaps_other_text_or_another_panel(drawn, name):
    fig = drawn[name]
    renderer = fig.canvas.get_renderer()
    texts = _texts(fig)
    boxes = [t.get_window_extent(renderer).shrunk(0.97, 0.9) for t in texts]
    for i in range(len(texts)):
        for j in range(i):
            assert not boxes[i].overlaps(boxes[j]), (texts[i].get_text(), texts[j].get_text())
    for ax in fig.axes:
        for t in (ax.xaxis.label, ax.yaxis.label, ax.title):
            for other in fig.axes:
                if other is not ax:
                    assert not t.get_window_extent(renderer).overlaps(other.get_window_extent(renderer)), (name, t.get_text())


@pytest.mark.parametrize("name", list(fd.CAPTIONS))
def test_every_curve_has_enough_points_in_draft_too(drawn, name):
    curves = [line for ax in drawn[name].axes for line in ax.lines if len(line.get_xdata()) > 2]
    assert curves and all(len(line.get_xdata()) >= 20 for line in curves), [len(line.get_xdata()) for line in curves]


def test_mathtext_labels_and_mu_star_from_the_constant(drawn):
    fig = drawn["fig9a"]
    legend = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert f"$\\mu^* = {float(value('mu_star')):.4f}$" in legend
    assert fig.axes[0].get_xlabel() == "$\\rho_{\\min}$" and "$" in fig.axes[0].get_title()


def test_write_figures_writes_png_and_svg_whole(tmp_path):
    """One figure here; tests/test_report.py draws them all through the report command."""
    written = figures.write_figures(tmp_path, "fig5", draft=True)
    assert [p.name for p in written] == ["fig5.png", "fig5.svg"]
    assert written[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and written[1].read_bytes().startswith(b"<?xml")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig5.png", "fig5.svg"]  # no temporary files left


def test_svg_files_are_the_same_on_every_run(tmp_path):
    """matplotlib's SVG ids are random unless its hash salt is set; the figures set it."""
    first = figures.write_figures(tmp_path / "a", "fig3", draft=True) if (tmp_path / "a").mkdir() is None else []
    second = figures.write_figures(tmp_path / "b", "fig3", draft=True) if (tmp_path / "b").mkdir() is None else []
    assert first[1].read_bytes() == second[1].read_bytes() and b"clipPath id=" in first[1].read_bytes()


def test_write_figures_reports_progress(tmp_path):
    calls = []
    figures.write_figures(tmp_path, "fig6", draft=True, progress=lambda done, total, detail: calls.append((done, total, detail)))
    assert calls == [(0, 1, "fig6"), (1, 1, "done")]

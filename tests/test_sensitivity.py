"""The encoder-offset model of Section 6: the prototype design, closed-form Q-axis checks, the command."""

import json

import numpy as np
import pytest
from orthoglide_sym.generated import jacobian as gj

from orthoglide_sym import sensitivity
from orthoglide_sym.cli import main
from orthoglide_sym.errors import InputError, OutsideWorkspaceError


def test_prototype_design_is_strategy_1_of_section_6():
    """Section 6: L = 310.6 mm, rho_min = 126.8 mm, rho_max = 383.8 mm; C-Space_0 p in [-0.4082, 0.2357]."""
    d = sensitivity.prototype_design()
    assert (round(d.L, 1), round(d.rho_min, 1), round(d.rho_max, 1)) == (310.6, 126.8, 383.8)
    assert (round(d.p_min / d.L, 4), round(d.p_max / d.L, 4)) == (-0.4082, 0.2357)


def test_no_offset_gives_the_design_bounds():
    assert sensitivity.encoder_offset(0.0).mu_cube == pytest.approx((0.5, 2.0), rel=1e-12)


@pytest.mark.parametrize("offset", [-5.0, 5.0, 10.0])
def test_offset_on_all_joints_matches_the_q_axis_closed_form(offset):
    """With all three joints offset the cube's extremes stay on the Q-axis, at Q- and Q+: there
    rho = rho(chi) + offset/L, and the factors are 1/(1 + 2 chi), 1/(1 - chi) (eq. 7)."""
    d = sensitivity.prototype_design()
    factors = []
    for chi in (0.5, -0.25):  # Q-, Q+ of strategy 1 at mu = 0.5, eq. (16)
        moved = gj.qaxis_chi_from_rho(gj.qaxis_rho_from_chi(chi, 1.0) + offset / d.L, 1.0)
        factors += [1 / (1 + 2 * moved), 1 / (1 - moved)]
    low, high = sensitivity.encoder_offset(offset).mu_cube
    assert low == pytest.approx(min(factors), rel=1e-10) and high == pytest.approx(max(factors), rel=1e-10)


def test_single_joint_offset_breaks_the_symmetry_but_not_the_corner_extremes():
    result = sensitivity.encoder_offset(5.0, "x")
    d = result.design
    corners = {round(v / d.L, 9) for v in (*result.at_min, *result.at_max)}
    assert corners <= {round(d.p_min / d.L, 9), round(d.p_max / d.L, 9)}
    assert sensitivity.encoder_offset(5.0, "x").mu_cube[1] < sensitivity.encoder_offset(5.0, "xyz").mu_cube[1]


@pytest.mark.parametrize(
    "call, error, words",
    [
        (lambda: sensitivity.encoder_offset(float("nan")), InputError, "offset must be finite"),
        (lambda: sensitivity.encoder_offset(5.0, "xq"), InputError, "joints must be distinct"),
        (lambda: sensitivity.encoder_offset(5.0, "xx"), InputError, "joints must be distinct"),
        (lambda: sensitivity.encoder_offset(500.0), OutsideWorkspaceError, "outside their range"),
        (lambda: sensitivity.encoder_offset(1e308), OutsideWorkspaceError, "outside their range"),  # overflowed eq. (4)
        (lambda: sensitivity.encoder_offset(100.0), OutsideWorkspaceError, "parallel singularity"),
        (lambda: sensitivity.prototype_design(mu=1.5), InputError, "mu must lie in"),
    ],
)
def test_bad_arguments_get_a_named_error(call, error, words):
    with pytest.raises(error, match=words):
        call()


def test_cli_sensitivity_json(capsys):
    assert main(["sensitivity", "--offset", "5", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert {"offset", "model", "mu_cube"} <= set(data) and data["offset"] == 5.0
    assert data["model"]["joints"] == "xyz" and np.round(data["mu_cube"][1], 2) == 2.42


def test_cli_sensitivity_prints_every_length_in_mm_and_says_so(capsys):
    """One unit: the offset, the design (L, joint limits, cube) and the points of the extremes, all in mm (found: L in mm next
    to the cube's limits in units of L). With all joints offset the extremes sit at the cube's corners Q- and Q+."""
    assert main(["sensitivity", "--offset", "5", "--cube", "150", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    design = sensitivity.prototype_design(150.0)
    assert data["unit"] == "mm" and data["design"] == design.to_dict() and design.p_max - design.p_min == pytest.approx(150.0, rel=1e-12)
    assert data["at_min"] == pytest.approx([design.p_min] * 3, rel=1e-9) and data["at_max"] == pytest.approx([design.p_max] * 3, rel=1e-9)
    assert f"[{design.p_min:.1f}, {design.p_max:.1f}]^3 mm" in data["model"]["set"] and f"L = {design.L:.1f} mm" in data["model"]["controller"]
    assert main(["sensitivity", "--offset", "5", "--cube", "150"]) == 0
    text = capsys.readouterr().out
    assert f"at the commanded point ({design.p_min:.5g}, {design.p_min:.5g}, {design.p_min:.5g}) mm" in text and "150 mm cube" in text


@pytest.mark.parametrize(
    "argv, words",
    [
        (["sensitivity"], "required: --offset"),
        (["sensitivity", "--offset", "inf"], "finite number"),
        (["sensitivity", "--offset", "5", "--cube", "0"], "--cube must be positive"),
        (["sensitivity", "--offset", "5", "--mu", "2"], "--mu must lie in (0, 1)"),
        (["sensitivity", "--offset", "400"], "outside their range"),
        (["sensitivity", "--offset", "100"], "parallel singularity"),
    ],
)
def test_cli_sensitivity_bad_input_is_one_line_and_exit_2(capsys, argv, words):
    assert main(argv) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.strip().splitlines()) == 1 and words in err

"""`qaxis_limits` and `orthoglide qaxis`: the paper's J-Space_0, each criterion met at both ends
(checked with the runtime's singular values), scaling with L, and one-line errors."""

import json

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from orthoglide_sym import jacobian, kinematics
from orthoglide_sym.cli import main
from orthoglide_sym.errors import InputError
from orthoglide_sym.qaxis import qaxis_limits

from .binding import qaxis_binding
from .strategies import link_lengths

KEYS = ("chi1", "chi2", "rho_min", "rho_max", "p_min", "p_max")
criteria = st.one_of(
    st.builds(lambda d: {"manipulability": d}, st.floats(0.01, 0.99)),
    st.builds(lambda k: {"condition": k}, st.floats(1.01, 20.0)),
    st.builds(lambda mu: {"transmission": mu}, st.floats(0.05, 0.99)),
    st.builds(lambda a, b: {"mu_min": a, "mu_max": b}, st.floats(0.05, 0.99), st.floats(1.01, 20.0)),
)


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def indices(p, L):
    """Manipulability, condition number, and transmission factors from svd of J^-1 at p (1,1,1)."""
    sigma = np.linalg.svd(jacobian.inverse_jacobian(np.full(3, p), L), compute_uv=False)
    return np.prod(sigma), sigma[0] / sigma[-1], 1 / sigma[0], 1 / sigma[-1]


# Section 6's J-Space_0 and C-Space_0 (mu in [0.5, 2]), exactly: chi1 = -1/4, chi2 = 1/2 (eq. 16 for [1/2, 2]), and
# eq. (7): rho = (1 - chi)/sqrt(1 + 2chi^2), p = -chi/sqrt(1 + 2chi^2), so rho(-1/4) = 5 sqrt(2)/6, p(-1/4) = sqrt(2)/6,
# rho(1/2) = 1/sqrt(6), p(1/2) = -1/sqrt(6) (the paper prints 1.1785, 0.2357, 0.4082, -0.4082)
J_SPACE_0 = {"chi1": -0.25, "chi2": 0.5, "rho_min": 1 / np.sqrt(6), "rho_max": 5 * np.sqrt(2) / 6, "p_min": -1 / np.sqrt(6), "p_max": np.sqrt(2) / 6}


def test_transmission_half_gives_the_papers_j_space_0():
    """Section 6: J-Space_0 and C-Space_0 to the last bits: a few roundings of eq. (16) and eq. (7)."""
    limits = qaxis_limits(transmission=0.5)
    assert {k: getattr(limits, k) for k in KEYS} == pytest.approx(J_SPACE_0, rel=1e-15, abs=0)


def test_cli_transmission_json_gives_j_space_0(capsys):
    code, out, err = run(capsys, "qaxis", "--transmission", "0.5", "--json")
    data = json.loads(out)
    assert code == 0 and err == ""
    assert {k: data[k] for k in KEYS} == pytest.approx(J_SPACE_0, rel=1e-15, abs=0)  # JSON keeps every digit
    assert data["q_minus"]["transmission_min"] == pytest.approx(0.5) and data["q_plus"]["transmission_max"] == pytest.approx(2)


def test_cli_text_lists_limits_and_index_values(capsys):
    code, out, _ = run(capsys, "qaxis", "--condition", "2", "--L", "200")
    assert code == 0
    assert "chi1 = -0.2  chi2 = 0.25" in out
    assert f"rho in [{200 * np.sqrt(0.5):.10g}, {200 * 2 / np.sqrt(3):.10g}]" in out  # rho(1/4), rho(-1/5)
    lines = out.strip().splitlines()
    assert len(lines) == 9 and lines[6].split()[-2:] == ["2", "2"]  # cond at Q+ and Q-


@given(criteria, link_lengths)
def test_each_criterion_holds_at_both_ends_and_is_binding(criterion, L):
    """At Q+ and Q- the svd of the runtime's J^-1 meets the bound, and at each end the bound that fixes it is reached."""
    limits = qaxis_limits(**criterion, L=L)
    values = {end: indices(point.p, L) for end, point in (("+", limits.q_plus), ("-", limits.q_minus))}
    for end, (w, cond, lo, hi) in values.items():
        if limits.criterion == "manipulability":
            assert w == pytest.approx(limits.bounds[0], rel=1e-9)
        elif limits.criterion == "condition":
            assert cond == pytest.approx(limits.bounds[0], rel=1e-9)
        else:
            lam_min, lam_max = limits.bounds
            assert lo >= lam_min * (1 - 1e-9) and hi <= lam_max * (1 + 1e-9)
            if qaxis_binding(lam_min, lam_max)[end] == "min":
                assert lo == pytest.approx(lam_min, rel=1e-9), end
            else:
                assert hi == pytest.approx(lam_max, rel=1e-9), end


@given(criteria, link_lengths)
def test_end_indices_and_joint_values_match_the_runtime(criterion, L):
    """The reported indices equal the svd ones; rho_min, rho_max are the inverse kinematics of p_min, p_max."""
    limits = qaxis_limits(**criterion, L=L)
    for point in (limits.q_plus, limits.q_minus):
        reported = (point.manipulability, point.condition, point.transmission_min, point.transmission_max)
        np.testing.assert_allclose(reported, indices(point.p, L), rtol=1e-9)
        np.testing.assert_allclose(kinematics.inverse_kinematics(np.full(3, point.p), L), point.rho, rtol=1e-12)
    assert limits.chi1 < 0 < limits.chi2
    assert limits.rho_min < L < limits.rho_max and limits.p_min < 0 < limits.p_max


@given(criteria, link_lengths)
def test_limits_scale_with_L_and_chi_does_not(criterion, L):
    unit, scaled = qaxis_limits(**criterion), qaxis_limits(**criterion, L=L)
    assert (scaled.chi1, scaled.chi2) == (unit.chi1, unit.chi2)
    np.testing.assert_allclose([getattr(scaled, k) for k in KEYS[2:]], [L * getattr(unit, k) for k in KEYS[2:]], rtol=1e-12)


@given(st.floats(0.05, 0.99))
def test_symmetric_mu_min_mu_max_is_the_transmission_criterion(mu):
    assert qaxis_limits(mu_min=mu, mu_max=1 / mu) == qaxis_limits(transmission=mu)


@pytest.mark.parametrize(
    "kwargs, words",
    [
        ({}, "(got none)"),
        ({"manipulability": 0.5, "condition": 2}, "got manipulability, condition"),
        ({"transmission": 0.5, "mu_min": 0.4, "mu_max": 2}, "got transmission, mu_min, mu_max"),
        ({"mu_min": 0.5}, "got mu_min"),
        ({"manipulability": 1.0}, "manipulability must lie in (0, 1)"),
        ({"manipulability": float("nan")}, "manipulability must be finite"),
        ({"condition": 1.0}, "condition must lie in (1, inf)"),
        ({"condition": float("inf")}, "condition must be finite"),
        ({"condition": True}, "condition must be a number"),
        ({"transmission": 0.0}, "transmission must lie in (0, 1)"),
        ({"mu_min": 1.2, "mu_max": 2}, "mu_min must lie in (0, 1)"),
        ({"mu_min": 0.5, "mu_max": 1.0}, "mu_max must lie in (1, inf)"),
        ({"transmission": 0.5, "L": 0}, "L must be positive"),
        ({"transmission": "0.5; import os"}, "transmission must be a number"),
    ],
)
def test_bad_criteria_raise_input_error_naming_the_argument(kwargs, words):
    with pytest.raises(InputError) as exc:
        qaxis_limits(**kwargs)
    assert words in str(exc.value)


@pytest.mark.parametrize(
    "argv, words",
    [
        (["--transmission", "0.5", "--condition", "2"], "exactly one criterion"),
        ([], "exactly one criterion"),
        (["--mu-max", "2"], "got --mu-max"),
        (["--manipulability", "1.5"], "manipulability must lie in (0, 1)"),
        (["--condition", "0.5"], "condition must lie in (1, inf)"),
        (["--transmission", "nan"], "expected a finite number"),
        (["--transmission", "inf"], "expected a finite number"),
        (["--mu-min", "0.5", "--mu-max", "__import__('os')"], "expected a finite number"),
        (["--transmission", "0.5", "--L", "-2"], "L must be positive"),
    ],
)
def test_cli_bad_input_is_one_line_and_exit_2(capsys, argv, words):
    code, out, err = run(capsys, "qaxis", *argv)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and words in err

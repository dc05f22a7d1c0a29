"""The named constants against an independent 50-digit model (tests/mp_model.py), not the derivations."""

import mpmath
import pytest

from orthoglide_sym.constants import constants, value
from orthoglide_sym.errors import InputError

from . import mp_model as mp

TIGHT = mpmath.mpf(10) ** -40


def _findroot(f, x0):
    """Secant from x0 and x0 + 0.01 (a default second point of x0 + 1/4 could leave the workspace)."""
    x0 = mpmath.mpf(x0)
    return mpmath.findroot(f, (x0, x0 + mpmath.mpf("0.01")), tol=mpmath.mpf(10) ** -55)


def test_mu_star_is_where_the_q_minus_and_r_minus_limits_meet():
    """At mu*, the joint value where Q- reaches mu_min = mu* is the one where R- reaches mu_max = 1/mu*."""
    with mpmath.workdps(60):
        star = value("mu_star")
        q_minus = _findroot(lambda r: 1 / mp.singular_values((r, r, r))[0] - star, "0.49")
        r_minus = _findroot(lambda r: 1 / mp.singular_values(mp.r_point(r))[-1] - 1 / star, "0.49")
        assert abs(q_minus - r_minus) < TIGHT
        assert abs(q_minus - value("rho_min_at_mu_star")) < TIGHT
        assert abs(3 * star**3 - 17 * star**2 + 12 * star - 2) < TIGHT


def test_rho_max_at_mu_star_is_where_q_plus_reaches_mu_max():
    with mpmath.workdps(60):
        star = value("mu_star")
        q_plus = _findroot(lambda r: 1 / mp.singular_values((r, r, r))[-1] - 1 / star, "1.17")
        assert abs(q_plus - value("rho_max_at_mu_star")) < TIGHT


@pytest.mark.parametrize("name, left, right, guess", [("rho_SR", mp.s_point, mp.r_point, "0.11"), ("rho_RQ", mp.r_point, lambda r: (r, r, r), "0.22")])
def test_separating_constants_equate_the_largest_singular_values(name, left, right, guess):
    with mpmath.workdps(60):
        root = _findroot(lambda r: mp.singular_values(left(r))[0] - mp.singular_values(right(r))[0], guess)
        assert abs(root - value(name)) < TIGHT
        assert abs(1 / mp.singular_values(left(root))[0] - value(f"mu_min_at_{name}")) < TIGHT


def test_strategy1_threshold_puts_rho_max_on_the_flat_singularity():
    """1 + p(Q+) = sqrt(3/2) where Q+ is the Q-axis point with mu_max = 1/mu, at mu = 1 - sqrt(sqrt(1.5) - 1)."""
    with mpmath.workdps(60):
        mu = value("mu_strategy1_singular")
        assert abs(mu - (1 - mpmath.sqrt(mpmath.sqrt(mpmath.mpf(3) / 2) - 1))) < TIGHT
        rho = _findroot(lambda r: 1 / mp.singular_values((r, r, r))[-1] - 1 / mu, "1.17")
        p = mp.direct_kinematics((rho, rho, rho))[0]
        assert abs(1 + p - mpmath.sqrt(mpmath.mpf(3) / 2)) < TIGHT


def test_constants_print_the_requested_digits():
    values = constants(45)
    assert values["mu_star"].startswith("0.5387074935126511832240919835770193551684")
    assert all(len(v.replace(".", "").lstrip("0")) == 45 for v in values.values())


@pytest.mark.parametrize("digits", [0, 61, 2.5, True])
def test_constants_refuse_bad_digits(digits):
    with pytest.raises(InputError, match="digits"):
        constants(digits)

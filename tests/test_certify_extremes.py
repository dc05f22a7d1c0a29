"""Certified global extremes (orthoglide_sym.certify: extreme, certify_indices, certify_design) against references
that do not use them: the paper's closed forms at the critical points (eqs. 31, 33, evaluated with mpmath), and the
brute-force oracle tests/bruteforce.py (numpy.linalg.svd on sampled and refined points)."""

import json
import math
from fractions import Fraction
from pathlib import Path

import mpmath
import pytest

from orthoglide_sym import certify, design
from orthoglide_sym.certify import matrices as mx
from orthoglide_sym.certify.balls import precision
from orthoglide_sym.cli import main
from orthoglide_sym.errors import InputError
from tests import bruteforce

F = Fraction


def _q_minus(r):  # eq. (31), first line: mu_min at Q- near the isotropic point
    return mpmath.mpf(1) / 3 + 2 * r / (3 * mpmath.sqrt(3 - 2 * r**2))


def _r_minus_max(r):  # eq. (33), second line: mu_max at R-
    return mpmath.mpf(1) / 2 + mpmath.sqrt(2 - r**2) / (2 * r)


def _contains(e, value, slack=0.0):
    return float(e.lower) - slack <= float(value) <= (math.inf if e.upper is None else float(e.upper)) + slack


def test_indices_enclose_the_closed_forms_at_q_minus_and_r_minus():
    """rho in [0.6, 1.1]: mu_min at Q- (31), mu_max at R- (33); enclosures of width <= 1e-8, mu_min attained exactly at Q-."""
    c = certify.certify_indices(0.6, 1.1)
    with mpmath.workdps(30):
        low, high = _q_minus(mpmath.mpf("0.6")), _r_minus_max(mpmath.mpf("0.6"))
    assert _contains(c.mu_min, low) and _contains(c.mu_max, high)
    assert c.mu_min.width <= F(1, 10**8) and c.mu_max.width <= F(1, 10**8) and c.complete and not c.singular
    assert c.mu_min.attained_at_vertex and c.mu_min.where == (F(0.6),) * 3  # the float 0.6 taken exactly
    # the R- point (0.6, 0.6, (r^2 (2 - r^2))^(1/4)), eq. (20), lies in the hull of the possible maximisers
    rho2 = (0.36 * (2 - 0.36)) ** 0.25
    assert any(float(lo) <= rho2 <= float(hi) for lo, hi in c.mu_max.box.bounds)


@pytest.mark.parametrize("lo, hi", [(0.45, 1.15), (0.3, 1.2), (0.8, 1.05)])
def test_certified_indices_bracket_the_brute_force_extremes(lo, hi):
    """No sampled point beats the certified bound, and the brute-force extremes come within 1e-6 of it."""
    c = certify.certify_indices(lo, hi)
    b = bruteforce.joint_box_extremes(lo, hi, index="transmission")
    assert float(c.mu_min.lower) - 1e-12 <= b.low.value <= float(c.mu_min.upper) + 1e-6
    assert float(c.mu_max.lower) - 1e-6 <= b.high.value <= float(c.mu_max.upper) + 1e-12


@pytest.mark.parametrize("index, pick", [("transmission", "min"), ("transmission", "max"), ("manipulability", "min"), ("manipulability", "max"),
                                         ("condition", "max")])
def test_cube_extremes_bracket_the_brute_force_extremes(index, pick):
    lo, hi = -0.3, 0.2
    e = certify.extreme(index, pick, lo, hi, "cartesian")
    b = bruteforce.cube_extremes(lo, hi, index=index)
    value = b.low.value if pick == "min" else b.high.value
    slack = 1e-6
    if pick == "min":
        assert float(e.lower) - 1e-12 <= value <= float(e.upper) + slack
    else:
        assert float(e.lower) - slack <= value <= float(e.upper) + 1e-12
    assert e.complete and e.width <= F(1, 10**8)


def test_condition_minimum_is_one_at_the_isotropic_point():
    e = certify.extreme("condition", "min", 0.7, 1.1)
    assert e.lower == 1 and e.upper - 1 < F(1, 10**12) and e.where == (1, 1, 1)


def test_constrained_joint_box_is_bounded_under_the_software_limit():
    """Strategy 1 at mu = 1/2: W_rho is singular, the limit rho_x + rho_y + rho_z <= 3 rho(Q+) restores a finite mu_max."""
    lo, hi, _, _, cut = design.unit_limits(1, design.criterion(mu=0.5))
    singular = certify.extreme("transmission", "max", lo, hi)
    assert singular.upper is None and singular.witness is not None
    assert all(lo <= v <= hi for v in singular.witness)
    with precision(128):
        assert mx.assembly_margin_at(singular.witness) < 0  # beyond the region R_L of eq. (4): W_rho holds a singular point
    limited = certify.extreme("transmission", "max", lo, hi, rho_sum_max=cut)
    b = bruteforce.joint_box_extremes(lo, hi, rho_sum_max=cut, index="transmission")
    assert limited.upper is not None and float(limited.lower) - 1e-6 <= b.high.value <= float(limited.upper) + 1e-12
    assert sum(limited.where) <= F(cut)


def test_a_spent_budget_gives_a_wider_enclosure_that_still_holds():
    e = certify.extreme("transmission", "min", 0.3, 1.2, max_boxes=30)
    b = bruteforce.joint_box_extremes(0.3, 1.2, index="transmission")
    assert not e.complete and float(e.lower) - 1e-12 <= b.low.value


def test_singular_joint_box_makes_the_manipulability_minimum_zero():
    e = certify.extreme("manipulability", "min", 0.5, 1.3)
    assert e.lower == e.upper == 0 and e.witness is not None


@pytest.mark.parametrize(
    "kwargs, words",
    [
        (dict(index="transmission", pick="min", lo=0.5, hi=0.9), "0 < lo <= 1 <= hi <= 2"),
        (dict(index="transmission", pick="min", lo=-0.8, hi=0.5, coordinates="cartesian"), "cylinders"),
        (dict(index="volume", pick="min", lo=0.5, hi=1.1), "index"),
        (dict(index="transmission", pick="min", lo=0.5, hi=1.1, rho_sum_max=2.5), "rho_sum_max"),
        (dict(index="transmission", pick="min", lo=0.5, hi=1.1, width=0), "width"),
    ],
)
def test_bad_arguments_name_themselves(kwargs, words):
    with pytest.raises(InputError, match=words):
        certify.extreme(**kwargs)


def test_design_certificate_of_a_mild_strategy_3_design_holds():
    d = design.design(200.0, strategy=3, mu=0.8)
    (c,) = certify.certify_design(d)
    data = c.as_dict()
    assert data["holds"] is True and data["joint_space"]["regular"] is True and set(data["cube"]) >= {"mu_min", "mu_max"}
    assert F(data["slack"]) <= F(1, 10**14) and data["strict"] == (data["slack"] == "0")  # on its bound up to binary64 rounding
    s = d.strategies[0]
    b = bruteforce.cube_extremes(s.p_min / s.L, s.p_max / s.L, index="transmission")
    assert F(data["cube"]["mu_min"]["lower"]) <= F(b.low.value) and F(b.high.value) <= F(data["cube"]["mu_max"]["upper"])
    assert F(data["cube"]["mu_min"]["lower"]) >= F(0.8) - F(data["slack"]) - F(1, 10**15)  # outward rounding to 15 decimals


@pytest.mark.slow
def test_prototype_design_certificates_say_how_far_the_bounds_may_be_exceeded():
    """Section 6 prototype: strategies 1, 2 sit on their bounds up to binary64 rounding, strategy 3 holds strictly."""
    certificates = certify.certify_design(design.design(200.0, mu=0.5))
    by = {c.strategy: c for c in certificates}
    assert by[3].holds
    for k in (1, 2):
        assert all(v is not None and v < F(1, 10**14) for v in by[k].cube.exceeds_by.values())
    assert by[1].joint_space.singularity.singular_point is not None and by[1].limited.singularity.regular
    assert by[2].joint_space.singularity.regular and by[3].joint_space.singularity.regular


def test_cli_indices_certify_json_adds_outward_decimal_enclosures(capsys):
    assert main(["indices", "--rho-min", "0.6", "--rho-max", "1.1", "--certify", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    certified = data["certified"]
    assert set(certified) == {"mu_min", "mu_max"} and all(set(v) == {"lower", "upper"} for v in certified.values())
    for key in ("mu_min", "mu_max"):
        lower, upper = F(certified[key]["lower"]), F(certified[key]["upper"])
        assert lower <= F(data[key]) <= upper and upper - lower <= F(1, 10**8)


def test_cli_indices_certify_text_and_singular_box(capsys):
    assert main(["indices", "--rho-min", "0.6", "--rho-max", "1.3", "--certify"]) == 0
    out = capsys.readouterr().out
    assert "mu_min in [0.598239804746342, 0.598239804746343]" in out and "mu_max in unbounded (a parallel singularity)" in out


def test_cli_design_certify_json_has_a_certificate_per_strategy(capsys):
    assert main(["design", "--cube", "100", "--mu", "0.8", "--strategy", "3", "--certify", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    (entry,) = data["strategies"]
    c = entry["certificate"]
    assert set(c) >= {"cube", "joint_space", "holds", "proved"} and set(c["joint_space"]) >= {"mu_min", "mu_max", "regular"}
    assert c["holds"] is True and "binary64" in c["proved"] and F(c["slack"]) <= F(1, 10**14)


def test_cli_certify_prose_has_no_dict_repr_and_no_one_boxes(capsys):
    assert main(["certify", "--what", "singularity", "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "{" not in out and "1 boxes" not in out and "The joint space of strategy 1 is singular" in out


def test_an_excess_is_worded_as_proved_only_when_the_whole_enclosure_is_beyond_the_bound():
    """Strategy 3's W_rho at mu in [0.4, 3] reaches mu_max in [3 + 2.95e-9, 3 + 3.43e-9]: proved beyond 3, not 'may exceed'."""
    from types import SimpleNamespace

    from orthoglide_sym.cli.certified import _excess

    def space(lower, upper, name="mu_max"):
        reach = upper - Fraction(3) if name == "mu_max" else Fraction(2, 5) - lower
        return SimpleNamespace(exceeds_by={name: reach}, extremes={name: SimpleNamespace(lower=lower, upper=upper)})

    bounds = {"mu_max": Fraction(3), "mu_min": Fraction(2, 5)}
    beyond = _excess(space(Fraction(3) + Fraction(295, 10**11), Fraction(3) + Fraction(343, 10**11)), bounds)
    assert beyond == "mu_max exceeds its bound (proved) by 2.9E-9 to 3.5E-9", beyond
    straddling = _excess(space(Fraction(3) - Fraction(1, 10**12), Fraction(3) + Fraction(1, 10**12)), bounds)
    assert straddling == "mu_max may exceed its bound by at most 1E-12", straddling
    below = _excess(space(Fraction(2, 5) - Fraction(2, 10**9), Fraction(2, 5) - Fraction(1, 10**9), "mu_min"), bounds)
    assert below == "mu_min exceeds its bound (proved) by 1E-9 to 2E-9", below


def test_claims_show_recorded_enclosures_rounded_outward():
    """eq36-certified printed 'mu_max <= 3.33333333' at mu = 3/10, where the certified upper end is 3.333333333333335."""
    from derivations.certified import _places, _shown

    assert _places(Fraction(10, 3), up=True) == "3.33333334" and _places(Fraction(10, 3), up=False) == "3.33333333"
    assert _places(Fraction(-10, 3), up=True) == "-3.33333333" and _places(Fraction(1, 2), up=True) == "0.50000000"
    assert _shown({"lower": "0.55", "upper": "0.55"}) == "[0.55000000, 0.55000000]"
    assert _shown({"lower": "0.429894245", "upper": "0.4298942451"}) == "[0.42989424, 0.42989425]"
    claim = next(c for c in json.loads((Path(__file__).resolve().parent.parent / "generated" / "claims.json").read_text())["claims"]
                 if c["id"] == "eq36-certified")
    assert "mu = 3/10: " in claim["derived"] and "mu_max <= 3.33333334 " in claim["derived"], claim["derived"][:200]

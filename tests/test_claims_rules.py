"""The rules that turn a check into a verdict (derivations/claims.py), at their boundaries: a printed number's
rounding, an identity checked symbolically or at 50 digits, and the order in which verdict_from decides."""

import mpmath
import pytest
import sympy as sp

from derivations import claims

x, y = sp.symbols("x y", real=True)


@pytest.mark.parametrize(
    "value, printed, expected",
    [
        ("0.12345", "0.1234", True),  # exactly half a unit away: rounds either way, accepted
        ("0.12335", "0.1234", True),
        ("0.1234500001", "0.1234", False),  # just beyond half a unit
        ("0.1233499999", "0.1234", False),
        ("0.1236", "0.1234", False),  # two units
        ("0.1235", "0.1234", False),  # one unit
        ("-0.40825", "-0.4082", True),
        ("-0.408251", "-0.4082", False),
        ("200.5", "200", True),  # no decimals: half of one
        ("200.6", "200", False),
        ("2.1583123951777", "2.16", True),
        ("2.1651", "2.16", False),
    ],
)
def test_rounds_to_accepts_half_a_unit_of_the_last_printed_digit_and_no_more(value, printed, expected):
    """Values as decimal strings, exact (as `global_indices.digits` gives them); a binary value carries its rounding."""
    assert claims.rounds_to(value, printed) is expected


def test_rounds_to_reads_floats_by_their_shortest_repr_and_infinity_only_as_inf():
    assert claims.rounds_to(0.12345, "0.1234") and not claims.rounds_to(0.1236, "0.1234")
    with mpmath.workdps(40):  # a binary mpf is not 0.12345: 4e-18 beyond half a unit, refused
        assert not claims.rounds_to(mpmath.mpf(0.12345), "0.1234")
    assert claims.rounds_to(mpmath.inf, "inf") and claims.rounds_to(float("inf"), "inf")
    assert not claims.rounds_to(1e300, "inf")


def test_check_equal_proves_an_identity_symbolically():
    check = claims.check_equal(sp.sin(x) ** 2 + sp.cos(x) ** 2, sp.Integer(1))
    assert (check.equal, check.method) == (True, "symbolic")


@pytest.mark.parametrize("difference", [sp.Rational(1, 10**20), -sp.Rational(1, 10**20), sp.Integer(1), -sp.Integer(1), x / 10**30])
def test_check_equal_finds_a_difference_at_50_digits_of_either_sign(difference):
    """1e-20 (or x 1e-30) is far above the numeric tolerance 1e-40: a counterexample, whatever its sign."""
    check = claims.check_equal(x + y, x + y + difference)
    assert check.equal is False and "counterexample" in check.evidence


def test_check_equal_of_matrices_needs_every_entry():
    check = claims.check_equal(sp.Matrix([x, y]), sp.Matrix([x, y + 1]))
    assert check.equal is False and "entry (1, 0)" in check.evidence
    assert claims.check_equal(sp.Matrix([x, y]), sp.Matrix([x, y, 0])).equal is False  # shapes differ


def test_check_equal_falls_back_on_50_digits_where_simplify_cannot_decide():
    """A Max goes straight to the numeric check: equal at every sample point, said so."""
    check = claims.check_equal(sp.Max(x, y), (x + y + sp.Abs(x - y)) / 2)
    assert (check.equal, check.method) == (True, "numeric") and "50 digits" in check.evidence
    assert claims.check_equal(sp.Max(x, y), sp.Min(x, y), {x: (0, 1), y: (2, 3)}).equal is False


ARGS = dict(id="c", section="1", title="t", paper="printed", derived="derived", method="numeric", evidence="e")


@pytest.mark.parametrize(
    "outcome, expected",
    [
        (dict(holds=True, holds_on="a smaller domain", corrected="the right form"), "confirmed"),
        (dict(holds=False, holds_on="a smaller domain", corrected="the right form"), "domain-restricted"),  # restriction first
        (dict(holds=False, holds_on="a smaller domain"), "domain-restricted"),
        (dict(holds=False, corrected="the right form"), "erratum"),
        (dict(holds=False, corrected=""), "not-reproduced"),  # an empty correction corrects nothing
        (dict(holds=False), "not-reproduced"),
    ],
)
def test_verdict_from_decides_in_order_confirmed_restricted_erratum_not_reproduced(outcome, expected):
    claim = claims.verdict_from(**ARGS, **outcome)
    assert claim.verdict == expected
    assert (claim.domain is not None) == (expected == "domain-restricted")


def test_compare_confirms_an_identity_and_corrects_a_wrong_form():
    right = claims.compare("c", "1", "t", (x + 1) ** 2, x**2 + 2 * x + 1, derivation="by hand")
    wrong = claims.compare("c", "1", "t", (x + 1) ** 2, x**2 + 1, derivation="by hand")
    assert (right.verdict, right.corrected) == ("confirmed", None)
    assert wrong.verdict == "erratum" and wrong.corrected == claims.text(x**2 + 1) and "counterexample" in wrong.evidence

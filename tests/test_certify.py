"""Proofs by enclosure: the balls contain the constants, a wrong claim is not certified."""

import json
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import mpmath
import pytest

from orthoglide_sym import certify
from orthoglide_sym.certify import transmission
from orthoglide_sym.certify.boxes import Box
from orthoglide_sym.cli import certify as cli_certify
from orthoglide_sym.cli import main
from orthoglide_sym.constants import value

ROOT = Path(__file__).resolve().parent.parent
STORED = json.loads((ROOT / "derivations" / "certificates.json").read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def enclosures():
    return certify.enclose_constants()


def test_enclosures_contain_the_mpmath_constants(enclosures):
    """The stored constants are 60-significant-digit roundings: inside the ball widened by |v| 1e-59 (>= half a unit)."""
    with mpmath.workdps(80):
        for name, e in enclosures.items():
            v = value(name)
            slack = abs(v) * mpmath.mpf(10) ** -59
            assert mpmath.mpf(e.lower) - slack <= v <= mpmath.mpf(e.upper) + slack, name


def test_enclosures_narrower_than_1e_40(enclosures):
    assert all(e.width < Fraction(1, 10**40) for e in enclosures.values())


def test_constant_certificates_reproduce_the_record(enclosures):
    assert {k: {"lower": e.lower, "upper": e.upper} for k, e in enclosures.items()} == {
        k: {"lower": v["lower"], "upper": v["upper"]} for k, v in STORED["constants"].items()
    }


def test_cli_constants_json_shape(capsys):
    assert main(["certify", "--what", "constants", "--json", "--quiet"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert set(data) == set(STORED["constants"])
    assert all(set(v) == {"lower", "upper"} and Fraction(v["lower"]) < Fraction(v["upper"]) for v in data.values())


@pytest.mark.parametrize("argv", [["certify", "--what", "nothing"], ["certify", "--what", "prop1", "--record", "x.json"]])
def test_cli_certify_errors_one_line_exit_2(argv):
    run = subprocess.run([sys.executable, "-m", "orthoglide_sym", *argv], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 2 and run.stderr.count("\n") == 1 and run.stderr.startswith("orthoglide: error:")


def test_singularity_certificates_match_the_record_and_the_design():
    recorded = STORED["singularity"]
    fresh = [r.as_dict() for r in certify.prototype_singularity()]
    assert fresh == recorded
    state = {r["label"]: r["regular"] for r in fresh}
    assert state == {"strategy 1": False, "strategy 1, software limit": True, "strategy 2": True, "strategy 3": True}


def test_singularity_certificate_finds_the_singular_set_left_by_the_software_limit_at_small_mu():
    """At mu = 1/4 the limit rho_x + rho_y + rho_z <= 3 rho(Q+) does not clear strategy 1's W_rho (claim sec6-software-limit)."""
    from orthoglide_sym.design import criterion, unit_limits
    from orthoglide_sym.qaxis import qaxis_limits

    lo, hi, *_ = unit_limits(1, criterion(mu=0.25))
    limit = Fraction(3 * qaxis_limits(transmission=0.25).rho_max)
    report = certify.certify_singularity_free("mu 1/4", Fraction(lo), Fraction(hi), limit)
    assert not report.regular and report.singular_point is not None
    point = [Fraction(v) for v in report.singular_point]
    assert sum(point) <= limit and all(Fraction(lo) <= v <= Fraction(hi) for v in point)  # a point of the set itself


def test_recorded_claims_say_undecided_for_boxes_neither_proved_nor_refuted():
    """Undecided boxes make a proposition's verdict undecided (not domain-restricted, which reads as refuted there)."""
    claims = {c["id"]: c for c in json.loads((ROOT / "generated" / "claims.json").read_text(encoding="utf-8"))["claims"]}
    for kind in cli_certify.PROPOSITIONS:
        c, stored = claims[kind], STORED[kind]
        if stored["undecided"]:
            assert c["verdict"] == "undecided" and "undecided boxes" in c["domain"]
        assert c["verdict"] != "domain-restricted"


def test_constants_evidence_states_the_recorded_decimals():
    from orthoglide_sym.certify.balls import DECIMALS

    claims = {c["id"]: c for c in json.loads((ROOT / "generated" / "claims.json").read_text(encoding="utf-8"))["claims"]}
    assert f"rounded outward to {DECIMALS} decimals" in claims["constants-certified"]["evidence"]
    assert all(len(v["lower"].split(".")[1]) == DECIMALS for v in STORED["constants"].values())


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["prop1", "corollary", "prop2"])
def test_proposition_certificates_reproduce_the_record(kind):
    fresh = cli_certify.record(kind)[0][kind]
    assert fresh == STORED[kind]


# ---- what a certificate must not claim: undecided boxes, boxes flint cannot evaluate, a Newton step without a root


def test_a_search_with_undecided_boxes_does_not_hold():
    """Proposition 1 on mu in [3/5, 13/20], four bisections deep: some boxes are closed, the ones holding Q+ or Q-
    are not (none refuted). The record says it does not hold, lists them, and its check finds them uncovered."""
    mu = (Fraction(3, 5), Fraction(13, 20))
    search = certify.certify_transmission("prop1", mu, max_depth=4)
    assert search.leaves and search.undecided and not search.refuted
    section = transmission.record("prop1", mu, 4, search)
    assert section["holds"] is False and len(section["undecided"]) == len(search.undecided)
    assert section["certified"] == len(search.leaves)
    assert transmission.check("prop1", section).startswith("prop1: no leaf covers")


def test_a_failure_of_the_arithmetic_proves_nothing(monkeypatch):
    """Where flint cannot evaluate a test's matrix (a series denominator or a square root's argument holding 0:
    ValueError, ArithmeticError), the test fails: no test proves the box, which the search leaves undecided."""
    mu = (Fraction(3, 5), Fraction(13, 20))
    box = Box((mu, (Fraction(0), Fraction(1, 8)), (Fraction(1, 8), Fraction(1, 4)), (Fraction(1, 4), Fraction(3, 8))))

    def unevaluable(*args):
        raise ValueError("a series denominator whose enclosure holds 0")

    monkeypatch.setattr(transmission, "_matrix", unevaluable)
    assert not any(transmission.run_test("prop1_upper", side, box, test) for side in transmission.SIDES for test in transmission.TESTS)
    search = certify.certify_transmission("prop1", mu, max_depth=0)
    assert (len(search.leaves), len(search.undecided), search.refuted) == (0, 1, [])


def test_an_indefinite_2x2_matrix_is_not_semidefinite():
    """[[1, 2], [2, 1]] has the eigenvalues 3 and -1: its diagonal is positive, its determinant -3 is not."""
    import flint

    assert not transmission._semidefinite([flint.arb(1), flint.arb(2), flint.arb(2), flint.arb(1)])
    assert transmission._semidefinite([flint.arb(2), flint.arb(1), flint.arb(1), flint.arb(2)])


def test_the_lemma_of_proposition_2_needs_every_interval_to_hold_zero():
    """A recorded lemma leaf of Proposition 2 passes its test; moved to l_z > 0, where [l_z, l_z + s*] misses 0 and the
    lemma says nothing, the same test fails."""
    from orthoglide_sym.certify import largest_cube
    from orthoglide_sym.certify.leaves import box_from_json

    section = STORED["prop2"]
    leaf = box_from_json(section["leaves"][section["closed_by"].index("lemma")], 4, "prop2 lemma leaf")
    name = largest_cube.branch(leaf.bounds[0])
    (lo, hi) = leaf.bounds[3]
    moved = Box(leaf.bounds[:3] + ((Fraction(1, 100), Fraction(1, 100) + hi - lo),))
    assert largest_cube.run_test(name, leaf, "lemma") and not largest_cube.run_test(name, moved, "lemma")


def test_an_undecided_singularity_box_is_not_regular():
    """[1, r]^3 with r just below sqrt(3/2): G < 1 on it (its largest value, at the corner (r, r, r), is 1 - 6e-15), but
    no box at depth 18 encloses G below 1 there, and no point proves G > 1. Undecided: neither regular nor singular."""
    r = Fraction(122474487139158, 10**14)
    assert r * r < Fraction(3, 2)
    report = certify.certify_singularity_free("tangent", Fraction(1), r)
    assert report.undecided > 0 and report.singular_point is None
    assert report.regular is False and report.as_dict()["regular"] is False


def test_interval_newton_refuses_a_slope_enclosing_zero():
    import flint

    from orthoglide_sym.certify.constants import _newton

    old, flint.ctx.prec = flint.ctx.prec, 256
    try:
        with pytest.raises(ArithmeticError, match="uniqueness not proved"):  # a double root: f' = 0 at it
            _newton(lambda x: (x - flint.arb("0.5")) ** 2, "0.5")
    finally:
        flint.ctx.prec = old


def test_interval_newton_refuses_an_interval_without_a_root():
    import flint

    from orthoglide_sym.certify.constants import _newton

    old, flint.ctx.prec = flint.ctx.prec, 256
    try:
        with pytest.raises(ArithmeticError, match="no root proved"):  # the root 0.499 lies outside [0.5 +- 1e-6]
            _newton(lambda x: x - flint.arb("0.499"), "0.5")
    finally:
        flint.ctx.prec = old

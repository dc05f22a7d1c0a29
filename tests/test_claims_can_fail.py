"""Every kind of claim can fail: perturbing its derived side changes its verdict.

One test per kind (identity, root, table row, range, certificate): the derived side is perturbed
through the module attribute the claim reads it from (or, for a certificate, a scratch copy of
derivations/certificates.json), the claim is recomputed, and its verdict must differ from the
recorded one. The derivations cache their results, so every cache is cleared before and after.
"""

import json
import sys

import pytest
import sympy as sp

from derivations import certified, cube, jacobian, printed, ranges, strategies
from derivations import critical_points as cp
from derivations import global_indices as gi
from orthoglide_sym import claims as record


def _clear_derivation_caches():
    for module in [m for name, m in sys.modules.items() if name == "derivations" or name.startswith("derivations.")]:
        for value in vars(module).values():
            if callable(getattr(value, "cache_clear", None)):
                value.cache_clear()


@pytest.fixture
def fresh(monkeypatch):
    """A monkeypatch under which the derivations recompute from scratch (and leave no perturbed value cached)."""
    _clear_derivation_caches()
    yield monkeypatch
    _clear_derivation_caches()


def recorded(claim_id):
    return next(c for c in record.claims() if c["id"] == claim_id)


def test_identity_claim_fails_when_the_derived_inverse_jacobian_is_perturbed(fresh):
    derived = jacobian.inverse_jacobian()
    fresh.setattr(jacobian, "inverse_jacobian", lambda: derived + sp.Matrix(3, 3, lambda i, j: jacobian.px / 100 if i == j == 0 else 0))
    claim = next(c for c in jacobian.claims() if c.id == "eq5")
    assert recorded("eq5")["verdict"] == "confirmed" and claim.verdict == "erratum"


def test_table1_takes_det_j_from_the_derived_inverse_jacobian_not_the_printed_7(fresh):
    fresh.setattr(printed, "EQ7", printed.EQ7.subs(jacobian.chi, -jacobian.chi))
    table1 = jacobian._table1()
    assert table1.derived == recorded("table1")["derived"] and table1.verdict == recorded("table1")["verdict"]
    eq7 = next(c for c in jacobian.claims() if c.id == "eq7")
    assert eq7.verdict == "erratum"  # the printed (7) is what eq7 checks


def test_table_row_claim_fails_when_the_derived_qaxis_inverse_jacobian_is_perturbed(fresh):
    derived = jacobian.qaxis_inverse_jacobian_in_chi()
    fresh.setattr(jacobian, "qaxis_inverse_jacobian_in_chi", lambda: derived.subs(jacobian.chi, jacobian.chi / 2))
    table1 = jacobian._table1()
    assert table1.derived != recorded("table1")["derived"] and "O: " not in (table1.corrected or "")
    assert "det J printed" in table1.corrected  # the det J column no longer agrees with the printed Table 1


def test_table3_fails_when_the_largest_cube_is_perturbed(fresh):
    p_min, p_max = cube.largest_cube()
    fresh.setattr(cube, "largest_cube", lambda: (p_min, p_max + sp.Rational(1, 100)))
    claim = strategies._table3_claim()
    assert recorded("table3")["verdict"] == "confirmed" and claim.verdict == "erratum"


def test_root_claim_fails_when_the_singularity_limit_is_perturbed(fresh):
    limit = gi.regular_rho_max()
    fresh.setattr(gi, "regular_rho_max", lambda: limit * (1 + sp.Rational(1, 100)))
    claim = strategies._threshold_claim()
    assert recorded("sec5.3-threshold")["verdict"] == "confirmed" and claim.verdict == "erratum"


def test_range_claim_fails_when_the_searched_range_is_perturbed(fresh):
    enclose = ranges._enclose

    def shifted(box, quantity):
        found = enclose(box, quantity)
        high = ranges.Extreme(found.high.lower * 1.01, found.high.upper * 1.01, found.high.where)
        return ranges.Range(found.low, high, found.method, found.how)

    fresh.setattr(ranges, "_enclose", shifted)
    claim = next(c for c in strategies._space_claims() if c.id == "sec6-C-Space0")
    assert recorded("sec6-C-Space0")["verdict"] == "confirmed" and claim.verdict == "erratum"
    assert "mu_max 2.00 (derived 2.02" in claim.corrected


def test_symmetric_limits_fail_when_a_critical_point_is_perturbed(fresh):
    values = cp.singular_values_on

    def tighter(kind, side):  # R-'s smallest singular value lowered: its bound on rho_min moves
        v = values(kind, side)
        return (v[0] * sp.Rational(99, 100), *v[1:]) if (kind, side) == ("R", "-") else v

    fresh.setattr(cp, "singular_values_on", tighter)
    eq36b = next(c for c in gi._symmetric_claims() if c.id == "eq36b")
    assert recorded("eq36b")["verdict"] == "confirmed" and eq36b.verdict == "erratum"


def test_certificate_claim_fails_when_an_enclosure_misses_the_derived_constant(fresh, tmp_path):
    data = json.loads(certified.SOURCE.read_text(encoding="utf-8"))
    data["constants"]["mu_star"] |= {"lower": "0.5388", "upper": "0.5389"}
    scratch = tmp_path / "certificates.json"
    scratch.write_text(json.dumps(data), encoding="utf-8")
    fresh.setattr(certified, "SOURCE", scratch)
    claim = next(c for c in certified.claims() if c.id == "constants-certified")
    assert recorded("constants-certified")["verdict"] == "confirmed" and claim.verdict == "not-reproduced"


def test_certificate_claim_fails_when_an_enclosure_is_too_wide(fresh, tmp_path):
    """An enclosure that holds the constant but is 1e-4 wide proves no 40 digits: not reproduced."""
    data = json.loads(certified.SOURCE.read_text(encoding="utf-8"))
    data["constants"]["mu_star"] |= {"lower": "0.5387", "upper": "0.5388"}
    scratch = tmp_path / "certificates.json"
    scratch.write_text(json.dumps(data), encoding="utf-8")
    fresh.setattr(certified, "SOURCE", scratch)
    claim = next(c for c in certified.claims() if c.id == "constants-certified")
    assert claim.verdict == "not-reproduced" and "derived value inside: True" in claim.derived


def test_singularity_claim_needs_a_proved_singular_point(fresh, tmp_path):
    """Strategy 1's W_rho is singular only where a point proves G > 1: a certificate left undecided (not regular, no
    point) does not confirm Table 4's 'singularity'."""
    data = json.loads(certified.SOURCE.read_text(encoding="utf-8"))
    (first,) = [r for r in data["singularity"] if r["label"] == "strategy 1"]
    first |= {"regular": False, "singular_point": None, "undecided": 3}
    scratch = tmp_path / "certificates.json"
    scratch.write_text(json.dumps(data), encoding="utf-8")
    fresh.setattr(certified, "SOURCE", scratch)
    claim = next(c for c in certified.claims() if c.id == "sec6-singularity-certified")
    assert recorded("sec6-singularity-certified")["verdict"] == "confirmed" and claim.verdict == "not-reproduced"
    assert "strategy 1: undecided" in claim.derived


@pytest.mark.parametrize("change", [dict(holds=False, undecided=[["0", "1"]] * 4), dict(undecided=[["0", "1"]] * 4), dict(certified=0)])
def test_a_proposition_with_undecided_boxes_is_not_confirmed(fresh, tmp_path, change):
    """Proposition 1 from a certificate that leaves boxes undecided (or says so only in part, or counts no leaf):
    undecided, never confirmed, though the sampling agrees."""
    data = json.loads(certified.SOURCE.read_text(encoding="utf-8"))
    data["prop1"] |= change
    scratch = tmp_path / "certificates.json"
    scratch.write_text(json.dumps(data), encoding="utf-8")
    fresh.setattr(certified, "SOURCE", scratch)
    claim = certified.proposition_claim("prop1", "5.3", "Proposition 1", "printed", True, "sampled")
    assert recorded("prop1")["verdict"] == "confirmed" and claim.verdict == "undecided"


def test_definitions_are_recorded_as_definitions():
    for claim_id in ("eq35", "eq37"):
        c = recorded(claim_id)
        assert (c["verdict"], c["method"]) == ("definition", "definition")
    assert not [c["id"] for c in record.claims() if c["method"] == "definition" and c["verdict"] != "definition"]

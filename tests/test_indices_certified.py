"""The fast `orthoglide indices` (a sampling search) against certified enclosures of mu_min and mu_max.

The grid is the recorded one (derivations/certificates.json, sections.grid; `orthoglide certify --what sections`):
joint limits through the regions and switches of (27) at rho_max = 6/5 (S- face, R- edge, Q-, Q+, near
rho_SR, rho_RQ and the edge -> Q- switch near 0.2397) and of (27) and (29) at rho_max = 21/20 and 23/20. A printed
value outside its enclosure by more than 1e-9 fails. The grid's rho_min are rationals, the command takes their
nearest binary64: the two W_rho differ by 1e-17 in rho_min, far below the tolerance. The slow tests rerun the
certificates of part of the grid and compare them with the record.
"""

import json
from fractions import Fraction
from pathlib import Path

import pytest

from orthoglide_sym.certify.sections import certify_point
from orthoglide_sym.cli import main

ROOT = Path(__file__).resolve().parent.parent
GRID = json.loads((ROOT / "derivations" / "certificates.json").read_text(encoding="utf-8"))["sections"]["grid"]
TOLERANCE = Fraction(1, 10**9)


def _id(entry):
    return f"{float(Fraction(entry['rho_min'])):.6g}-{float(Fraction(entry['rho_max'])):.6g}"


def _printed(capsys, rho_min, rho_max):
    assert main(["indices", "--rho-min", repr(rho_min), "--rho-max", repr(rho_max), "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def _outside(value, enclosure):
    """How far the value lies outside [lower, upper] (0 inside); an upper end None is unbounded."""
    v = Fraction(value)
    lower, upper = Fraction(enclosure["lower"]), None if enclosure["upper"] is None else Fraction(enclosure["upper"])
    return max(lower - v, Fraction(0) if upper is None else v - upper, Fraction(0))


def test_the_grid_covers_the_switch_regions_of_27_and_29():
    points = {(Fraction(g["rho_min"]), Fraction(g["rho_max"])) for g in GRID}
    at_6_5 = sorted(a for a, b in points if b == Fraction(6, 5))
    assert any(Fraction(11, 100) <= a <= Fraction(3, 25) for a in at_6_5)  # the face -> edge switch near rho_SR
    assert sum(Fraction(2396, 10000) <= a <= Fraction(2400, 10000) for a in at_6_5) >= 3  # the edge -> Q- switch
    assert any(Fraction(41, 50) <= a <= Fraction(83, 100) for a in at_6_5)  # the Q- -> Q+ switch
    assert {Fraction(21, 20), Fraction(23, 20)} <= {b for _, b in points}  # (29) switches with rho_max
    assert all(g["mu_min"]["complete"] and g["mu_max"]["complete"] for g in GRID)


@pytest.mark.parametrize("entry", GRID, ids=_id)
def test_printed_indices_lie_in_the_certified_enclosures(capsys, entry):
    rho_min, rho_max = float(Fraction(entry["rho_min"])), float(Fraction(entry["rho_max"]))
    printed = _printed(capsys, rho_min, rho_max)
    assert _outside(printed["mu_min"], entry["mu_min"]) <= TOLERANCE
    if printed["mu_max"] is None:  # a parallel singularity in W_rho: the certificate is unbounded too
        assert entry["mu_max"]["upper"] is None
    else:
        assert _outside(printed["mu_max"], entry["mu_max"]) <= TOLERANCE


@pytest.mark.slow
@pytest.mark.parametrize("entry", GRID[::4], ids=_id)
def test_grid_certificates_reproduce_the_record(entry):
    fresh = certify_point(Fraction(entry["rho_min"]), Fraction(entry["rho_max"]))
    assert fresh == entry

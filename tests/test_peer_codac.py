"""The certify engine and its peer, Codac's interval set inversion (SIVIA), agree on the singularity-freeness of joint boxes.

Where one proves a box W_rho regular, the other finds no singular point in it; where one exhibits a singular point,
the other proves nothing regular there. Codac is the extra `peer` (benchmark-only); without it these tests skip.
"""

import importlib.util
import json
import math
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest

if importlib.util.find_spec("codac") is None:  # not imported here: the benchmark module imports it and keeps its rounding mode to itself
    pytest.skip("Codac is not installed (pip install -e '.[peer]'): nothing to compare the engine with", allow_module_level=True)
pytest.importorskip("flint", reason="python-flint is not installed: the certify engine needs it")

from orthoglide_sym import certify  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
SQRT_3_2 = Fraction(12247448713915890491, 10**19)  # just above sqrt(3/2), the singular corner (r, r, r)


@pytest.fixture(scope="module")
def peer():
    """benchmarks/certify_vs_codac.py, which prints the Codac functions from the derivations."""
    spec = importlib.util.spec_from_file_location("certify_vs_codac", ROOT / "benchmarks" / "certify_vs_codac.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclasses look their module up
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def margin(peer):
    return peer.margin_function()


def test_codac_keeps_its_upward_rounding_to_itself(peer):
    """Importing Codac leaves the process rounding upward (found: math.exp(1) changed in its last bit and the engine's
    floats with it); the benchmark restores the mode at once and gives it back to Codac only inside codac_rounding(),
    where Codac's enclosures need it (to nearest some are wrong)."""
    assert math.exp(1) == 2.718281828459045 and math.sqrt(2) == 1.4142135623730951
    codac = peer.codac
    with peer.codac_rounding():
        for q in range(3, 2000, 7):
            third, root = codac.Interval(1) / codac.Interval(q), codac.sqrt(codac.Interval(q))
            assert Fraction(third.lb()) < Fraction(1, q) < Fraction(third.ub()) and Fraction(root.lb()) ** 2 < q < Fraction(root.ub()) ** 2
    assert math.exp(1) == 2.718281828459045


def _boxes(peer):
    """The prototype's strategy boxes (strategy 1's holds a singular point), and boxes on either side of sqrt(3/2)."""
    strategies = [peer.strategy_box(s) for s in (1, 2, 3)]
    return strategies + [(Fraction(3, 10), SQRT_3_2 - Fraction(1, 10**6)), (Fraction(1), Fraction(13, 10)), (Fraction(6, 5), SQRT_3_2 + Fraction(1, 10**4))]


def _paving(peer, margin, lo, hi):
    return peer.sivia([(lo, hi)] * 3, margin, peer.positive(1), float(hi - lo) / 64).paving


def _inside(box, point) -> bool:
    return all(box[i].lb() <= float(v) <= box[i].ub() for i, v in enumerate(point))


def test_where_one_tool_proves_a_box_regular_the_other_finds_no_singular_point(peer, margin):
    verdicts = []
    for lo, hi in _boxes(peer):
        ours = certify.certify_singularity_free("box", lo, hi)
        paving = _paving(peer, margin, lo, hi)
        outside, undecided = peer.leaves(paving, "outer_complem"), peer.leaves(paving, "bound")
        if ours.regular:
            assert not outside, (lo, hi, "Codac proves a box of W_rho singular that the engine proves regular")
        if not outside and not undecided:  # Codac proves W_rho regular
            assert ours.singular_point is None, (lo, hi, ours.singular_point)
        if ours.singular_point is not None:
            point = [Fraction(v) for v in ours.singular_point]
            assert all(lo <= v <= hi for v in point)
            assert not any(_inside(b, point) for b in peer.leaves(paving, "inner")), (lo, hi, "Codac proves the engine's singular point regular")
            with peer.codac_rounding():
                at_point = margin.eval(peer.codac.IntervalVector([[float(v), float(v)] for v in point]))  # the point's coordinates are floats
            assert at_point[0].ub() < 0, (lo, hi, "Codac does not confirm the engine's singular point")
        if outside:
            assert ours.singular_point is not None, (lo, hi, "Codac proves a part of W_rho singular; the engine finds no singular point")
        verdicts.append((ours.regular, not outside and not undecided, bool(outside)))
    # both verdicts occur, and both tools reach them: the comparison is not vacuous
    assert (True, True, False) in verdicts and (False, False, True) in verdicts, verdicts


def test_the_benchmark_prints_both_tools_rows_with_the_documented_keys():
    """benchmarks/certify_vs_codac.py --json on problem 1: one row a tool and a box, the same verdicts (no timing is asserted)."""
    out = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "certify_vs_codac.py"), "--only", "1", "--json"], capture_output=True, text=True,
                         check=True, cwd=ROOT)
    rows = json.loads(out.stdout)
    assert {"problem", "tool", "boxes", "certified_fraction", "undecided_fraction", "seconds"} <= set(rows[0])
    assert sorted((r["problem"][:2], r["tool"]) for r in rows) == [("1a", "codac"), ("1a", "orthoglide"), ("1b", "codac"), ("1b", "orthoglide")]
    assert {(r["problem"][:2], r["verdict"]) for r in rows} == {("1a", "regular"), ("1b", "singular")}
    assert all(r["boxes"] >= 1 and r["seconds"] > 0 for r in rows)
    assert all(r["certified_fraction"] == pytest.approx(1) and r["undecided_fraction"] == 0 for r in rows if r["problem"].startswith("1a"))

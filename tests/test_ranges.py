"""The search the claims take their ranges from (derivations/ranges.py) against an independent brute force.

derivations.numeric.search is lambdified from the derivations and never reuses the runtime; the
brute force (tests/bruteforce.py) is a third, separate implementation. The claims' ranges are
trusted to the agreement tested here (1e-9 relative), until certificates replace the search.
"""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from derivations import numeric, ranges

from . import bruteforce as bf

joint_limits = st.tuples(st.floats(0.15, 0.95), st.floats(1.02, 1.22))
cube_limits = st.tuples(st.floats(-0.45, -0.02), st.floats(0.02, 0.22))


def _agree(found, brute):
    for a, b in ((found.low, brute.low.value), (found.high, brute.high.value)):
        assert float(a) == pytest.approx(b, rel=1e-9)


@settings(max_examples=8, deadline=None)
@given(joint_limits)
def test_joint_box_range_agrees_with_brute_force(limits):
    _agree(ranges.transmission(numeric.Box(*limits)), bf.joint_box_extremes(*limits))


@settings(max_examples=8, deadline=None)
@given(cube_limits)
def test_cube_range_agrees_with_brute_force(limits):
    _agree(ranges.transmission(numeric.Box(*limits, "cartesian")), bf.cube_extremes(*limits))


def test_cut_joint_box_range_agrees_with_brute_force():
    """Strategy 1's joint space at mu = 1/2 under its software limit (Section 6)."""
    lo, hi, cut = 0.408248290463863, 1.2357022603955158, 3 * 1.1785113019775793
    _agree(ranges.transmission(numeric.Box(lo, hi, sum_max=cut)), bf.joint_box_extremes(lo, hi, rho_sum_max=cut))
    assert float(ranges.assembly_margin(numeric.Box(lo, hi, sum_max=cut))) > 0 > float(ranges.assembly_margin(numeric.Box(lo, hi)))


def test_an_extreme_knows_its_printed_rounding():
    e = ranges.Extreme(0.51823, 0.51824, (0.0, 0.0, 0.0))
    assert e.rounds_to("0.518") and not e.rounds_to("0.519")
    assert not ranges.Extreme(0.5184, 0.5186, (0.0, 0.0, 0.0)).rounds_to("0.518")  # an enclosure straddling a rounding boundary

"""The extremes' search (orthoglide_sym/extremes.py) against the brute force (tests/bruteforce.py) on boxes where its
refinement decides the answer to the accuracy the runtime states (1e-9, README)."""

import pytest

from orthoglide_sym import extremes

from . import bruteforce as bf


@pytest.mark.parametrize(
    "lo, hi, rho_sum_max",
    [
        # the largest factor on the edge (lo, lo, t) just below the vertex the cut leaves, t = 0.27995 < hi: a candidate
        # that falls behind the vertex after its first stencil and overtakes it later (dropped too early: 1.4e-8 short)
        (0.05546016794849866, 0.2801182126088426, 0.7920309622098135),
    ],
)
def test_a_cut_joint_box_whose_largest_factor_lies_next_to_a_vertex(lo, hi, rho_sum_max):
    low, high = extremes.search([(extremes.Box(lo, hi, rho_sum_max=rho_sum_max), "transmission")])[0]
    oracle = bf.joint_box_extremes(lo, hi, rho_sum_max=rho_sum_max)
    assert abs(low.value - oracle.low.value) <= 1e-9 * oracle.low.value
    assert abs(high.value - oracle.high.value) <= 1e-9 * oracle.high.value
    assert high.kind == "R-" and hi - high.where[2] > 1e-4  # inside the edge, not at its end

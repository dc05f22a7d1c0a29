"""Global indices over W_rho (eqs. 27-36) against the brute-force oracle over the whole of W_rho.

The paper claims only the critical points Q, R, S compete. The comparison runs over the whole
rectangle (rho_min, rho_max) in (0, 1) x (1, sqrt(1.5)): the runtime's search (`indices`) must
agree with the oracle, and the paper's point formulas must agree wherever they are exact (mu_max
everywhere, mu_min above rho_RQ), while below rho_RQ the oracle exhibits the shortfall of claim eq27.
"""

import json

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from orthoglide_sym.generated import global_indices as gi

from orthoglide_sym import indices
from orthoglide_sym.cli import main
from orthoglide_sym.constants import value
from orthoglide_sym.errors import InputError

from . import bruteforce as bf
from . import mp_model

RHO_RQ = float(value("rho_RQ"))
SQRT_3_2 = np.sqrt(1.5)
RECTANGLE = [(lo, hi) for lo in (0.05, 0.1, 0.2, 0.3, 0.45, 0.6, 0.75, 0.9, 0.98) for hi in (1.02, 1.08, 1.15, 1.2, 1.22)]


@pytest.fixture(scope="module")
def comparison():
    """(lo, hi, oracle, runtime, point formula) over a grid of the rectangle."""
    rows = []
    for lo, hi in RECTANGLE:
        oracle = bf.joint_box_extremes(lo, hi)
        runtime = indices.global_indices(lo, hi)
        point_low, point_high = indices.point_formula_indices(lo, hi)
        rows.append((lo, hi, oracle, runtime, float(point_low), float(point_high)))
    return rows


def test_runtime_indices_equal_the_brute_force_extremes_over_the_rectangle(comparison):
    worst = max(
        (max(abs(r.mu_min - o.low.value), abs(r.mu_max - o.high.value) / o.high.value), lo, hi) for lo, hi, o, r, *_ in comparison
    )
    assert worst[0] < 1e-8, f"largest discrepancy {worst[0]:.3g} at (rho_min, rho_max) = {worst[1:]}"


def test_point_formula_for_mu_max_is_exact_everywhere(comparison):
    for lo, hi, oracle, _, _, point_high in comparison:
        assert point_high == pytest.approx(oracle.high.value, rel=1e-9), (lo, hi)


def test_point_formula_for_mu_min_is_exact_above_rho_rq_and_too_high_below(comparison):
    """Claim eq27: above rho_RQ only Q-, Q+ compete; below it R-, S- over-estimate mu_min."""
    for lo, hi, oracle, _, point_low, _ in comparison:
        if lo > RHO_RQ + 0.01:
            assert point_low == pytest.approx(oracle.low.value, rel=1e-9), (lo, hi)
        elif lo < RHO_RQ - 0.01:
            assert point_low > oracle.low.value + 1e-4, (lo, hi)
            assert oracle.low.stratum in ("edge", "face"), (lo, hi)


def test_extremes_lie_on_the_boundary_of_w_rho(comparison):
    """The interior of W_rho never beats its boundary (Section 5.1)."""
    for lo, hi, oracle, *_ in comparison:
        inner_low, inner_high = oracle.by_stratum["interior"]
        assert inner_low.value >= oracle.low.value - 1e-12 and inner_high.value <= oracle.high.value + 1e-12, (lo, hi)


def _switch_regions():
    """Joint limits across every switch of the minimiser (27) and of the maximiser (29).

    (27): from S- to the edge family near rho_min = 0.1175 and from the edge family to Q- near 0.2397 (where
    the printed rho_SR = 0.1093 and rho_RQ = 0.2240 are off, claim eq27), and from Q- to Q+ across phi_QQ (28);
    (29): from R- to Q+ across phi_RQ (30). Each curve is crossed at a few points, 1e-3 on either side.
    """
    near_27 = [(lo, hi) for lo in (*np.linspace(0.112, 0.122, 6), *np.linspace(0.2394, 0.2400, 7)) for hi in (1.02, 1.12, 1.15, 1.22)]
    qq = np.transpose(gi.qq_curve(np.linspace(0.02, 0.23, 5)))
    rq = np.transpose(gi.rq_curve(np.linspace(-0.45, -0.05, 5)))
    across = [(lo + d, hi) for lo, hi in qq for d in (-1e-3, 1e-3)] + [(lo, hi + d) for lo, hi in rq for d in (-1e-3, 1e-3)]
    return near_27 + [(float(lo), float(hi)) for lo, hi in across if hi < SQRT_3_2]


def test_runtime_indices_equal_a_dense_brute_force_across_the_switches_to_1e_9():
    """The fast search refines every local extreme of its scans: near a switch two of them compete (found:
    at rho_min = 0.2397 the best sample was the Q- vertex and an interior dip of the edge was missed by 2.7e-5)."""
    grid = _switch_regions()
    runtime = indices.global_indices([lo for lo, _ in grid], [hi for _, hi in grid])
    assert len(runtime) == len(grid)
    for (lo, hi), r in zip(grid, runtime):
        oracle = bf.joint_box_extremes(lo, hi, resolution=24)
        assert (r.rho_min, r.rho_max) == (lo, hi)
        assert abs(r.mu_min - oracle.low.value) <= 1e-9, (lo, hi, r.mu_min, oracle.low.value)
        assert abs(r.mu_max - oracle.high.value) <= 1e-9 * oracle.high.value, (lo, hi, r.mu_max, oracle.high.value)


def test_runtime_indices_just_below_the_switch_to_q_minus_to_1e_9():
    """mu_min moves from an interior dip of the edge (lo, lo, t) to the vertex Q- as rho_min grows past about 0.2398
    (claim eq27). Just below the switch, located here by bisecting the brute force's stratum, the dip wins by less
    than one zoom stencil resolves: the search must keep refining it although it starts behind Q- (a candidate dropped
    as soon as it is behind is 1e-7 off 1e-6 below the switch)."""
    hi, (below, above) = 1.22, (0.2390, 0.2405)
    for _ in range(30):
        mid = (below + above) / 2
        below, above = (mid, above) if bf.joint_box_extremes(mid, hi, resolution=24).low.stratum == "edge" else (below, mid)
    lows = below - np.geomspace(1e-8, 1e-6, 6)
    for lo, r in zip(lows, indices.global_indices(lows, hi)):
        oracle = bf.joint_box_extremes(lo, hi, resolution=24).low
        assert oracle.stratum == "edge" and abs(r.mu_min - oracle.value) <= 1e-9, (lo, r.mu_min, oracle.value)


@settings(max_examples=15)
@given(st.floats(0.02, 0.99), st.floats(1.005, 1.2245))
def test_runtime_indices_match_the_oracle_anywhere_in_the_rectangle(lo, hi):
    oracle = bf.joint_box_extremes(lo, hi)
    runtime = indices.global_indices(lo, hi)
    assert runtime.mu_min == pytest.approx(oracle.low.value, rel=1e-8)
    assert runtime.mu_max == pytest.approx(oracle.high.value, rel=1e-8)


def test_global_indices_take_sequences_of_joint_limits_and_give_one_result_each_in_order():
    lows, highs = np.array([0.2, 0.4472, 0.95, 0.4]), [1.1, 1.1785, 1.2, 1.3]
    swept = indices.global_indices(lows, highs)
    assert isinstance(swept, indices.Sweep) and list(swept) == [indices.global_indices(a, b) for a, b in zip(lows, highs)]
    assert list(indices.global_indices(0.4472, [1.1, 1.2])) == [indices.global_indices(0.4472, b) for b in (1.1, 1.2)]
    records = swept.to_records()
    assert [r["mu_min"] for r in records] == [g.mu_min for g in swept] and records[3]["mu_max"] is None and records[3]["where_max_x"] is None
    assert records[1]["where_max_z"] == swept[1].where_max[2] and all(r.keys() == records[0].keys() for r in records)
    assert json.loads(swept.to_json()) == records
    with pytest.raises(InputError, match="rho_min and rho_max must give the same number of values, or one: got 4 for rho_min, 2 for rho_max"):
        indices.global_indices(lows, [1.1, 1.2])
    with pytest.raises(InputError, match="rho_max must be at most 2 x L"):
        indices.global_indices([0.5, 0.5], [1.1, 2.5])


@pytest.mark.parametrize("lo, hi", [(0.4, SQRT_3_2), (0.4, 1.3), (0.9, 1.9)])
def test_joint_limits_beyond_the_flat_singularity_are_reported_singular(lo, hi):
    result = indices.global_indices(lo, hi)
    assert result.singular and result.mu_max is None
    assert bf.joint_box_extremes(lo, hi).singular


def test_just_below_the_flat_singularity_is_regular():
    assert not indices.global_indices(0.4, SQRT_3_2 - 1e-6).singular
    assert not bf.joint_box_extremes(0.4, SQRT_3_2 - 1e-6).singular


def test_indices_scale_with_the_link_length():
    unit = indices.global_indices(0.4472, 1.1785)
    scaled = indices.global_indices(0.4472 * 300, 1.1785 * 300, L=300)
    assert scaled.mu_min == pytest.approx(unit.mu_min, rel=1e-12) and scaled.mu_max == pytest.approx(unit.mu_max, rel=1e-12)
    assert scaled.where_min == pytest.approx(tuple(300 * v for v in unit.where_min))


def test_critical_points_named_as_in_the_paper():
    j_space_3 = indices.global_indices(0.4472, 1.1785)
    assert (j_space_3.critical_min, j_space_3.critical_max) == ("Q-", "R-")
    assert indices.global_indices(0.95, 1.2).critical_min == "Q+"
    assert indices.global_indices(0.15, 1.2).critical_min == "R-"
    assert indices.global_indices(0.05, 1.2).critical_min == "S-"


@pytest.mark.parametrize(
    "lo, hi, words",
    [
        (0, 1.1, "rho_min must be at least 1e-06 x L"),
        (5e-7, 1.1, "rho_min must be at least 1e-06 x L"),
        (0.5, 0.4, "smaller than rho_max"),
        (0.5, 2.5, "at most 2 x L = 2"),
        (1.1, 1.2, "contains the isotropic point"),
        (float("nan"), 1.1, "finite"),
    ],
)
def test_meaningless_limits_are_refused(lo, hi, words):
    with pytest.raises(InputError, match=words):
        indices.global_indices(lo, hi)


def test_indices_command_json(capsys):
    """J-Space_3 as printed: mu_min at Q-, the Q-axis vertex; mu_max at R-, the edge point with two joints at 0.4472,
    both against the 50-digit model of eq. (1) (mu_max 2.0000507: the printed 0.4472 is below 1/sqrt(5))."""
    assert main(["indices", "--rho-min", "0.4472", "--rho-max", "1.1785", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    with mpmath.workdps(50):
        at_q = mp_model.singular_values((mpmath.mpf("0.4472"),) * 3)
        at_r = mp_model.singular_values(mp_model.r_point(mpmath.mpf("0.4472")))
    assert (data["critical_min"], data["critical_max"]) == ("Q-", "R-")
    assert data["mu_min"] == pytest.approx(float(1 / at_q[0]), rel=1e-13) and data["mu_max"] == pytest.approx(float(1 / at_r[-1]), rel=1e-13)
    assert main(["indices", "--rho-min", "0.4", "--rho-max", "1.3", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["singular"] is True and data["mu_max"] is None


@pytest.mark.parametrize("argv", [["indices", "--rho-min", "inf", "--rho-max", "1.1"], ["indices", "--rho-min", "0.5"], ["constants", "--digits", "x"]])
def test_indices_and_constants_errors_exit_2(capsys, argv):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1

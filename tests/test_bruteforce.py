"""The brute-force oracle (tests/bruteforce.py) against facts that need no formula of the paper.

References here are computed independently of the oracle's search: numpy.linalg.svd/det/cond of the
generated J^-1 at single poses, eq. (3) by hand at points where its extremes are elementary, and a
seeded dense sample of the set.
"""

import itertools

import numpy as np
import pytest
from orthoglide_sym.generated import jacobian as gj
from orthoglide_sym.generated import kinematics as gk

from . import bruteforce as bf

FLAT = np.sqrt(1.5)  # rho on the Q-axis at the flat singularity P2 (Table 1, L = 1)
BOXES = [(0.4082, 1.1785), (0.1, 1.2), (0.8, 1.1)]
CUBES = [(-0.4082, 0.2357), (-0.2, 0.1)]


def _reference(p, rho, index):
    """(smallest, largest) value of `index` at one pose, straight from numpy."""
    m = gj.inverse_jacobian(*p, *rho)
    s = np.linalg.svd(m, compute_uv=False)
    if index == "transmission":
        return 1 / s.max(), 1 / s.min()
    if index == "manipulability":
        return (abs(np.linalg.det(m)),) * 2
    return (np.linalg.cond(m),) * 2


def _extremes(kind, bounds, **kw):
    return (bf.joint_box_extremes if kind == "joint" else bf.cube_extremes)(*bounds, **kw)


# ---------------------------------------------------------------------------------------------
# Single points


@pytest.mark.parametrize("L", [1.0, 2.5])
@pytest.mark.parametrize("index", bf.INDICES)
def test_degenerate_box_at_the_isotropic_point_has_unit_index(index, L):
    for result in (bf.joint_box_extremes(L, L, L=L, index=index), bf.cube_extremes(0.0, 0.0, L=L, index=index)):
        assert not result.singular
        for e in (result.low, result.high):
            assert e.value == pytest.approx(1.0, abs=1e-12)
            assert e.stratum == "vertex"
            np.testing.assert_allclose(e.rho, [L] * 3, atol=1e-12 * L)
            np.testing.assert_allclose(e.p, [0, 0, 0], atol=1e-12 * L)


@pytest.mark.parametrize("index", bf.INDICES)
@pytest.mark.parametrize("rho", [(0.5, 0.5, 0.5), (1.2, 1.2, 1.2), (0.3, 0.9, 1.15)])
def test_degenerate_box_equals_svd_at_its_dk_point(rho, index):
    p = np.array(gk.direct_kinematics(*rho, 1.0, -1))
    result = bf.joint_box_extremes(rho, rho, index=index)
    low, high = _reference(p, rho, index)
    assert result.low.value == pytest.approx(low, rel=1e-12)
    assert result.high.value == pytest.approx(high, rel=1e-12)
    np.testing.assert_allclose(result.low.p, p, atol=1e-12)


@pytest.mark.parametrize("index", bf.INDICES)
def test_degenerate_cube_equals_svd_at_its_ik_point(index):
    p = np.array([0.1, -0.2, 0.15])
    rho = np.array(gk.inverse_kinematics(*p, 1.0, 1, 1, 1))
    result = bf.cube_extremes(p, p, index=index)
    low, high = _reference(p, rho, index)
    assert result.low.value == pytest.approx(low, rel=1e-12)
    assert result.high.value == pytest.approx(high, rel=1e-12)
    np.testing.assert_allclose(result.high.rho, rho, atol=1e-12)


# ---------------------------------------------------------------------------------------------
# Extremes over sets


@pytest.mark.parametrize("kind, bounds", [("joint", b) for b in BOXES] + [("cube", c) for c in CUBES])
@pytest.mark.parametrize("index", bf.INDICES)
def test_extremes_are_attained_where_reported_and_beat_a_dense_sample(kind, bounds, index):
    result = _extremes(kind, bounds, index=index)
    for e, side in ((result.low, 0), (result.high, 1)):
        assert _reference(e.p, e.rho, index)[side] == pytest.approx(e.value, rel=1e-12)
        assert np.all(np.asarray(bounds[0]) - 1e-12 <= (e.rho if kind == "joint" else e.p))
        assert np.all((e.rho if kind == "joint" else e.p) <= np.asarray(bounds[1]) + 1e-12)
    q = np.random.default_rng(20240).uniform(*bounds, size=(20000, 3))
    if kind == "joint":
        p, rho = np.stack(gk.direct_kinematics(*q.T, 1.0, -1), -1), q
    else:
        p, rho = q, np.stack(gk.inverse_kinematics(*q.T, 1.0, 1, 1, 1), -1)
    low, high = bf.index_bounds(np.linalg.svd(gj.inverse_jacobian(*p.T, *rho.T), compute_uv=False), index)
    assert result.low.value <= low.min() + 1e-12
    assert result.high.value >= high.max() - 1e-12


@pytest.mark.parametrize("kind, bounds", [("joint", b) for b in BOXES] + [("cube", c) for c in CUBES])
@pytest.mark.parametrize("index", bf.INDICES)
def test_refinement_never_returns_a_worse_value_than_the_raw_samples(kind, bounds, index):
    result = _extremes(kind, bounds, index=index)
    for low, high in result.by_stratum.values():
        assert low.value <= low.sampled
        assert high.value >= high.sampled
    assert result.low.value == min(low.value for low, _ in result.by_stratum.values())
    assert result.high.value == max(high.value for _, high in result.by_stratum.values())


@pytest.mark.parametrize("kind, bounds", [("joint", b) for b in BOXES] + [("cube", c) for c in CUBES])
@pytest.mark.parametrize("index", ["transmission", "manipulability"])
def test_extremes_do_not_depend_on_the_resolution(kind, bounds, index):
    """The refinement, not the grid, sets the accuracy: a 3x denser grid agrees to 1e-9."""
    coarse, fine = _extremes(kind, bounds, index=index), _extremes(kind, bounds, index=index, resolution=36)
    assert coarse.low.value == pytest.approx(fine.low.value, rel=1e-9)
    assert coarse.high.value == pytest.approx(fine.high.value, rel=1e-9)


@pytest.mark.parametrize("index", bf.INDICES)
def test_extremes_are_monotone_under_box_inclusion(index):
    for kind, chain in (("joint", [(0.9, 1.1), (0.7, 1.15), (0.5, 1.2), (0.2, 1.2)]),
                        ("cube", [(-0.05, 0.05), (-0.2, 0.1), (-0.3, 0.2), (-0.4, 0.3)])):
        results = [_extremes(kind, b, index=index) for b in chain]
        for inner, outer in zip(results, results[1:]):  # to the oracle's accuracy, 1e-9
            assert outer.low.value <= inner.low.value + 1e-9
            assert outer.high.value >= inner.high.value - 1e-9
        assert results[-1].high.value > results[0].high.value  # and the chain is not flat


@pytest.mark.parametrize("L", [0.25, 4.0])
def test_extremes_scale_with_L(L):
    """Indices are dimensionless; positions scale with L."""
    for kind, bounds in (("joint", (0.4082, 1.1785)), ("cube", (-0.4082, 0.2357))):
        for index in bf.INDICES:
            unit = _extremes(kind, bounds, index=index)
            scaled = _extremes(kind, tuple(L * b for b in bounds), L=L, index=index)
            for a, b in ((unit.low, scaled.low), (unit.high, scaled.high)):
                assert b.value == pytest.approx(a.value, rel=1e-9)
                np.testing.assert_allclose(b.rho, L * a.rho, atol=1e-7 * L)
                np.testing.assert_allclose(b.p, L * a.p, atol=1e-7 * L)


@pytest.mark.parametrize("index", bf.INDICES)
def test_extremes_are_symmetric_under_a_permutation_of_the_axes(index):
    lo, hi = np.array([0.4, 0.6, 0.8]), np.array([1.0, 1.1, 1.2])
    plo, phi = np.array([-0.3, -0.2, -0.1]), np.array([0.1, 0.2, 0.25])
    joint = bf.joint_box_extremes(lo, hi, index=index)
    cube = bf.cube_extremes(plo, phi, index=index)
    for perm in map(list, itertools.permutations(range(3))):
        for base, permuted in ((joint, bf.joint_box_extremes(lo[perm], hi[perm], index=index)),
                               (cube, bf.cube_extremes(plo[perm], phi[perm], index=index))):
            assert permuted.low.value == pytest.approx(base.low.value, rel=1e-10)
            assert permuted.high.value == pytest.approx(base.high.value, rel=1e-10)
            assert permuted.low.stratum == base.low.stratum and permuted.high.stratum == base.high.stratum


def test_stratum_names_where_the_point_lies():
    """The condition number's minimum, 1, is at the isotropic point rho0 = (1, 1, 1): inside the box
    [0.8, 1.1]^3, on the facet of the cut rho_x + rho_y + rho_z <= 3. The lowest transmission factor of
    the box is at a vertex (a corner point of the sampled set)."""
    condition = bf.joint_box_extremes(0.8, 1.1, index="condition")
    assert condition.low.stratum == "interior" and condition.low.value == pytest.approx(1.0, abs=1e-9)
    transmission = bf.joint_box_extremes(0.8, 1.1)
    assert transmission.low.stratum == "vertex"
    assert np.all(np.isin(transmission.low.rho, [0.8, 1.1]))
    cut = bf.joint_box_extremes(0.8, 1.1, rho_sum_max=3.0, index="condition")  # rho0 on the cut facet
    assert cut.low.stratum == "face" and cut.low.value == pytest.approx(1.0, abs=1e-9)


# ---------------------------------------------------------------------------------------------
# Singularities


@pytest.mark.parametrize("rho_max", [FLAT, 1.23, 1.3])
def test_box_reaching_the_flat_singularity_is_singular(rho_max):
    for index, side, value in (("transmission", "high", np.inf), ("manipulability", "low", 0.0),
                               ("condition", "high", np.inf)):
        result = bf.joint_box_extremes(0.5, rho_max, index=index)
        assert result.singular and result.parallel_margin <= bf.SINGULAR_TOLERANCE
        assert getattr(result, side).value == value


@pytest.mark.parametrize("rho_min", [0.1, 0.5])
def test_box_below_the_flat_singularity_is_regular(rho_min):
    result = bf.joint_box_extremes(rho_min, 1.2)
    assert not result.singular and result.parallel_margin > 0.1 and result.serial_margin > 0
    assert np.isfinite(result.high.value)
    rho = FLAT * (1 - 1e-4)  # regular, but close: a large factor at the vertex (rho, rho, rho)
    near = bf.joint_box_extremes(rho_min, rho)
    vertex = _reference(gk.direct_kinematics(rho, rho, rho, 1.0, -1), (rho,) * 3, "transmission")[1]
    assert not near.singular and near.high.value >= vertex > 30


def test_cube_crossing_the_flat_singularity_is_singular():
    """On the Q-axis det J^-1 vanishes at p = L/sqrt(6) (Table 1, P2)."""
    p2 = np.sqrt(1 / 6)
    crossing = bf.cube_extremes(0.0, p2 + 1e-3)
    assert crossing.singular and crossing.high.value == np.inf
    assert bf.cube_extremes(0.0, p2 - 1e-3).singular is False


def test_cube_leaving_the_cylinders_is_serially_singular():
    result = bf.cube_extremes(-0.2, 0.75, index="transmission")  # p = (0, 0.75, 0.75) is outside C_L
    assert result.singular and result.serial_margin < 0 and result.low.value == 0.0


# ---------------------------------------------------------------------------------------------
# The software constraint rho_x + rho_y + rho_z <= rho_sum_max


@pytest.mark.parametrize("index", bf.INDICES)
def test_sum_constraint_inactive_beyond_three_rho_max(index):
    free = bf.joint_box_extremes(0.4, 1.2, index=index)
    cut = bf.joint_box_extremes(0.4, 1.2, rho_sum_max=3.6, index=index)
    assert cut.low.value == pytest.approx(free.low.value, rel=1e-12)
    assert cut.high.value == pytest.approx(free.high.value, rel=1e-12)


@pytest.mark.parametrize("index", bf.INDICES)
def test_sum_constraint_at_three_rho_min_leaves_one_point(index):
    cut = bf.joint_box_extremes(0.4, 1.2, rho_sum_max=1.2, index=index)
    point = bf.joint_box_extremes(0.4, 0.4, index=index)
    assert cut.low.value == pytest.approx(point.low.value, rel=1e-9)
    assert cut.high.value == pytest.approx(point.high.value, rel=1e-9)


@pytest.mark.parametrize("index", bf.INDICES)
def test_sum_constraint_narrows_the_extremes(index):
    free = bf.joint_box_extremes(0.4, FLAT, index=index)
    cut = bf.joint_box_extremes(0.4, FLAT, rho_sum_max=3.3, index=index)
    assert free.singular and not cut.singular  # (FLAT, FLAT, FLAT) is cut away
    assert cut.low.value >= free.low.value - 1e-12 and cut.high.value <= free.high.value
    for e in (cut.low, cut.high):
        assert e.rho.sum() <= 3.3 + 1e-12


# ---------------------------------------------------------------------------------------------
# Containment of a Cartesian cube in W_rho


def test_tiny_cube_around_the_isotropic_point_is_inside():
    check = bf.cube_inside_joint_box(-0.01, 0.01, 0.9, 1.1)
    assert check.inside and check.violation < -0.08


@pytest.mark.parametrize("L", [1.0, 3.0])
def test_cube_sticking_out_reports_its_worst_violation(L):
    """Cube [-h, h]^3, eq. (3): rho_x is largest at (h, 0, 0), h + L, and smallest at (-h, h, h)."""
    h = 0.1 * L
    largest, smallest = h + L, -h + np.sqrt(L**2 - 2 * h**2)
    high = bf.cube_inside_joint_box(-h, h, 0.9 * L, 1.05 * L, L)
    assert not high.inside and high.violation == pytest.approx(largest - 1.05 * L, rel=1e-9)
    low = bf.cube_inside_joint_box(-h, h, 0.9 * L, 1.2 * L, L)
    assert not low.inside and low.violation == pytest.approx(0.9 * L - smallest, rel=1e-9)
    np.testing.assert_allclose(np.abs(low.p), h, rtol=1e-9)


def test_cube_on_the_other_assembly_mode_is_not_in_w_rho():
    """Around p = (0.55, 0.55, 0.55), beyond the flat singularity, the IK joint values stay in
    [1.1, 1.25]^3, but the pose is on the assembly mode m = +1: not in the m = -1 image."""
    lo, hi = 0.54, 0.56
    corners = np.array(list(itertools.product((lo, hi), repeat=3)))
    rho = np.stack(gk.inverse_kinematics(*corners.T, 1.0, 1, 1, 1), -1)
    assert np.all((1.1 < rho) & (rho < 1.25))
    check = bf.cube_inside_joint_box(lo, hi, 1.1, 1.25)
    assert not check.inside and check.violation > 0


# ---------------------------------------------------------------------------------------------
# Largest cube in W_rho


@pytest.mark.parametrize("box", [(0.4472, 1.1785), (0.8, 1.1)])
def test_largest_cube_fits_and_cannot_grow(box):
    cubes = bf.largest_cube_in_joint_box(*box)
    for cube in (cubes.diagonal, cubes.free):
        assert cube.side > 0.1
        assert bf.cube_inside_joint_box(cube.corner, cube.corner + cube.side, *box).inside
        grown = cube.side * (1 + 1e-7)
        assert not bf.cube_inside_joint_box(cube.corner, cube.corner + grown, *box).inside
    np.testing.assert_array_equal(cubes.diagonal.corner, cubes.diagonal.corner[0])
    assert cubes.free.side >= cubes.diagonal.side


def test_largest_cube_is_monotone_and_scales_with_L():
    small, large = bf.largest_cube_in_joint_box(0.8, 1.1), bf.largest_cube_in_joint_box(0.6, 1.15)
    assert large.diagonal.side > small.diagonal.side
    scaled = bf.largest_cube_in_joint_box(2.0 * 0.8, 2.0 * 1.1, L=2.0)
    assert scaled.diagonal.side == pytest.approx(2.0 * small.diagonal.side, rel=1e-9)
    np.testing.assert_allclose(scaled.diagonal.corner, 2.0 * small.diagonal.corner, atol=1e-9)


def test_largest_cube_in_a_point_box_is_a_point():
    cubes = bf.largest_cube_in_joint_box(1.0, 1.0)
    assert cubes.diagonal.side == pytest.approx(0.0, abs=1e-12) and cubes.free.side == pytest.approx(0.0, abs=1e-12)
    np.testing.assert_allclose(cubes.diagonal.corner, 0.0, atol=1e-12)

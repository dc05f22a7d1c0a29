"""The three design strategies (Table 3), Section 6, Table 4, the prototype, and Propositions 1-2 and the
Corollary as properties, checked by brute force (tests/bruteforce.py), not by the closed forms."""

import io
import json

import mpmath
import numpy as np
import pandas as pd  # the test extra has it; the package never imports it
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from orthoglide_sym.generated import strategies as gs

from orthoglide_sym import design as dz
from orthoglide_sym.cli import main
from orthoglide_sym.constants import value
from orthoglide_sym.errors import InputError
from orthoglide_sym.qaxis import limits_for, qaxis_limits

from . import bruteforce as bf
from . import mp_model
from .binding import strategy1_cube_range

mus = st.floats(0.2, 0.95)


def _exact_table4():
    """Table 4 (mu in [1/2, 2]) exactly: the unit limits (rho_min, rho_max, p_min, p_max) of each strategy, and the
    transmission factors at the points where the ranges' ends are attained, by the 50-digit model of eq. (1)
    (tests/mp_model.py).

    The Q-axis ends chi1 = -1/4, chi2 = 1/2 (eq. 16 for [1/2, 2]) give Q+: rho = 5 sqrt(2)/6, p = sqrt(2)/6 and Q-:
    rho = 1/sqrt(6), p = -1/sqrt(6) (eq. 7). Strategy 1: the cube [p(Q-), p(Q+)] and its joint range (39)
    [p_min + sqrt(1 - 2 p_min^2), 1 + p_max]. Strategy 2: the joint box [rho(Q-), rho(Q+)] and its largest cube
    (Proposition 2) [p_min, rho_max - 1], p_min the Q-axis point of rho_min (eq. 17: (r - sqrt(3 - 2r^2))/3).
    Strategy 3: rho_max by (36a), 5 sqrt(2)/6, rho_min by (36b), max(Q-: 1/sqrt(6), R-: 1/sqrt(5)) = 1/sqrt(5), and
    its cube as for strategy 2. Stage (ii) scales by L = c/(p_max - p_min).
    """
    with mpmath.workdps(50):
        s2, s5, s6 = (mpmath.sqrt(v) for v in (2, 5, 6))
        q_of = lambda r: (r - mpmath.sqrt(3 - 2 * r**2)) / 3  # eq. (17)
        units = {1: (-1 / s6 + mpmath.sqrt(1 - 2 / mpmath.mpf(6)), 1 + s2 / 6, -1 / s6, s2 / 6),
                 2: (1 / s6, 5 * s2 / 6, q_of(1 / s6), 5 * s2 / 6 - 1),
                 3: (1 / s5, 5 * s2 / 6, q_of(1 / s5), 5 * s2 / 6 - 1)}
        # strategy 2's W_rho (and strategy 1's, cut by its software limit): largest factor at R-, two joints at 1/sqrt(6)
        r_minus = 1 / mp_model.singular_values(mp_model.r_point(1 / s6))[-1]
        # strategy 3's cube: both ends at its vertex Q-, whose joints are all rho_min = 1/sqrt(5)
        q_minus = mp_model.singular_values((1 / s5,) * 3)
        return {k: tuple(map(float, u)) for k, u in units.items()}, float(r_minus), (float(1 / q_minus[0]), float(1 / q_minus[-1]))


# R_MINUS = 2.1583123951777... (printed 2.16 in Section 6, 2.158 in Table 4); Q_MINUS_3 = (0.5182333987417..., 1.8685170918213...)
# (printed 0.518, 1.869)
UNIT_TABLE4, R_MINUS, Q_MINUS_3 = _exact_table4()
MU_STAR = float(value("mu_star"))  # where the Q- and R- bounds of (36b) meet, 0.5387...
SEARCH_ACCURACY = 1e-9  # the extremes' agreement with the brute force (tests/test_indices.py, README): all a design may exceed a bound by
EXACT = 1e-13  # the design's closed forms and searches at a vertex or a smooth extreme: a few roundings (measured below 1e-15)


def _scaled(strategy, cube):
    """Table 4's row of a strategy for a cube edge `cube`: L, rho_min, rho_max, delta_rho, p_min, p_max, c/delta_rho."""
    rho_min, rho_max, p_min, p_max = UNIT_TABLE4[strategy]
    L = cube / (p_max - p_min)
    return {"L": L, "rho_min": rho_min * L, "rho_max": rho_max * L, "delta_rho": (rho_max - rho_min) * L, "p_min": p_min * L,
            "p_max": p_max * L, "c_over_delta_rho": cube / ((rho_max - rho_min) * L)}


def _unit(s):
    """The design scaled back to L = 1."""
    return {k: getattr(s, k) / s.L for k in ("rho_min", "rho_max", "p_min", "p_max")}


@pytest.fixture(scope="module")
def table4():
    return dz.design(1.0, mu=0.5)


def test_table4_numbers_come_out_of_the_design(table4):
    """Every length of Table 4 and every transmission range, to the precision of the computation (the paper prints
    three or four digits: claim table4)."""
    for s in table4.strategies:
        assert {k: getattr(s, k) for k in _scaled(s.strategy, 1.0)} == pytest.approx(_scaled(s.strategy, 1.0), rel=EXACT), s.strategy
    s1, s2, s3 = table4.strategies
    assert s1.joint_space_singular and s1.mu_joint_space is None
    assert s1.mu_cube == pytest.approx((0.5, 2.0), rel=EXACT)  # Proposition 1: the bounds, at the vertices
    assert s1.mu_joint_space_constrained == pytest.approx((0.5, R_MINUS), rel=EXACT)
    assert s2.mu_cube == pytest.approx((0.5, 2.0), rel=EXACT) and s2.mu_joint_space == pytest.approx((0.5, R_MINUS), rel=EXACT)
    assert s3.mu_cube == pytest.approx(Q_MINUS_3, rel=EXACT) and s3.mu_joint_space == pytest.approx((Q_MINUS_3[0], 2.0), rel=EXACT)


def test_reported_ranges_equal_brute_force_over_the_actual_workspaces(table4):
    for s in table4.strategies:
        u = _unit(s)
        cube = bf.cube_extremes(u["p_min"], u["p_max"])
        assert s.mu_cube == pytest.approx((cube.low.value, cube.high.value), rel=1e-8)
        joint = bf.joint_box_extremes(u["rho_min"], u["rho_max"])
        assert s.joint_space_singular == joint.singular
        if s.mu_joint_space is not None:
            assert s.mu_joint_space == pytest.approx((joint.low.value, joint.high.value), rel=1e-8)
        if s.rho_sum_max is not None:
            cut = bf.joint_box_extremes(u["rho_min"], u["rho_max"], rho_sum_max=s.rho_sum_max / s.L)
            assert not cut.singular
            assert s.mu_joint_space_constrained == pytest.approx((cut.low.value, cut.high.value), rel=1e-8)


def test_the_prototype(capsys):
    assert main(["design", "--cube", "200", "--mu", "0.5", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["cube"] == 200 and (data["mu_min"], data["mu_max"]) == (0.5, 2.0)
    keys = {"strategy", "L", "rho_min", "rho_max", "delta_rho", "p_min", "p_max", "c_over_delta_rho", "mu_cube", "mu_joint_space",
            "joint_space_singular", "rho_sum_max", "mu_joint_space_constrained"}
    assert all(set(s) == keys for s in data["strategies"])
    for s in data["strategies"]:  # Section 6 prints L = 310.6, 340.9, 352.8 and, for strategy 1, 126.8, 383.8, 1098.1, [0.50, 2.16]
        assert {k: s[k] for k in _scaled(s["strategy"], 200.0)} == pytest.approx(_scaled(s["strategy"], 200.0), rel=EXACT), s["strategy"]
    s1 = data["strategies"][0]
    assert s1["rho_sum_max"] == pytest.approx(3 * 5 * np.sqrt(2) / 6 * s1["L"], rel=EXACT)  # 3 rho(Q+), rho(Q+) = 5 sqrt(2)/6 L
    assert s1["mu_joint_space_constrained"] == pytest.approx([0.5, R_MINUS], rel=EXACT)


@settings(max_examples=12)
@given(mus)
def test_proposition1_bounds_at_the_q_vertices_hold_throughout_the_cube(mu):
    s1 = dz.design(1.0, mu=mu, strategy=1).strategies[0]
    u = _unit(s1)
    cube = bf.cube_extremes(u["p_min"], u["p_max"])
    assert cube.low.value >= mu * (1 - 1e-9) and cube.high.value <= (1 / mu) * (1 + 1e-9)
    # ... and the bounds are reached where the Q-axis puts them: 1/mu at Q+ always, mu at Q- only for mu >= 1/2
    assert (cube.low.value, cube.high.value) == pytest.approx(strategy1_cube_range(mu), rel=1e-9)


@settings(max_examples=12)
@given(mus, st.floats(0.0, 1.0), st.floats(0.0, 1.0))
def test_proposition1_holds_for_every_cube_between_the_q_vertices(mu, a, b):
    """A cube whose Q-axis vertices meet [mu, 1/mu] (any cube inside the strategy-1 cube around 0) meets them everywhere."""
    u = _unit(dz.design(1.0, mu=mu, strategy=1).strategies[0])
    p_min, p_max = u["p_min"] * (0.05 + 0.95 * a), u["p_max"] * (0.05 + 0.95 * b)
    cube = bf.cube_extremes(p_min, p_max)
    vertices = [bf.cube_extremes(v, v) for v in (p_min, p_max)]
    assert cube.low.value == pytest.approx(min(v.low.value for v in vertices), rel=1e-8)
    assert cube.high.value == pytest.approx(max(v.high.value for v in vertices), rel=1e-8)


@settings(max_examples=10)
@given(mus)
def test_proposition1_converse_a_larger_cube_breaks_the_bounds(mu):
    """Each end of the cube is tight: beyond Q+ the largest factor exceeds 1/mu; beyond Q- the smallest falls below mu
    (mu >= 1/2), or the largest exceeds 1/mu (below 1/2, where chi2 = 1 - mu is fixed by the upper bound)."""
    u = _unit(dz.design(1.0, mu=mu, strategy=1).strategies[0])
    assert bf.cube_extremes(u["p_min"], u["p_max"] + 1e-3).high.value > 1 / mu
    below = bf.cube_extremes(u["p_min"] - 1e-3, u["p_max"])
    assert below.low.value < mu if mu >= 0.5 else below.high.value > 1 / mu


@settings(max_examples=10)
@given(mus)
def test_proposition2_the_cube_fits_w_rho_and_is_the_largest(mu):
    s2 = dz.design(1.0, mu=mu, strategy=2).strategies[0]
    u = _unit(s2)
    assert bf.cube_inside_joint_box(u["p_min"], u["p_max"], u["rho_min"], u["rho_max"]).inside
    eps = 1e-6
    assert not bf.cube_inside_joint_box(u["p_min"] - eps, u["p_max"], u["rho_min"], u["rho_max"]).inside
    assert not bf.cube_inside_joint_box(u["p_min"], u["p_max"] + eps, u["rho_min"], u["rho_max"]).inside
    largest = bf.largest_cube_in_joint_box(u["rho_min"], u["rho_max"])
    assert largest.free.side == pytest.approx(u["p_max"] - u["p_min"], abs=1e-8)


@pytest.mark.parametrize("box", [(0.4472, 1.1785), (0.3, 1.05), (0.95, 1.2), (0.99, 1.1), (0.9, 1.22)])
def test_the_generated_largest_cube_fits_its_joint_box_and_cannot_grow(box):
    """Proposition 2 as generated (strategies 2 and 3, step ii) on joint boxes where each branch of its p_min binds: the
    vertex one (eq. 17, the Q coordinate of rho_min) on the first two, the edge one (rho_min - sqrt(1 - 2 p_max^2): the
    edge point (p_min, p_max, p_max) reaches rho_min first) for rho_min near 1 and a large rho_max, which no design above
    reaches."""
    p_min, p_max = gs.largest_cube(*box)
    assert bf.cube_inside_joint_box(p_min, p_max, *box).inside
    assert not bf.cube_inside_joint_box(p_min - 1e-6, p_max, *box).inside
    assert not bf.cube_inside_joint_box(p_min, p_max + 1e-6, *box).inside
    assert p_max - p_min == pytest.approx(bf.largest_cube_in_joint_box(*box).free.side, abs=1e-7)


@settings(max_examples=10)
@given(mus)
def test_corollary_strategy3_meets_the_bounds_in_w_rho_and_in_its_cube(mu):
    s3 = dz.design(1.0, mu=mu, strategy=3).strategies[0]
    u = _unit(s3)
    joint = bf.joint_box_extremes(u["rho_min"], u["rho_max"])
    cube = bf.cube_extremes(u["p_min"], u["p_max"])
    for e in (joint, cube):
        assert e.low.value >= mu * (1 - 1e-9) and e.high.value <= (1 / mu) * (1 + 1e-9)
    # W_rho is tight where (36) says: 1/mu at Q+ (36a); rho_min by the Q- bound of (36b) above mu*, reaching mu at Q-,
    # by the R- bound below it, reaching 1/mu at R- (the smallest factor, at Q-, then stays above mu)
    assert joint.high.value == pytest.approx(1 / mu, rel=1e-9)
    if mu >= MU_STAR:
        assert joint.low.value == pytest.approx(mu, rel=1e-9)
    elif mu < MU_STAR * (1 - 1e-6):  # the margin grows like MU_STAR - mu
        assert joint.low.value > mu * (1 + 1e-9)


def test_the_software_limit_of_section6_stops_working_below_mu_0_2929():
    """Finding: rho_x + rho_y + rho_z <= 3 rho(Q+) clears strategy 1's W_rho for mu = 0.5 but not for small mu."""
    for mu, works in ((0.25, False), (0.29, False), (0.296, True), (0.5, True)):
        s = dz.design(1.0, mu=mu, strategy=1).strategies[0]
        u = _unit(s)
        cut = bf.joint_box_extremes(u["rho_min"], u["rho_max"], rho_sum_max=3 * qaxis_limits(transmission=mu).rho_max)
        assert cut.singular is not works and (s.rho_sum_max is not None) is works, mu


def test_strategy1_is_singular_exactly_below_the_threshold():
    for mu, singular in ((0.52, True), (0.5259, True), (0.5260, False), (0.6, False)):
        s = dz.design(1.0, mu=mu, strategy=1).strategies[0]
        assert s.joint_space_singular is singular, mu


def test_strategy2_leaves_the_specification_outside_the_cube_exactly_below_mu_star():
    for mu, outside in ((0.53, True), (0.5386, True), (0.5388, False), (0.7, False)):
        s = dz.design(1.0, mu=mu, strategy=2).strategies[0]
        assert (s.mu_joint_space[1] > 1 / mu * (1 + 1e-9)) is outside, mu


def test_non_symmetric_bounds_strategy3_checked_by_brute_force():
    s3 = dz.design(1.0, mu_min=0.4, mu_max=1.8, strategy=3).strategies[0]
    u = _unit(s3)
    joint = bf.joint_box_extremes(u["rho_min"], u["rho_max"])
    # the upper bound binds (rho_min raised by bisection until the largest factor, at R-, is 1.8 within the accuracy of
    # the search); the smallest factor, at Q-, stays well above 0.4
    assert 1.8 <= joint.high.value <= 1.8 * (1 + SEARCH_ACCURACY) and joint.low.value > 0.5
    assert bf.cube_inside_joint_box(u["p_min"], u["p_max"], u["rho_min"], u["rho_max"]).inside


@pytest.mark.parametrize("spec, index, check", [({"manipulability": 0.6}, "manipulability", lambda e: e.low.value >= 0.6 * (1 - 1e-9)),
                                                 ({"condition": 3.0}, "condition", lambda e: e.high.value <= 3.0 * (1 + 1e-9))])
def test_manipulability_and_condition_designs_checked_by_brute_force(spec, index, check):
    d = dz.design(1.0, **spec)
    for s in d.strategies:
        u = _unit(s)
        assert check(bf.cube_extremes(u["p_min"], u["p_max"], index=index)), s.strategy
    u = _unit(d.strategies[2])
    assert check(bf.joint_box_extremes(u["rho_min"], u["rho_max"], index=index))


def test_symmetric_bounds_by_bisection_reproduce_eq36():
    """The numeric strategy-3 search, fed symmetric bounds as a general pair, lands on the closed form (36).

    rho_max is the Q-axis one, (1 - chi1)/sqrt(1 + 2chi1^2) with chi1 = (1/mu_max - 1)/2 (eq. 16), 5 sqrt(2)/6 for
    mu_max = 2. rho_min is bisected to 2^-40 of its bracket (5e-13) onto the edge of the design's tolerance band: the
    largest factor, at R-, equals mu_max (1 + SEARCH_ACCURACY), so rho_min is the R- bound of (36b),
    m/sqrt(m^2 - 2m + 2), at m = 1/(mu_max (1 + SEARCH_ACCURACY)), 1/sqrt(5) - 5.4e-10 for mu_max = 2."""
    mu_max = 2.0 * (1 + 1e-12)
    spec = dz.Criterion("transmission", 0.5, mu_max)
    lo, hi = dz.joint_space_limits(spec, limits_for(spec))
    with mpmath.workdps(30):
        chi1 = (1 / mpmath.mpf(mu_max) - 1) / 2
        m = 1 / (mpmath.mpf(mu_max) * (1 + mpmath.mpf(SEARCH_ACCURACY)))
        expected = (m / mpmath.sqrt(m**2 - 2 * m + 2), (1 - chi1) / mpmath.sqrt(1 + 2 * chi1**2))
    assert lo == pytest.approx(float(expected[0]), abs=1e-12) and hi == pytest.approx(float(expected[1]), rel=1e-15)


@pytest.mark.parametrize(
    "argv, words",
    [
        (["design", "--cube", "200", "--mu", "1.5"], "error: --mu must lie in (0, 1), got 1.5"),
        (["design", "--cube", "-1", "--mu", "0.5"], "error: --cube must be positive"),
        (["design", "--cube", "nan", "--mu", "0.5"], "argument --cube: expected a finite number"),
        (["design", "--cube", "200"], "give exactly one criterion: --mu (or --transmission), --mu-min with --mu-max, --manipulability, or --condition"),
        (["design", "--cube", "200", "--mu", "0.5", "--condition", "3"], "exactly one criterion: --mu (or --transmission), --mu-min with --mu-max, "
                                                                          "--manipulability, or --condition (got --mu, --condition)"),
        (["design", "--cube", "200", "--mu-min", "0.5"], "--mu-min and --mu-max must be given together (got --mu-min)"),
        (["design", "--cube", "200", "--mu-min", "1.2", "--mu-max", "2"], "--mu-min must lie in (0, 1)"),
        (["design", "--cube", "200", "--mu-min", "0.5", "--mu-max", "0.9"], "--mu-max must lie in (1, inf)"),
        (["design", "--cube", "200", "--mu", "0.5", "--strategy", "4"], "argument --strategy: expected 1, 2 or 3"),
        (["design", "--cube", "200", "--mu", "1e-20"], "error: --mu too loose for double precision"),
        (["design", "--cube", "200", "--mu", str(1 - 2**-53), "--strategy", "3"], "error: --mu too tight for double precision"),
        (["design", "--cube", "1e150", "--mu", "0.5"], "take a smaller --cube"),
        (["design", "--cube", "100", "200", "--mu", "0.3", "0.4", "0.5"],
         "--cube and --mu must give the same number of values, or one: got 2 for --cube, 3 for --mu"),
        (["design", "--cube", "200", "--mu", "0.5", "--json", "--csv"], "argument --csv: not allowed with argument --json"),
    ],
)
def test_design_bad_input_one_line_exit_2_naming_the_flag(capsys, argv, words):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and words in err, err


def test_design_command_sweeps_with_several_values(capsys):
    """--json prints one design, or a list of them; --csv a table of the sweep's records."""
    assert main(["design", "--cube", "200", "--mu", "0.3", "0.4", "0.5", "--json"]) == 0
    listed = json.loads(capsys.readouterr().out)
    assert [d["mu_min"] for d in listed] == [0.3, 0.4, 0.5] and listed == [d.to_dict() for d in dz.sweep(200.0, mu=[0.3, 0.4, 0.5])]
    assert main(["design", "--cube", "200", "--mu", "0.5", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == dz.design(200.0, mu=0.5).to_dict()
    assert main(["design", "--cube", "100", "200", "--mu", "0.5", "--strategy", "2", "--csv"]) == 0
    table = pd.read_csv(io.StringIO(capsys.readouterr().out))
    assert list(table["cube"]) == [100.0, 200.0] and list(table["L"]) == [d.strategies[0].L for d in dz.sweep([100.0, 200.0], mu=0.5, strategy=2)]
    assert main(["design", "--cube", "200", "--mu", "0.4", "0.5"]) == 0
    assert capsys.readouterr().out.count("Designs for a 200 x 200 x 200 cube") == 2


@pytest.mark.parametrize("cube, spec", [("200", ["--mu", "0.5"]), ("200", ["--mu", "0.2"]), ("0.2", ["--condition", "3"]),
                                        ("1e-3", ["--mu-min", "0.3", "--mu-max", "3"]), ("0.05", ["--mu", "0.1"]), ("99999", ["--mu", "0.5"]),
                                        ("3e12", ["--manipulability", "0.3"]), ("5e-324", ["--mu", "0.5", "--strategy", "2"])])  # found: 10^-324 = 0
def test_the_design_table_fits_100_columns_with_one_precision_a_column(capsys, cube, spec):
    assert main(["design", "--cube", cube, *spec]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert max(map(len, lines)) <= 100
    head = next(i for i, line in enumerate(lines) if line.startswith("strategy"))
    rows = [line.split() for line in lines[head + 1 :][: lines[head + 1 :].index("") if "" in lines[head + 1 :] else None]]
    for column in range(1, 8):  # the lengths and C/drho: as many decimals in every row
        assert len({len(r[column].partition(".")[2]) for r in rows}) == 1, (column, rows)


def test_a_strategy_whose_w_rho_exceeds_the_bounds_says_so(capsys):
    """Strategy 2 at mu = 0.2: the cube meets [0.2, 5], its W_rho reaches 5.8; strategy 1's W_rho is singular."""
    assert main(["design", "--cube", "200", "--mu", "0.2"]) == 0
    notes = capsys.readouterr().out.split("\n\n")[-1].splitlines()
    assert notes == ["strategy 1: W_rho holds the parallel singularity, and no limit on rho_x+rho_y+rho_z removes it",
                     "strategy 2: W_rho exceeds the bounds, mu up to 5.815 against 5 (not its cube)"]
    assert main(["design", "--cube", "200", "--mu", "0.6"]) == 0  # above mu*: strategy 2's W_rho meets the bounds (the Corollary)
    assert "strategy 1: W_rho exceeds" in (out := capsys.readouterr().out) and "strategy 2: W_rho exceeds" not in out
    assert main(["design", "--cube", "200", "--condition", "3", "--strategy", "2"]) == 0
    assert "strategy 2: W_rho exceeds the bounds, condition number up to 3.015 against 3 (not its cube)" in capsys.readouterr().out


def test_design_excess_is_searched_over_the_actual_joint_space():
    d = dz.design(1.0, condition=3.0, strategy=2)
    s = d.strategies[0]
    joint = bf.joint_box_extremes(s.rho_min / s.L, s.rho_max / s.L, index="condition")
    (excess,) = d.joint_space_excess()
    assert (excess.strategy, excess.side, excess.bound) == (2, "high", 3.0) and excess.value == pytest.approx(joint.high.value, rel=1e-9)


@pytest.mark.parametrize(
    "given, each",
    [
        (dict(cube=200.0, mu=[0.3, 0.5, 0.7]), [dict(cube=200.0, mu=m) for m in (0.3, 0.5, 0.7)]),
        (dict(cube=[100.0, 300.0], mu=0.5), [dict(cube=c, mu=0.5) for c in (100.0, 300.0)]),
        (dict(cube=np.array([50.0, 80.0]), mu_min=[0.4, 0.45], mu_max=2.0),
         [dict(cube=50.0, mu_min=0.4, mu_max=2.0), dict(cube=80.0, mu_min=0.45, mu_max=2.0)]),
        (dict(cube=1.0, manipulability=(0.5, 0.6), strategy=2), [dict(cube=1.0, manipulability=w, strategy=2) for w in (0.5, 0.6)]),
        (dict(cube=1.0, condition=[2.5, 3.0], strategy=1), [dict(cube=1.0, condition=k, strategy=1) for k in (2.5, 3.0)]),
    ],
)
def test_a_sweep_gives_the_design_of_each_input_in_order(given, each):
    swept = dz.sweep(**given)
    assert isinstance(swept, tuple) and len(swept) == len(each)
    for d, call in zip(swept, each):
        assert d == dz.design(call.pop("cube"), **call)


def test_a_sweep_designs_like_one_design_at_a_time_across_the_switch_of_strategy_1():
    """Sweeping batches every search: strategy 1's software limit and W_rho's singularity change with mu (0.2929, 0.5259)."""
    mus = [0.25, 0.29, 0.296, 0.5, 0.52, 0.5259, 0.526, 0.6, 0.9]
    assert list(dz.sweep(200.0, mu=mus)) == [dz.design(200.0, mu=m) for m in mus]


def test_sweep_records_are_one_flat_row_a_strategy_and_its_json_the_same():
    swept = dz.sweep([100.0, 200.0], mu=0.5)
    records = swept.to_records()
    assert len(records) == 6 and [r["strategy"] for r in records] == [1, 2, 3] * 2 and [r["cube"] for r in records] == [100.0] * 3 + [200.0] * 3
    assert all(r.keys() == records[0].keys() for r in records)
    assert all(v is None or isinstance(v, (int, float, str, bool)) for r in records for v in r.values())
    first = records[0]
    s1 = swept[0].strategies[0]
    assert (first["mu_min"], first["mu_max"], first["L"]) == (0.5, 2.0, s1.L)
    assert (first["mu_cube_min"], first["mu_cube_max"]) == s1.mu_cube and first["mu_joint_space_min"] is None  # singular W_rho
    assert json.loads(swept.to_json()) == records


def test_a_dataframe_takes_the_records_and_the_json_as_they_are():
    pandas = pd
    swept = dz.sweep(200.0, mu=[0.4, 0.5, 0.6])
    frame = pandas.DataFrame(swept.to_records())
    assert frame.shape == (9, len(swept.to_records()[0])) and list(frame["strategy"]) == [1, 2, 3] * 3
    assert frame.loc[frame["strategy"] == 2, "L"].tolist() == [d.strategies[1].L for d in swept]
    read = pandas.read_json(io.StringIO(swept.to_json()))
    assert read["L"].tolist() == pytest.approx(frame["L"].tolist(), rel=1e-15)


@pytest.mark.parametrize(
    "given, words",
    [
        (dict(cube=[1.0, 2.0, 3.0], mu=[0.4, 0.5]), "cube and mu must give the same number of values, or one: got 3 for cube, 2 for mu"),
        (dict(cube=200.0, mu=[]), "mu must hold at least one value"),
        (dict(cube=200.0, mu=[[0.4, 0.5]]), "mu must be a number or a flat sequence of numbers"),
        (dict(cube=[200.0, -1.0], mu=0.5), "cube must be positive"),
        (dict(cube=200.0, mu=[0.5, 1.5]), "mu must lie in (0, 1), got 1.5"),
        (dict(cube=200.0, mu=[0.5], condition=[3.0]), "exactly one criterion"),
    ],
)
def test_a_bad_sweep_names_the_argument(given, words):
    with pytest.raises(InputError) as raised:
        dz.sweep(**given)
    assert words in str(raised.value)


def test_design_api_refuses_unknown_strategy():
    with pytest.raises(InputError, match="strategy"):
        dz.design(1.0, mu=0.5, strategy=0)


def test_transmission_bounds_beyond_the_resolved_range_are_refused():
    """At mu = 1e-7 strategy 1's cube overshot 1/mu by 2e-9 relative, silently; mu = 1e-6 is the smallest designed, and holds."""
    with pytest.raises(InputError, match=r"^mu: the upper transmission bound .* at most 1e\+06"):
        dz.design(200.0, mu=1e-7)
    with pytest.raises(InputError, match=r"^mu_min and mu_max: "):
        dz.design(200.0, mu_min=0.5, mu_max=1e8)
    low, high = dz.design(200.0, mu=dz.LARGEST_UPPER_BOUND**-1, strategy=1).strategies[0].mu_cube
    assert high <= dz.LARGEST_UPPER_BOUND * (1 + dz.SPEC_TOLERANCE) and low >= 1 / dz.LARGEST_UPPER_BOUND, (low, high)

"""Certificates of Propositions 1-2 and the Corollary: the recorded one re-verifies, tampered ones fail, the
tests behind the leaves are sound (Taylor models enclose, leaves hold where sampled, false statements fail)."""

import copy
import json
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st
from orthoglide_sym.generated import enclosures
from orthoglide_sym.generated import propositions as gen

from orthoglide_sym import certify, claims, workspace
from orthoglide_sym.certify import largest_cube, transmission
from orthoglide_sym.certify.balls import bounds, exact_ball, load_flint
from orthoglide_sym.certify.boxes import Box
from orthoglide_sym.certify.gradient import Gradient
from orthoglide_sym.certify.leaves import box_from_json, uncovered
from orthoglide_sym.certify.taylor import Taylor, variables
from orthoglide_sym.cli import main

ROOT = Path(__file__).resolve().parent.parent
RECORD = ROOT / "derivations" / "certificates.json"
STORED = json.loads(RECORD.read_text(encoding="utf-8"))
flint = load_flint()

# small sub-ranges that certify in about a second: across mu = 1/2 (Proposition 1), around mu* (Corollary)
SMALL = {"prop1": (Fraction(3, 8), Fraction(5, 8)), "corollary": (Fraction(1, 2), Fraction(5, 8)), "prop2": (Fraction(1, 2), Fraction(3, 4))}


@pytest.fixture(scope="module")
def small_record():
    """A complete record (the three propositions) over the small ranges."""
    data = {}
    for kind in ("prop1", "corollary"):
        search = certify.certify_transmission(kind, SMALL[kind])
        data[kind] = transmission.record(kind, SMALL[kind], transmission.MAX_DEPTH, search)
    search = certify.certify_largest_cube(SMALL["prop2"])
    data["prop2"] = largest_cube.record(SMALL["prop2"], largest_cube.MAX_DEPTH, search)
    return data


def _check(tmp_path, data):
    path = tmp_path / "record.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    return subprocess.run([sys.executable, "-m", "orthoglide_sym", "certify", "--check", str(path)], capture_output=True, text=True, cwd=ROOT)


# --------------------------------------------------------------------------- the recorded certificate


def test_recorded_certificate_rechecks_without_searching():
    """What CI runs: every leaf of derivations/certificates.json re-verified, and the leaves cover the domain."""
    run = subprocess.run([sys.executable, "-m", "orthoglide_sym", "certify", "--check", str(RECORD)], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stdout + run.stderr
    assert [line.split(":")[0] for line in run.stdout.splitlines()] == ["prop1", "corollary", "prop2"]


def test_recorded_domain_is_the_stated_one_with_nothing_undecided():
    for kind in ("prop1", "corollary", "prop2"):
        section = STORED[kind]
        assert section["mu_range"] == [str(v) for v in certify.DOMAIN]
        assert section["holds"] and not section["undecided"] and not section["refuted"]
        assert section["certified"] == len(section["leaves"]) == len(section["closed_by"]) == sum(section["by_test"].values())


def test_recorded_leaves_are_exact_rational_boxes_mu_first():
    for kind in ("prop1", "corollary", "prop2"):
        for leaf in STORED[kind]["leaves"][:50]:
            box = box_from_json(leaf, 4, kind)
            assert certify.DOMAIN[0] <= box.bounds[0][0] < box.bounds[0][1] <= certify.DOMAIN[1]
            assert all(isinstance(v, str) for pair in leaf for v in pair)


def test_the_claims_are_certified_on_the_domain_with_the_sampling_kept():
    record = {c["id"]: c for c in claims.claims()}
    lo, hi = certify.DOMAIN
    for kind in ("prop1", "corollary", "prop2"):
        c = record[kind]
        assert (c["method"], c["verdict"]) == ("certified", "confirmed")
        assert c["domain"].startswith(f"mu in [{lo}, {hi}]") and "Second line of evidence: " in c["evidence"]


def test_the_other_numeric_claims_are_proved_or_say_why_not():
    record = {c["id"]: c for c in claims.claims()}
    for name in ("eq7-inverse", "eq14", "eq18", "eq29", "eq34", "sec6-software-limit"):
        c = record[name]
        assert c["method"] in ("symbolic", "certified") or "Not certified" in c["evidence"], name


# --------------------------------------------------------------------------- tampering


def test_small_record_checks(small_record, tmp_path):
    run = _check(tmp_path, small_record)
    assert run.returncode == 0, run.stdout


@pytest.mark.parametrize("kind", ["prop1", "corollary", "prop2"])
def test_a_removed_leaf_is_missing(small_record, tmp_path, kind):
    data = copy.deepcopy(small_record)
    section = data[kind]
    section["leaves"].pop(3)
    section["closed_by"].pop(3)
    section["certified"] -= 1
    run = _check(tmp_path, data)
    assert run.returncode == 1 and f"{kind}: no leaf covers" in run.stdout, run.stdout


def test_a_copy_of_the_record_with_one_leaf_shrunk_fails(tmp_path):
    """The checked-in record, one leaf of the Corollary cut to half its mu interval: the rest is left uncovered."""
    data = copy.deepcopy(STORED)
    leaf = data["corollary"]["leaves"][200]
    lo, hi = (Fraction(v) for v in leaf[0])
    leaf[0] = [str(lo), str((lo + hi) / 2)]
    run = _check(tmp_path, data)
    assert run.returncode == 1 and run.stdout.splitlines()[0].startswith("prop1: 508 leaves re-verified"), run.stdout
    assert f"corollary: no leaf covers [{(lo + hi) / 2}, {hi}]" in run.stdout, run.stdout


@pytest.mark.parametrize("kind", ["prop1", "corollary", "prop2"])
def test_a_grown_leaf_fails_its_test(small_record, tmp_path, kind):
    """Widen one leaf to the whole t (or corner) range: its named test no longer holds there."""
    data = copy.deepcopy(small_record)
    section = data[kind]
    i = next(i for i, t in enumerate(section["closed_by"]) if "corner" in t or t.startswith(("above", "below")))
    whole = ["0", "1"] if kind != "prop2" else ["-1", "1"]
    section["leaves"][i] = [section["leaves"][i][0], whole, whole, whole]
    run = _check(tmp_path, data)
    assert run.returncode == 1 and f"{kind} leaf {i} " in run.stdout and "fails" in run.stdout, run.stdout


def test_a_vertex_test_on_a_box_without_the_vertex_fails(small_record, tmp_path):
    data = copy.deepcopy(small_record)
    section = data["prop1"]
    i = next(i for i, t in enumerate(section["closed_by"]) if t == "corner/corner" and section["leaves"][i][1][0] != "0")
    section["closed_by"][i] = "vertex1/corner"
    run = _check(tmp_path, data)
    assert run.returncode == 1 and "prop1 leaf" in run.stdout and "vertex1 fails" in run.stdout, run.stdout


def test_a_record_that_says_undecided_fails(small_record, tmp_path):
    data = copy.deepcopy(small_record)
    data["corollary"]["undecided"] = [data["corollary"]["leaves"][0]]
    data["corollary"]["holds"] = False
    run = _check(tmp_path, data)
    assert run.returncode == 1 and "undecided" in run.stdout


@pytest.mark.parametrize(
    "change",
    [
        lambda d: d.pop("prop2"),
        lambda d: d["prop1"]["leaves"][0].__setitem__(0, ["1/2", "1/3"]),
        lambda d: d["prop1"]["leaves"][0].__setitem__(0, ["x", "1/3"]),
        lambda d: d["corollary"]["closed_by"].__setitem__(0, "guess/corner"),
        lambda d: d["prop2"]["closed_by"].__setitem__(0, "trust"),
        lambda d: d["prop1"].__setitem__("leaves", 5),
        lambda d: d["prop1"].__setitem__("mu_range", list(reversed(d["prop1"]["mu_range"]))),
        lambda d: d["corollary"].__setitem__("mu_range", "1/2"),
    ],
)
def test_a_malformed_record_fails_in_one_line(small_record, tmp_path, change):
    data = copy.deepcopy(small_record)
    change(data)
    run = _check(tmp_path, data)
    assert run.returncode == 1 and run.stdout.startswith("certificate FAILS") and run.stdout.count("\n") == 1, run.stdout


@pytest.mark.parametrize("argv", [["--check", "missing.json"], ["--check", "README.md"], ["--check", "x.json", "--what", "prop1"]])
def test_check_usage_errors_exit_2(argv):
    run = subprocess.run([sys.executable, "-m", "orthoglide_sym", "certify", *argv], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 2 and run.stderr.startswith("orthoglide: error:") and run.stderr.count("\n") == 1


# --------------------------------------------------------------------------- searches and the command line


def test_sub_range_json_summary(capsys):
    assert main(["certify", "--what", "prop1", "--mu-min", "0.6", "--mu-max", "13/20", "--json", "--quiet"]) == 0
    data = json.loads(capsys.readouterr().out)["prop1"]
    assert data["mu_range"] == ["3/5", "13/20"] and data["certified"] > 0 and data["undecided"] == [] and data["refuted"] == []
    assert data["seconds"] > 0 and data["holds"] is True


@pytest.mark.parametrize(
    "argv",
    [
        ["--mu-min", "0.5"],
        ["--what", "prop2", "--mu-min", "0.7", "--mu-max", "0.6"],
        ["--what", "prop1", "--mu-max", "1"],
        ["--what", "prop1", "--mu-min", "nan"],
        ["--what", "corollary", "--mu-min", "1/0"],
        ["--what", "prop1", "--mu-min", "1e400"],
    ],
)
def test_bad_sub_ranges_exit_2(argv):
    run = subprocess.run([sys.executable, "-m", "orthoglide_sym", "certify", "--quiet", *argv], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 2 and run.stderr.count("\n") == 1 and "mu" in run.stderr and len(run.stderr) < 200


@pytest.mark.parametrize("mu_range", [(Fraction(99, 100), Fraction(999, 1000)), (Fraction(1, 100), Fraction(1, 50))])
def test_near_the_ends_of_the_domain(mu_range):
    search = certify.certify_transmission("prop1", mu_range)
    assert not search.undecided and not search.refuted and search.leaves


def test_corollary_cells_around_mu_star_have_certified_branches():
    star = certify.enclose_constants()["mu_star"]
    cells = transmission.cells("corollary", (Fraction(1, 2), Fraction(5, 8)))
    names = [transmission.branch("corollary", c) for c in cells]
    assert names == ["corollary_r", "sliver", "corollary_q", "corollary_q"]
    sliver = cells[1]
    assert sliver[0] < Fraction(star.lower) < Fraction(star.upper) < sliver[1] and sliver[1] - sliver[0] <= Fraction(2, 2**60)


def test_the_corollary_branch_of_every_recorded_leaf_is_certified_on_its_mu_interval():
    """Q- bound - R- bound has a certified sign on the leaf (then it is away from its root mu*) or the leaf takes the hull
    of both lower ends: nothing assumes a single sign change."""
    star = certify.enclose_constants()["mu_star"]
    lower, upper = Fraction(star.lower), Fraction(star.upper)
    names = []
    for leaf in STORED["corollary"]["leaves"]:
        mu = (Fraction(leaf[0][0]), Fraction(leaf[0][1]))
        names.append(transmission.branch("corollary", mu))
        assert names[-1] != "corollary_q" or mu[0] >= lower
        assert names[-1] != "corollary_r" or mu[1] <= upper
    assert set(names) == {"corollary_q", "corollary_r", "sliver"}
    assert transmission.branch("corollary", (lower - Fraction(1, 10**6), upper + Fraction(1, 10**6))) == "sliver"
    a, _ = transmission._cube_ends("sliver", exact_ball(Fraction(1, 2)), (Fraction(1, 2), Fraction(3, 5)))
    for m in (Fraction(1, 2), Fraction(11, 20), Fraction(3, 5)):
        assert a.contains(gen.corollary_q_scaled_cube(exact_ball(m))[0]) and a.contains(gen.corollary_r_scaled_cube(exact_ball(m))[0])


# --------------------------------------------------------------------------- soundness of the tests


@given(st.integers(0, 10**6), st.floats(0, 1), st.floats(0, 1), st.floats(0, 1), st.floats(0, 1))
def test_leaves_hold_where_sampled(index, u, x, y, z):
    """A point of a recorded leaf of Proposition 1 or the Corollary: its transmission factors (numpy SVD of the
    runtime's Jacobian, an independent computation) lie in [mu, 1/mu]."""
    kind = "prop1" if index % 2 else "corollary"
    leaves = STORED[kind]["leaves"]
    box = box_from_json(leaves[index % len(leaves)], 4, kind)
    mu, tx, ty, tz = (float(lo + (hi - lo) * Fraction(v)) for (lo, hi), v in zip(box.bounds, (u, x, y, z)))
    name = transmission.branch(kind, box.bounds[0])
    ends = transmission._cube_ends(name, exact_ball(Fraction(mu)), (Fraction(mu), Fraction(mu)))
    a, b = (float(e.mid()) for e in ends)
    p = [(1 - mu) * (a + t * (b - a)) for t in (tx, ty, tz)]
    factors = workspace.transmission_factors(p)
    assert mu * (1 - 1e-9) <= factors.min() and factors.max() <= (1 + 1e-9) / mu


def _sample(box, rng):  # a random rational point of the box
    return [lo + (hi - lo) * Fraction(rng.randint(0, 1000), 1000) for lo, hi in box.bounds]


@pytest.mark.parametrize("name, side", [("prop1_upper", "lower"), ("prop1_lower", "upper"), ("corollary_r", "lower")])
def test_taylor_models_enclose_the_matrices(name, side):
    """The second-order models of the generated matrices contain their values at sampled points of the box."""
    import random

    rng = random.Random(7)
    ranges = {"prop1_upper": (Fraction(1, 2), Fraction(5, 8)), "prop1_lower": (Fraction(3, 8), Fraction(1, 2))}
    mu = ranges.get(name, (Fraction(3, 10), Fraction(2, 5)))
    box = Box((mu, (Fraction(1, 4), Fraction(1, 2)), (Fraction(1, 2), Fraction(5, 8)), (Fraction(3, 4), Fraction(1))))
    models = transmission._matrix(name, side, box, variables(box.centre(), box.half_widths()))
    centre = box.centre()
    for _ in range(20):
        point = _sample(box, rng)
        exact = transmission._matrix(name, side, Box(tuple((v, v) for v in point)), [exact_ball(v) for v in point])
        d = [exact_ball(v - c) for v, c in zip(point, centre)]
        for m, value in zip(models, exact):
            assert isinstance(m, Taylor)
            pairs = [(j, k) for j in range(4) for k in range(j, 4)]
            quadratic = sum((h * d[j] * d[k] * (1 if j == k else 2) for (j, k), h in zip(pairs, m.H)), flint.arb(0)) / 2
            poly = m.v + sum((g * dk for g, dk in zip(m.g, d)), flint.arb(0)) + quadratic
            assert (value - poly).overlaps(flint.arb(0, m.r)), (point, value, poly, m.r)


def test_gradient_models_enclose_the_derivatives():
    """d/dmu of a generated function over a box, by a Gradient of Taylor models, contains the derivative at sampled points."""
    lo, hi = Fraction(1, 2), Fraction(9, 16)
    (x,) = variables([(lo + hi) / 2], [(hi - lo) / 2])
    a, _ = gen.prop1_upper_scaled_cube(Gradient.seed(x, 0, 1))
    for k in range(11):
        v = lo + (hi - lo) * Fraction(k, 10)
        series = gen.prop1_upper_scaled_cube(flint.arb_series([exact_ball(v), 1], prec=2))[0]
        assert a.partials[0].enclosure().contains(series.coeffs()[1])


def test_tests_fail_beyond_the_cube():
    """Past Q+ along the diagonal the largest transmission factor exceeds 1/mu: no test proves the bound there, and the
    refutation finds a point with a certified counterexample, which numpy's SVD confirms."""
    mu = (Fraction(3, 5), Fraction(61, 100))
    box = Box((mu, (Fraction(1), Fraction(11, 10)), (Fraction(1), Fraction(11, 10)), (Fraction(1), Fraction(11, 10))))
    for test in transmission.TESTS:
        assert not transmission.run_test("prop1_upper", "lower", box, test)
    counterexample = transmission._refute("prop1", box)
    assert counterexample is not None and counterexample["side"] == "lower"
    m, *t = (Fraction(v) for v in counterexample["point"])
    a, b = (float(e.mid()) for e in gen.prop1_upper_scaled_cube(exact_ball(m)))
    factors = workspace.transmission_factors([float(1 - m) * (a + float(ti) * (b - a)) for ti in t])
    lo, hi = (Fraction(v) for v in counterexample["factor"])
    assert Fraction(counterexample["bound"]) == 1 / m < lo <= Fraction(factors.max()) <= hi


def test_prop2_tests_fail_for_a_cube_grown_past_c_star():
    """The corner (p_min - 1/1000, ...): the cube of edge s* there sticks out of W_rho; C*'s own corner is the lemma's."""
    mu = Fraction(3, 5)
    p_min = sum(bounds(enclosures.prop1_upper_cube(exact_ball(mu))[0])) / 2
    box = Box(((mu, mu + Fraction(1, 10**6)),) + ((p_min - Fraction(1, 10**4), p_min - Fraction(1, 10**5)),) * 3)
    assert largest_cube._infeasible("prop1_upper", box) is not None
    at_c_star = Box(((mu, mu + Fraction(1, 10**6)),) + ((p_min - Fraction(1, 10**6), p_min + Fraction(1, 10**6)),) * 3)
    assert largest_cube._infeasible("prop1_upper", at_c_star) is None and largest_cube.run_test("prop1_upper", at_c_star, "lemma")


def test_uncovered_finds_the_hole():
    unit = (Fraction(0), Fraction(1))
    leaves = [Box(((Fraction(0), Fraction(1, 2)), unit)), Box(((Fraction(1, 2), Fraction(1)), (Fraction(0), Fraction(1, 2))))]
    hole = uncovered(leaves, Box((unit, unit)), lambda b: True)
    assert hole is not None and hole.bounds[0][0] >= Fraction(1, 2) and hole.bounds[1][0] >= Fraction(1, 2)
    corner = Box(((Fraction(1, 3), Fraction(1)), (Fraction(1, 3), Fraction(1))))
    assert uncovered(leaves + [corner], Box((unit, unit)), lambda b: True) is None


@pytest.mark.parametrize(("mu_range", "status"), [(("1/1000000000", "1/1000"), 1), (("1/2", "51/100"), 0)])
def test_a_search_exits_1_unless_it_proves_its_statement(mu_range, status):
    """Below the certified domain boxes stay undecided: the search says so and exits 1, as --check does."""
    run = subprocess.run([sys.executable, "-m", "orthoglide_sym", "certify", "--what", "corollary", "--mu-min", mu_range[0], "--mu-max", mu_range[1],
                          "--quiet", "--json"], capture_output=True, text=True, cwd=ROOT)
    summary = json.loads(run.stdout)["corollary"]
    assert run.returncode == status and summary["holds"] is (status == 0) and bool(summary["undecided"]) is (status == 1), run.stdout[-300:]


@pytest.mark.parametrize("text", ["\u0661/2", "1_0/20", "1e-400", "0x1", "1/2/3"])
def test_mu_range_reads_ascii_numbers_of_bounded_size(text):
    run = subprocess.run([sys.executable, "-m", "orthoglide_sym", "certify", "--what", "prop2", "--mu-min", text, "--mu-max", "0.6", "--quiet"],
                         capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 2 and run.stderr.startswith("orthoglide: error: --mu-min") and run.stderr.count("\n") == 1 and not run.stdout, run.stderr

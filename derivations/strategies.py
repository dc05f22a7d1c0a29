"""Sections 5.3 and 6: the cubic workspace (37)-(39), Propositions 1-2, the Corollary, the three
strategies of Table 3, the numeric example, Table 4 and the prototype.

The recipe of each strategy is derived once (`recipe`): step (i) gives the vertices Q+, Q- (the
Q-axis technique, i.e. the derived (16) at [mu, 1/mu], for strategies 1 and 2; the limits over
the whole W_rho of `global_indices` for strategy 3), and the geometry of `cube` turns them into
joint limits and a cube (the joint range a cube spans for strategy 1, the largest cube in a joint
box for strategies 2 and 3). Table 3 is compared with it, Table 4 and Section 6 are computed
from it, and generated/strategies.py prints its formulas for the runtime. Every transmission
range comes from `ranges` (a search over the whole box), never from the vertices the paper
names; the test suite checks the same statements by brute force over Hypothesis-drawn mu.
Propositions 1-2 and the Corollary are proved by the certificates read in `certified`; the searches
here are their second line of evidence.
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import cache

import numpy as np
import sympy as sp

from . import certified, cube, dexterity, jacobian, printed, ranges
from . import critical_points as cp
from . import global_indices as gi
from .claims import Claim, check_equal, compare, definition, rounds_to, text, verdict_from
from .codegen import Function, Module
from .model import L, chi
from .numeric import Box

SECTION_CUBE, SECTION_EXAMPLE = "5.3", "6"
mu = printed.mu
STRATEGIES = (1, 2, 3)
MU_GRID = tuple(np.round(np.linspace(0.2, 0.95, 11), 4))
GROWTH = 1e-4  # how far Proposition 2's cube is grown to show that it no longer fits
COLUMNS = ("L", "rho_min", "rho_max", "delta_rho", "c/delta_rho", "mu(W_p) min", "mu(W_p) max", "mu(W_rho) min", "mu(W_rho) max")


# --------------------------------------------------------------------------- the recipe of Table 3


@cache
def qaxis_vertices() -> dict[str, sp.Expr]:
    """The Q-axis technique for [mu, 1/mu]: Q+ at chi1, Q- at chi2 of the derived (16) (`global_indices.symmetric_chi_range`)."""
    _, p_of_chi, rho_of_chi = (e.subs(L, 1) for e in jacobian.qaxis_parametrisation())
    chi1, chi2 = gi.symmetric_chi_range()
    return {"rho_Q+": rho_of_chi.subs(chi, chi1), "rho_Q-": rho_of_chi.subs(chi, chi2), "p_Q+": p_of_chi.subs(chi, chi1), "p_Q-": p_of_chi.subs(chi, chi2)}


@cache
def step_one(strategy: int) -> dict[str, sp.Expr]:
    """Table 3, step (i): the vertices Q+, Q- of a strategy as closed forms in mu.

    Strategies 1 and 2: the Q-axis technique. Strategy 3: the joint limits over the whole W_rho
    (`global_indices.symmetric_rho_bounds`, claims eq36a, eq36b), with the Q points at those joint values.
    """
    if strategy in (1, 2):
        return qaxis_vertices()
    low, high = gi.symmetric_rho_bounds()
    vertex = cp.coordinate_of_limit("Q")
    return {"rho_Q+": high, "rho_Q-": low, "p_Q+": vertex.subs(cp.r, high), "p_Q-": vertex.subs(cp.r, low)}


@cache
def software_limit() -> sp.Expr:
    """rho_x + rho_y + rho_z at the Q point whose joint values are r: the plane through Q+ of Section 6's software limit.

    The joint sum of the Q pose over its x joint is a constant (the pose is symmetric), times r.
    """
    _, rho = cp.pose("Q")
    return sp.simplify(sum(rho) / rho[0]) * cp.r


@cache
def recipe(strategy: int) -> dict[str, sp.Expr]:
    """rho_min, rho_max, p_min, p_max of the unit manipulator (Table 3) as closed forms in mu, from the geometry.

    Strategy 1 keeps the cube with vertices Q+, Q- (step ii) and widens the joint limits to the range it
    spans (step iii, `cube.joint_range`); its software limit is the joint sum at Q+. Strategies 2 and 3
    keep the joint limits of step (i) and take the largest cube inside them (`cube.largest_cube`).
    """
    v = step_one(strategy)
    if strategy == 1:
        low, high = (e.subs({cube.p_lo: v["p_Q-"], cube.p_hi: v["p_Q+"]}) for e in cube.joint_range())
        return {"rho_min": low, "rho_max": high, "p_min": v["p_Q-"], "p_max": v["p_Q+"], "rho_sum_max": software_limit().subs(cp.r, v["rho_Q+"])}
    p_min, p_max = (e.subs({cube.r_lo: v["rho_Q-"], cube.r_hi: v["rho_Q+"]}) for e in cube.largest_cube())
    return {"rho_min": v["rho_Q-"], "rho_max": v["rho_Q+"], "p_min": p_min, "p_max": p_max}


def unit_design(strategy: int, value: sp.Expr) -> dict[str, sp.Expr]:
    """`recipe` at mu = value (exact for a rational value)."""
    return {k: sp.simplify(e.subs(mu, value)) if value.is_Rational else e.subs(mu, value) for k, e in recipe(strategy).items()}


def scale(design: dict[str, sp.Expr]) -> sp.Expr:
    """eta = c / delta_p for c = 1: the link length that makes the unit design's cube edge equal to c."""
    return 1 / (design["p_max"] - design["p_min"])


# --------------------------------------------------------------------------- the sets and their ranges


def joint_box(design: dict[str, sp.Expr], cut: bool = False) -> Box:
    return Box(float(design["rho_min"]), float(design["rho_max"]), sum_max=float(design["rho_sum_max"]) if cut else None)


def cartesian_cube(design: dict[str, sp.Expr]) -> Box:
    return Box(float(design["p_min"]), float(design["p_max"]), "cartesian")


def singular_witness(rho_min: sp.Expr, rho_max: sp.Expr) -> tuple[sp.Expr, sp.Expr] | None:
    """(joint value, det J^-1 there) of a point of [rho_min, rho_max]^3 on the parallel singularity, exactly: the flat
    singularity P2 of the Q-axis, when the box holds it (and else the box is regular, claim sec5.2-singular-free)."""
    p2 = gi.regular_rho_max()
    if not (sp.simplify(rho_min - p2) <= 0 <= sp.simplify(rho_max - p2)):
        return None
    return p2, sp.simplify(jacobian.qaxis_det().subs(chi, jacobian.qaxis_singular_chi()[0]))


def _bound(value: float) -> str:
    return "inf" if value == float("inf") else f"{value:.4f}"


def _numbers(value: object) -> str:
    return f"{float(value):.6f}"


# --------------------------------------------------------------------------- claims


def claims() -> Iterator[Claim]:
    yield _eq37()
    yield _eq38()
    yield _eq39()
    yield _threshold_claim()
    yield _strategy2_claim()
    yield from _proposition_claims()
    yield _table3_claim()
    yield from _space_claims()
    yield _software_limit_claim()
    yield _scaling_claim()
    yield _table4_claim()
    yield _prototype_claim()
    yield _shorter_claim()
    yield _range_shrinks_claim()
    yield _pareto_claim()


def _eq37() -> Claim:
    return definition(
        "eq37",
        SECTION_CUBE,
        "The symmetric specification on the cube W_p",
        "min_{p in W_p} {mu_min(p), 1/mu_max(p)} >= mu",
        "(15) with [mu, 1/mu] over the p-bounded cube p_x, p_y, p_z in [p_min, p_max]",
        evidence="defines the cube's feasibility for the symmetric bounds, (35) with W_rho replaced by the cube; Proposition 1 and Table 4 use it",
    )


def _eq38() -> Claim:
    rho_of_chi = gi.rho_q_of_chi()
    chi1, _ = gi.symmetric_chi_range()
    _, chi2 = (e.subs({printed.lam_min: mu, printed.lam_max: 1 / mu}) for e in dexterity.transmission_chi_range())
    # rho(chi) decreases (eq7-monotone), so rho(Q-) = rho(min of the ends of chi2) is the larger of rho at the two ends:
    # each printed candidate of the max is compared with rho at one end of the derived chi2, in the order that matches
    ends = [rho_of_chi.subs(chi, e) for e in chi2.args]
    domain = {mu: (sp.Rational(1, 10), sp.Rational(95, 100))}
    pair = printed.EQ38["Q-"]
    if check_equal(pair[0], ends[0], domain).equal is False:
        ends.reverse()
    return compare(
        "eq38",
        SECTION_CUBE,
        "Joint values of the cube's vertices Q+, Q- for the bounds [mu, 1/mu]",
        sp.Matrix([printed.EQ38["Q+"], *pair]),
        sp.Matrix([rho_of_chi.subs(chi, chi1), *ends]),
        derivation=(
            f"the derived (16) at lambda_min = mu, lambda_max = 1/mu: chi1 = {text(chi1)} on 0 < mu < 1, chi2 = {text(chi2)}; "
            "rho(Q+) = rho(chi1), rho(Q-) = rho(chi2) = the larger of rho at the two ends of chi2, rho(chi) decreasing (eq7-monotone)"
        ),
        domain=domain,
    )


def _eq39() -> Claim:
    """(39): the joint range of the cube with vertices Q+, Q-, from `cube.joint_range` (where its extremes sit is derived there)."""
    v = qaxis_vertices()
    low, high = (e.subs({cube.p_lo: v["p_Q-"], cube.p_hi: v["p_Q+"]}) for e in cube.joint_range())
    # the printed lower end p_min + sqrt(1 - 2 p_min^2) is the vertex branch: it holds iff |p(Q-)| >= p(Q+), i.e. chi2 >= -chi1
    chi1, chi2 = gi.symmetric_chi_range()
    pieces = chi2.args if isinstance(chi2, sp.Piecewise) else ((chi2, True),)
    margins, cut = [], sp.Integer(0)
    for expr, condition in pieces:
        end = sp.Integer(1) if condition is sp.true else condition.rhs
        interval = sp.Interval.open(cut, end)
        margin = sp.factor(expr + chi1)
        margins.append((interval, margin, not cp.zeros_inside(margin, interval, mu) and margin.subs(mu, (cut + end) / 2) > 0))
        cut = end
    vertex_binds = all(ok for *_, ok in margins)
    printed_low = v["p_Q-"] + sp.sqrt(1 - 2 * v["p_Q-"] ** 2)
    same = check_equal(sp.Matrix([printed_low, v["p_Q+"] + 1]), sp.Matrix([low, high]), {mu: (sp.Rational(1, 10), sp.Rational(95, 100))})
    rho_plus = v["p_Q+"] + sp.sqrt(1 - 2 * v["p_Q+"] ** 2)  # the joint value at the vertex Q+ = (p, p, p)
    gap = sp.simplify(high - rho_plus)
    above = sp.Interval.open(0, 1).is_subset(sp.solve_univariate_inequality(gap > 0, mu, relational=False))
    at_half = unit_design(1, printed.SEC6_MU)
    searched = ranges.joint_values(cartesian_cube(at_half))
    agrees = abs(float(searched.low) - float(at_half["rho_min"])) < 1e-9 and abs(float(searched.high) - float(at_half["rho_max"])) < 1e-9
    return verdict_from(
        "eq39",
        SECTION_CUBE,
        "The cube with vertices Q+, Q- maps into rho in [rho(Q-), p(Q+) + 1], and p(Q+) + 1 > rho(Q+)",
        printed.EQ39,
        f"joint range [{text(cube.joint_range()[0])}, {text(cube.joint_range()[1])}] at p_min = p(Q-), p_max = p(Q+)",
        holds=cube.monotone() and vertex_binds and same.equal and above and agrees,
        method="symbolic",
        evidence=(
            f"rho_x = {text(cube.joint_x())} with d/dp_x, p_y d/dp_y, p_z d/dp_z = {text(cube.monotonicity())} (monotone: "
            f"{cube.monotone()}): smallest at "
            "p_x = p_min with |p_y| = |p_z| = max(|p_min|, p_max), largest at p_x = p_max, p_y = p_z = 0 (the face point S+). "
            "The printed lower end (the vertex Q-) needs |p(Q-)| >= p(Q+), i.e. chi2 + chi1 >= 0: "
            + "; ".join(f"{text(m)} on mu in {text(i)} (no zero inside, positive: {ok})" for i, m, ok in margins)
            + f"; printed vs derived ends: {same.evidence}. (1 + p(Q+)) - rho(Q+) = {text(gap)} > 0 on (0, 1): {above}. "
            f"At mu = 1/2 a search of the joint values over the cube gives [{float(searched.low):.12f}, {float(searched.high):.12f}] "
            f"({ranges.SEARCH}; agrees: {agrees})"
        ),
    )


def _threshold_claim() -> Claim:
    threshold = gi.strategy1_threshold()
    check = check_equal(printed.STRATEGY1_THRESHOLD, threshold)
    return verdict_from(
        "sec5.3-threshold",
        SECTION_CUBE,
        "Strategy 1 puts parallel singularities in W_rho for mu <= 1 - sqrt(sqrt(1.5) - 1) ~ 0.53",
        printed.STRATEGY1_THRESHOLD,
        threshold,
        holds=check.equal,
        method=check.method,
        corrected=f"mu <= {text(threshold)} ~ {float(threshold):.6f}",
        evidence=(
            f"strategy 1's rho_max (the cube's upper joint end {text(recipe(1)['rho_max'])}, eq. (39)) equated to "
            f"{text(gi.regular_rho_max())}, the limit of a singularity-free W_rho (claim sec5.2-singular-free), and solved for mu; "
            f"printed vs derived: {check.evidence}"
        ),
    )


def _strategy2_claim() -> Claim:
    star = gi.constants()["mu_star"][0]
    rows, ok = [], True
    for m in (0.45, 0.5, 0.53, 0.55, 0.6, 0.8):
        found = ranges.transmission(joint_box(unit_design(2, sp.Float(m, 30))))
        within = float(found.low) >= m * (1 - 1e-9) and float(found.high) <= (1 / m) * (1 + 1e-9)
        ok &= within == (m > star)
        rows.append(f"mu = {m}: mu(W_rho) = [{float(found.low):.6f}, {float(found.high):.6f}] ({'within' if within else 'out of'} [mu, 1/mu])")
    return verdict_from(
        "sec5.3-strategy2-0.54",
        SECTION_CUBE,
        "Strategy 2: W_rho out of specification (outside the cube) iff mu < 0.54",
        f"out of specification if mu < {printed.STRATEGY2_THRESHOLD}",
        f"W_rho of the Q-axis limits meets [mu, 1/mu] iff mu >= mu* = {gi.digits(star, 10)}",
        holds=rounds_to(gi.digits(star, 10), printed.STRATEGY2_THRESHOLD) and ok,
        method="numeric",
        evidence=(
            "strategy 2 keeps the Q-axis limits of (38); its W_rho meets the bounds exactly where the Q-axis limit rho(Q-) is at "
            "least the R- limit of (36b), i.e. for mu >= mu* (claims eq36b, mu-star). "
            f"{ranges.SEARCH} of strategy 2's W_rho: " + "; ".join(rows) + f" (switch at mu*: {ok})"
        ),
    )


def _proposition_claims() -> Iterator[Claim]:
    rows1, rows2, rowsc, ok1, ok2, okc = [], [], [], True, True, True
    tolerance = 1e-9
    largest = cube.largest_cube()
    for m in MU_GRID:
        value = sp.Float(m, 30)
        s1, s2, s3 = (unit_design(k, value) for k in STRATEGIES)
        # Proposition 1: the cube with vertices Q+, Q- (strategy 1's cube) stays within [mu, 1/mu]
        found = ranges.transmission(cartesian_cube(s1))
        low, high = float(found.low), float(found.high)
        ok1 &= low >= m * (1 - tolerance) and high <= (1 / m) * (1 + tolerance)
        rows1.append(f"{m}: [{low:.6f}, {high:.6f}]")
        # Proposition 2: the largest cube in the Q-axis joint limits has the vertices Q-, Q*+ (p = rho(Q+) - 1)
        q = step_one(2)
        vertices = [float(q["p_Q-"].subs(mu, value)), float(q["rho_Q+"].subs(mu, value)) - 1]
        derived = [float(e.subs({cube.r_lo: s2["rho_min"], cube.r_hi: s2["rho_max"]})) for e in largest]
        same = all(abs(a - b) < 1e-12 for a, b in zip(vertices, derived))
        lo, hi = float(s2["rho_min"]), float(s2["rho_max"])
        fits = ranges.joint_values(cartesian_cube(s2))
        grown_down = ranges.joint_values(Box(derived[0] - GROWTH, derived[1], "cartesian"))
        grown_up = ranges.joint_values(Box(derived[0], derived[1] + GROWTH, "cartesian"))
        inside = float(fits.low) >= lo - 1e-12 and float(fits.high) <= hi + 1e-12
        ok2 &= same and inside and float(grown_down.low) < lo and float(grown_up.high) > hi
        rows2.append(f"{m}: vertices {same}, fits {inside}, grown down leaves {float(grown_down.low) < lo}, grown up leaves {float(grown_up.high) > hi}")
        # Corollary: strategy 3's W_rho meets the bounds, and so does its cube
        joint, cubic = ranges.transmission(joint_box(s3)), ranges.transmission(cartesian_cube(s3))
        jl, jh, cl, ch = float(joint.low), float(joint.high), float(cubic.low), float(cubic.high)
        okc &= jl >= m * (1 - tolerance) and jh <= (1 / m) * (1 + tolerance) and cl >= jl - tolerance and ch <= jh + tolerance
        rowsc.append(f"{m}: W_rho [{jl:.6f}, {jh:.6f}], cube [{cl:.6f}, {ch:.6f}]")
    sampling = f"{ranges.SEARCH}; mu in {MU_GRID[0]}..{MU_GRID[-1]} ({len(MU_GRID)} values)"
    yield certified.proposition_claim(
        "prop1",
        SECTION_CUBE,
        "Proposition 1: bounds [mu, 1/mu] at Q+, Q- hold throughout the cube with those vertices (and vice versa)",
        "if mu(p) in [mu, 1/mu] at Q+, Q- then throughout W_p with vertices Q+, Q- (and vice versa)",
        ok1,
        f"transmission factors over the cube [p(Q-), p(Q+)]^3 of the Q-axis technique, {sampling}; range over each cube: "
        + "; ".join(rows1)
        + ". The converse holds since Q+, Q- are vertices of the cube",
    )
    yield certified.proposition_claim(
        "prop2",
        SECTION_CUBE,
        "Proposition 2: the largest cube in W_rho(Q+, Q-) has vertices Q*+ and Q-, p(Q*+) = rho(Q+) - 1",
        "largest cube enclosed in W_rho has vertices Q*+ in [Q+Q-] and Q-, p(Q*+) = rho(Q+) - 1",
        ok2,
        f"the largest cube in [rho_min, rho_max]^3 has p_min = {text(largest[0])}, p_max = {text(largest[1])} (cube.largest_cube): "
        f"the derived largest cube of the Q-axis joint limits against the vertices p(Q-), rho(Q+) - 1 (within 1e-12), and the "
        f"joint values it spans ({sampling}) inside the limits, leaving them when grown by {GROWTH:g} at either end: "
        + "; ".join(rows2)
        + ". Placements off the diagonal are checked in the tests",
    )
    yield certified.proposition_claim(
        "corollary",
        SECTION_CUBE,
        "Corollary: bounds satisfied within W_rho(Q+, Q-) hold within the cube with vertices Q*+, Q-",
        "if [mu, 1/mu] holds in W_rho(Q+, Q-) then in W_p(Q*+, Q-), p(Q*+) = rho(Q+) - 1",
        okc,
        f"strategy 3's W_rho (limits of (36)) and its largest cube, {sampling}: " + "; ".join(rowsc),
    )


def _table3_claim() -> Claim:
    names = ("rho_min", "rho_max", "p_min", "p_max")
    symbols = {"rho_Q+": printed.rho_Qp, "rho_Q-": printed.rho_Qm, "p_Q+": printed.p_Qp, "p_Q-": printed.p_Qm}
    paper = sp.Matrix([list(printed.TABLE3[k][0]) for k in STRATEGIES])
    substituted = sp.Matrix([[e.subs({symbols[n]: v for n, v in step_one(k).items()}) for e in printed.TABLE3[k][0]] for k in STRATEGIES])
    derived = sp.Matrix([[recipe(k)[n] for n in names] for k in STRATEGIES])
    check = check_equal(substituted, derived, {mu: (sp.Rational(1, 5), sp.Rational(95, 100))})
    threshold_values = {1: sp.N(gi.strategy1_threshold(), 20), 2: gi.digits(gi.constants()["mu_star"][0], 20)}
    thresholds = {k: rounds_to(threshold_values[k], printed.TABLE3_THRESHOLDS[k]) for k in (1, 2)}
    half = {k: [float(sp.N(e.subs(mu, printed.SEC6_MU))) for e in derived.row(k - 1)] for k in STRATEGIES}
    geometry, conditions = cube.largest_cube_conditions()
    return verdict_from(
        "table3",
        SECTION_CUBE,
        "Table 3: joint limits and cube of the three strategies, from the vertices Q+, Q- of step (i)",
        paper,
        derived,
        holds=check.equal and all(thresholds.values()) and geometry and cube.monotone(),
        method=check.method,
        corrected=(
            f"rows from the geometry: {text(derived)}"
            if not check.equal
            else f"remarks: strategy 1 singular for mu <= {float(threshold_values[1]):.6f}, "
            f"strategy 2 out of specification for mu < {float(threshold_values[2]):.6f}"
        ),
        evidence=(
            "rows (rho_min, rho_max, p_min, p_max) for strategies 1-3; printed rows with Q+, Q- of step (i) substituted "
            "(the Q-axis technique, the derived (16), for #1, #2; the limits over W_rho of (36) for #3) vs the geometry of "
            "derivations/cube.py: #1 keeps the cube with vertices Q+, Q- (its p columns are step (ii)) and its joint limits are "
            "the range that cube spans; #2 and #3 keep the joint limits of step (i) (their rho columns) and their cube is the "
            f"largest inside them, p_min = {text(cube.largest_cube()[0])}, p_max = {text(cube.largest_cube()[1])} ({conditions}); "
            f"{check.evidence}. Remarks: strategy 1's threshold {float(threshold_values[1]):.6f} rounds to "
            f"{printed.TABLE3_THRESHOLDS[1]} ({thresholds[1]}; claim sec5.3-threshold), strategy 2's mu* = "
            f"{float(threshold_values[2]):.6f} rounds to {printed.TABLE3_THRESHOLDS[2]} ({thresholds[2]}; claim "
            "sec5.3-strategy2-0.54); the remarks on the specifications are claims prop1, prop2 and corollary. "
            "Rows #2 and #3 print the same formulas: they differ only in step (i), where #3 raises rho(Q-) to the R- bound "
            "for mu < mu*. At mu = 1/2: " + "; ".join(f"#{k} " + ", ".join(f"{x:.4f}" for x in row) for k, row in half.items())
        ),
    )


@cache
def example_designs() -> dict[int, dict[str, sp.Expr]]:
    """The three unit designs of Section 6 (mu = 1/2), exact."""
    return {k: unit_design(k, printed.SEC6_MU) for k in STRATEGIES}


@cache
def joint_space_range(strategy: int) -> tuple[float, float, ranges.Range, tuple[sp.Expr, sp.Expr] | None]:
    """(mu_min, mu_max, the searched range, singular witness) over W_rho of a Section 6 design; mu_max is inf when singular."""
    d = example_designs()[strategy]
    found = ranges.transmission(joint_box(d))
    witness = singular_witness(d["rho_min"], d["rho_max"])
    return float(found.low), float("inf") if witness else float(found.high), found, witness


def _space_claims() -> Iterator[Claim]:
    """Section 6's J-Spaces (joint boxes) and C-Spaces (cubes): interval, width and the transmission range over the whole set."""
    d = example_designs()
    spaces = {
        "J-Space0": (d[2], "joint"),
        "C-Space0": (d[1], "cartesian"),
        "J-Space1": (d[1], "joint"),
        "C-Space2": (d[2], "cartesian"),
        "J-Space3": (d[3], "joint"),
        "C-Space3": (d[3], "cartesian"),
    }
    for name, (design, kind) in spaces.items():
        yield _space_claim(name, design, kind)


def _space_claim(name: str, design: dict[str, sp.Expr], kind: str) -> Claim:
    lo, hi = (design["rho_min"], design["rho_max"]) if kind == "joint" else (design["p_min"], design["p_max"])
    found = ranges.transmission(joint_box(design) if kind == "joint" else cartesian_cube(design))
    witness = singular_witness(lo, hi) if kind == "joint" else None
    (plo, phi), pwidth, (pmlo, pmhi) = printed.SEC6[name]
    exact = [rounds_to(sp.N(v, 20), w) for v, w in zip((lo, hi, hi - lo), (plo, phi, pwidth))]
    low_ok = found.low.rounds_to(pmlo)
    high_ok = pmhi == "inf" if witness else found.high.rounds_to(pmhi)
    high_text = "inf" if witness else _numbers(float(found.high))
    wrong = [f"{w} (derived {_numbers(v)})" for v, w, a in zip((lo, hi, hi - lo), (plo, phi, pwidth), exact) if not a]
    wrong += [] if low_ok else [f"mu_min {pmlo} (derived {_numbers(float(found.low))})"]
    wrong += [] if high_ok else [f"mu_max {pmhi} (derived {high_text})"]
    return verdict_from(
        f"sec6-{name}",
        SECTION_EXAMPLE,
        f"Section 6, {name}: range, width and transmission factors (mu in [0.5, 2])",
        f"[{plo}, {phi}], width {pwidth}, mu in [{pmlo}, {pmhi}]",
        f"[{text(sp.nsimplify(lo))}, {text(sp.nsimplify(hi))}] = [{_numbers(lo)}, {_numbers(hi)}], width {_numbers(hi - lo)}, "
        f"mu in [{_numbers(float(found.low))}, {high_text}]",
        holds=not wrong,
        method=found.method,
        corrected="; ".join(wrong) or None,
        evidence=(
            f"the recipe of Table 3 at mu = 1/2 (exact); the mu range over the whole {'joint box' if kind == 'joint' else 'cube'} "
            f"({found.how}): lowest at {tuple(round(v, 6) for v in found.low.where)}"
            + (
                f"; singular: the point rho = {text(witness[0])} (1, 1, 1) (the flat singularity P2) lies in the box and has "
                f"det J^-1 = {text(witness[1])} (the derived (6) along the Q-axis), so mu_max is unbounded"
                if witness
                else f", highest at {tuple(round(v, 6) for v in found.high.where)}"
            )
            + ("; cross-checked by brute force in tests/test_design.py")
            + (". The printed label 'mu(W_p)' of J-Space0 must read mu(W_rho): [0.50, 2.16] is the joint space's range" if name == "J-Space0" else "")
        ),
    )


def _software_limit_claim() -> Claim:
    s1 = example_designs()[1]
    cut = joint_box(s1, cut=True)
    found, margin = ranges.transmission(cut), ranges.assembly_margin(cut)
    plow, phigh = printed.SEC6_SOFTWARE_LIMIT[1]
    small = unit_design(1, sp.Rational(1, 4))  # the same remedy for mu = 1/4
    small_margin = ranges.assembly_margin(joint_box(small, cut=True))
    return verdict_from(
        "sec6-software-limit",
        SECTION_EXAMPLE,
        "Strategy 1: the software limit rho_x + rho_y + rho_z <= 3 rho(Q+) removes the singularities and restores [0.50, 2.16]",
        f"rho_x + rho_y + rho_z <= {printed.SEC6_SOFTWARE_LIMIT[0]}: singularity-free, mu in [{plow}, {phigh}]",
        f"rho_x + rho_y + rho_z <= {text(software_limit())} at r = rho(Q+): lowest assembly margin {float(margin):.6f} > 0; "
        f"mu in [{float(found.low):.6f}, {float(found.high):.6f}]",
        holds=float(margin) > 0 and found.low.rounds_to(plow) and found.high.rounds_to(phigh),
        method=found.method,
        evidence=(
            f"the joint sum at the vertex Q+ ({text(software_limit())} at the Q point of joint value r); J-Space1 cut by the plane: "
            f"{found.how}. Not general: for mu = 1/4 the same limit leaves assembly margin {float(small_margin):.4f} <= 0 "
            "(singular points remain); the runtime finds the remedy failing below mu ~ 0.293. Not certified here: the "
            "singularity-freeness under the limit is (claim sec6-singularity-certified); the range of mu over the joint box cut by "
            "the plane rests on the search above, with no enclosure of its extremes"
        ),
    )


def _scaling_claim() -> Claim:
    d = example_designs()
    etas = {k: scale(v) for k, v in d.items()}
    stated = {k: 1 / (v["rho_max"] - v["rho_min"]) for k, v in d.items()}
    printed_etas = printed.SEC6_ETA[1]
    match_delta_p = all(rounds_to(sp.N(etas[k], 20), printed_etas[k - 1]) for k in etas)
    match_delta_rho = all(rounds_to(sp.N(stated[k], 20), printed_etas[k - 1]) for k in stated)
    return verdict_from(
        "sec6-scaling",
        SECTION_EXAMPLE,
        "The scaling factor eta = c/delta_rho (1.553, 1.704, 1.764 for c = 1)",
        f"eta = {printed.SEC6_ETA[0]} = {', '.join(printed_etas)}",
        f"c/delta_rho = {', '.join(_numbers(v) for v in stated.values())}; c/delta_p = {', '.join(_numbers(v) for v in etas.values())}",
        holds=match_delta_rho,
        method="symbolic",
        corrected="eta = c/delta_p (the cube edge over the normalised Cartesian edge), which gives the printed values" if match_delta_p else None,
        evidence="both rules evaluated on the unit designs of the recipe at mu = 1/2 (exact); only c/delta_p reproduces the printed values and Table 4",
    )


def _table4_claim() -> Claim:
    rows, wrong, method = [], [], "symbolic"
    for k, d in example_designs().items():
        eta = scale(d)
        lo, hi = d["rho_min"], d["rho_max"]
        cubic = ranges.transmission(cartesian_cube(d))
        method = cubic.method
        exact = [eta, eta * lo, eta * hi, eta * (hi - lo), 1 / (eta * (hi - lo))]
        printed_row = printed.TABLE4[k]
        cells = [(n, rounds_to(sp.N(v, 20), w), w, float(v)) for n, v, w in zip(COLUMNS, exact, printed_row[:5])]
        cells += [(n, e.rounds_to(w), w, float(e)) for n, e, w in zip(COLUMNS[5:7], (cubic.low, cubic.high), printed_row[5])]
        j_low, j_high, joint, witness = joint_space_range(k)
        if printed_row[6] is None:
            cells.append(("mu(W_rho)", witness is not None, "singularity", float("inf") if witness else j_high))
        else:
            cells += [(n, e.rounds_to(w), w, float(e)) for n, e, w in zip(COLUMNS[7:], (joint.low, joint.high), printed_row[6])]
            cells.append(("mu(W_rho) regular", witness is None, "regular", 0.0 if witness is None else float("inf")))
        wrong += [f"#{k} {n}: printed {w}, derived {v:.8g}" for n, ok, w, v in cells if not ok]
        rows.append(f"#{k}: " + ", ".join(f"{n} {v:.5f}" for n, _, _, v in cells))
    return verdict_from(
        "table4",
        SECTION_EXAMPLE,
        "Table 4: parameters and performances for W_p = 1 x 1 x 1 and 0.5 <= mu <= 2.0",
        "; ".join(f"#{k}: " + ", ".join(map(str, v[:5])) for k, v in printed.TABLE4.items()),
        "; ".join(rows),
        holds=not wrong,
        method=method,
        corrected="; ".join(wrong) or None,
        evidence=(
            "the recipe of Table 3 at mu = 1/2 scaled by eta = c/delta_p (exact); mu(W_p) and mu(W_rho) over the whole cube and "
            f"joint box ({ranges.SEARCH}); #1's W_rho holds the flat singularity P2 (claim sec6-J-Space1); brute force in the tests"
        ),
    )


def _prototype_claim() -> Claim:
    d = example_designs()
    prototype = printed.PROTOTYPE
    size = prototype["cube"]
    lengths = [size * scale(d[k]) for k in STRATEGIES]
    derived = {k: size * scale(d[1]) * d[1][n] for k, n in (("rho_min", "rho_min"), ("rho_max", "rho_max"), ("3rho_Q", "rho_sum_max"))}
    checks = [rounds_to(sp.N(v, 20), w) for v, w in zip(lengths, prototype["L"])]
    checks += [rounds_to(sp.N(derived[k], 20), prototype[k]) for k in ("rho_min", "rho_max", "3rho_Q")]
    return verdict_from(
        "sec6-prototype",
        SECTION_EXAMPLE,
        "The prototype: 200 mm cube, [0.5, 2]: links 310.6, 340.9, 352.8 mm; rho in [126.8, 383.8] mm; 3 rho_Q = 1098.1 mm",
        f"L = {', '.join(prototype['L'])} mm; rho_min = {prototype['rho_min']}, rho_max = {prototype['rho_max']}, 3rho_Q = {prototype['3rho_Q']} mm",
        f"L = {', '.join(f'{float(v):.3f}' for v in lengths)} mm; rho_min = {float(derived['rho_min']):.3f}, "
        f"rho_max = {float(derived['rho_max']):.3f}, 3rho_Q = {float(derived['3rho_Q']):.3f} mm",
        holds=all(checks),
        method="symbolic",
        corrected=None if all(checks) else "see derived",
        evidence="the recipe of Table 3 at mu = 1/2 scaled by 200 mm/delta_p; strategy 1 for the joint limits and its software limit",
    )


def _shorter_claim() -> Claim:
    d = example_designs()
    shorter = 1 - scale(d[1]) / scale(d[3])
    return verdict_from(
        "sec6-12-percent",
        SECTION_EXAMPLE,
        "Strategy 1 gives links about 12% shorter than strategy 3",
        f"about {printed.SEC6_SHORTER} shorter",
        f"1 - L1/L3 = {float(shorter):.5f}",
        holds=rounds_to(sp.N(shorter, 20), printed.SEC6_SHORTER),
        method="symbolic",
        evidence="ratio of the link lengths of the recipe at mu = 1/2",
    )


def _ordered_designs() -> list[int]:
    return sorted(STRATEGIES, key=lambda k: float(scale(example_designs()[k])))


def _range_shrinks_claim() -> Claim:
    spans = {k: joint_space_range(k)[:2] for k in STRATEGIES}
    ordered = _ordered_designs()
    nested = all(spans[a][0] <= spans[b][0] + 1e-12 and spans[a][1] >= spans[b][1] - 1e-12 for a, b in zip(ordered, ordered[1:]))
    method = joint_space_range(1)[2].method
    return verdict_from(
        "sec6-range-shrinks",
        SECTION_EXAMPLE,
        "The transmission range outside the cube shrinks monotonically as the link length grows",
        "the range is decreased monotonously while the manipulator link length is increased",
        "; ".join(f"#{k}: L = {float(scale(example_designs()[k])):.4f}, mu(W_rho) = [{_bound(spans[k][0])}, {_bound(spans[k][1])}]" for k in ordered),
        holds=nested,
        method=method,
        evidence=f"the three designs of Table 4 ordered by L; each W_rho range ({ranges.SEARCH}; #1 singular) contained in the previous one",
    )


def _pareto_claim() -> Claim:
    points = {k: (float(scale(example_designs()[k])), *joint_space_range(k)[:2]) for k in STRATEGIES}

    def dominates(a: tuple[float, ...], b: tuple[float, ...]) -> bool:  # L smaller, mu_min larger, mu_max smaller are better
        return a[0] <= b[0] and a[1] >= b[1] and a[2] <= b[2] and a != b

    undominated = not any(dominates(points[a], points[b]) for a in points for b in points if a != b)
    return verdict_from(
        "sec6-pareto",
        SECTION_EXAMPLE,
        "The three solutions are Pareto-optimal for (L, mu_min, mu_max)",
        "all obtained solutions are Pareto-optimal with respect to (L, mu_min, mu_max), L -> min, mu_min, mu_max -> 1",
        "; ".join(f"#{k}: {v}" for k, v in points.items()),
        holds=False,
        holds_on=(
            "the three designs do not dominate one another (mu over W_rho); optimality against every other choice of "
            "joint limits is neither proved in the paper nor checked here"
        )
        if undominated
        else None,
        method="numeric",
        evidence=f"pairwise dominance among (L, mu_min(W_rho), mu_max(W_rho)) of the three designs: none dominated = {undominated}",
    )


# --------------------------------------------------------------------------- code


def module() -> Module:
    p_lo, p_hi, r_lo, r_hi = cube.p_lo, cube.p_hi, cube.r_lo, cube.r_hi
    return Module(
        name="strategies",
        source="strategies",
        doc=(
            "The geometry of the three design strategies (Table 3), unit manipulator: the joint range a cube spans (39),\n"
            "the largest cube in a joint box (Proposition 2) and the software limit of Section 6."
        ),
        functions=(
            Function(
                "cube_joint_range",
                (p_lo, p_hi),
                cube.joint_range(),
                "(lowest, highest) joint value over the cube [p_min, p_max]^3, p_min <= 0 <= p_max, eq. (39)\n"
                "generalised: p_min + sqrt(1 - 2 max(p_min^2, p_max^2)) at a vertex next to Q-, p_max + 1 at the\n"
                "face point S+ (strategy 1, step iii).",
                ("p_min", "p_max"),
                ("the cube's lowest coordinate, p_min <= 0, in units of L", "the cube's highest coordinate, p_max >= 0, in units of L"),
                "(rho_min, rho_max) spanned by the cube, in units of L",
            ),
            Function(
                "largest_cube",
                (r_lo, r_hi),
                cube.largest_cube(),
                "(p_min, p_max) of the largest cube [p_min, p_max]^3 inside [rho_min, rho_max]^3, Proposition 2:\n"
                "p_max = rho_max - 1, p_min the larger of the Q coordinate of eq. (17) at rho_min and\n"
                "rho_min - sqrt(1 - 2 p_max^2) (strategies 2 and 3, step ii).",
                ("rho_min", "rho_max"),
                ("the lower joint limit, in units of L", "the upper joint limit, in units of L"),
                "(p_min, p_max) of the largest cube, in units of L",
            ),
            Function(
                "software_joint_sum_limit",
                (cp.r,),
                software_limit(),
                "rho_x + rho_y + rho_z at the Q point of joint value r; at r = rho(Q+) it is strategy 1's software\n"
                "limit rho_x + rho_y + rho_z <= 3 rho(Q+) of Section 6.",
                ("r",),
                ("the joint value of the Q point, in units of L",),
                "rho_x + rho_y + rho_z there, in units of L",
            ),
        ),
    )

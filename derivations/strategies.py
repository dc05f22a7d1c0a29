"""Sections 5.3 and 6: the cubic workspace (37)-(39), Propositions 1-2, the Corollary, the three
strategies of Table 3, the numeric example, Table 4 and the prototype.

Closed forms (exact, in mu) come from the Q-axis technique and `global_indices`; the
propositions, which the paper proves by "comparing singular values", are proved by the
certificates read in `certified`, and checked here, as a second line of evidence, by sampling
the boundary and interior of each cube and joint box with numpy functions lambdified from the
derived expressions (independent of the runtime). The test suite checks the same statements by
brute force over Hypothesis-drawn mu.
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import cache

import numpy as np
import sympy as sp

from . import certified, jacobian, kinematics, numeric, printed
from . import critical_points as cp
from . import global_indices as gi
from .claims import Claim, check_equal, compare, rounds_to, text, verdict_from
from .model import L, P, chi

SECTION_CUBE, SECTION_EXAMPLE = "5.3", "6"
mu = printed.mu
GRID = 31  # samples per face edge in the numeric checks
MU_GRID = tuple(np.round(np.linspace(0.2, 0.95, 11), 4))


# --------------------------------------------------------------------------- closed forms


@cache
def qaxis() -> dict[str, sp.Expr]:
    """Q-axis technique for the symmetric bounds (eq. 16): chi1, chi2 and the vertices Q+, Q-."""
    _, p_of_chi, rho_of_chi = (e.subs(L, 1) for e in jacobian.qaxis_parametrisation())
    chi1, chi2 = (mu - 1) / 2, sp.Min(1 - mu, (1 / mu - 1) / 2)
    return {
        "chi1": chi1,
        "chi2": chi2,
        "rho_Q+": rho_of_chi.subs(chi, chi1),
        "rho_Q-": rho_of_chi.subs(chi, chi2),
        "p_Q+": p_of_chi.subs(chi, chi1),
        "p_Q-": p_of_chi.subs(chi, chi2),
    }


def unit_design(strategy: int, value: sp.Expr) -> dict[str, sp.Expr]:
    """rho_min, rho_max, p_min, p_max of the unit manipulator for strategy 1, 2, 3 (Table 3) at mu = value."""
    q = {k: sp.nsimplify(v.subs(mu, value)) if value.is_Rational else v.subs(mu, value) for k, v in qaxis().items()}
    if strategy == 1:
        return {"rho_min": q["rho_Q-"], "rho_max": 1 + q["p_Q+"], "p_min": q["p_Q-"], "p_max": q["p_Q+"]}
    if strategy == 2:
        return {"rho_min": q["rho_Q-"], "rho_max": q["rho_Q+"], "p_min": q["p_Q-"], "p_max": q["rho_Q+"] - 1}
    lim = gi.symmetric_limits()
    rho_min = sp.Max(lim["Q-"], lim["R-"]).subs(mu, value)
    return {"rho_min": rho_min, "rho_max": q["rho_Q+"], "p_min": cp.coordinate_of_limit("Q").subs(cp.r, rho_min), "p_max": q["rho_Q+"] - 1}


def _q_vertex_factors(p: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """(smallest, largest) transmission factor at the Q-axis point with coordinate p: 1/(1+2chi), 1/(1-chi)."""
    c = jacobian.qaxis_parametrisation()[0].subs(L, 1).subs(jacobian.q, p)
    a, b = 1 / (1 + 2 * c), 1 / (1 - c)
    return sp.Min(a, b), sp.Max(a, b)


def joint_space_range(rho_min: sp.Expr, rho_max: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """mu over W_rho from the critical points (exact above rho_RQ, claims eq27, eq29)."""
    mus = gi.point_mu()
    low = sp.Min(mus["Q-"].subs(gi.rho_min, rho_min), mus["Q+ min"].subs(gi.rho_max, rho_max))
    high = sp.Max(mus["R- max"].subs(gi.rho_min, rho_min), mus["Q+ max"].subs(gi.rho_max, rho_max))
    return low, high


def cube_range(p_min: sp.Expr, p_max: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """mu over the cube from its Q-axis vertices (Proposition 1, checked numerically in claim prop1)."""
    (a, b), (c, d) = _q_vertex_factors(p_min), _q_vertex_factors(p_max)
    return sp.Min(a, c), sp.Max(b, d)


# --------------------------------------------------------------------------- numeric sampling (numpy)


def _box_points(lo: float, hi: float, sum_max: float | None = None) -> np.ndarray:
    """Boundary grids of the box [lo, hi]^3 (faces, with edges and vertices) and a coarse interior grid;
    with sum_max, the points of the box with coordinate sum <= sum_max plus the grid on the plane sum = sum_max."""
    u = np.linspace(lo, hi, GRID)
    a, b = (m.ravel() for m in np.meshgrid(u, u))
    faces = [np.insert(np.stack([a, b], -1), axis, fixed, axis=1) for axis in range(3) for fixed in (lo, hi)]
    v = np.linspace(lo, hi, 11)
    interior = np.stack(np.meshgrid(v, v, v), -1).reshape(-1, 3)
    points = np.concatenate([*faces, interior])
    if sum_max is not None:
        points = points[points.sum(axis=1) <= sum_max + 1e-12]
        c = sum_max - a - b
        points = np.concatenate([points, np.stack([a, b, c], -1)[(c >= lo) & (c <= hi)]])
    return points


def sampled_cube(p_min: float, p_max: float) -> tuple[float, float, float, float]:
    """(lowest factor, highest factor, lowest joint value, highest joint value) over samples of the cube."""
    ik = numeric.model()[0]
    p = _box_points(p_min, p_max)
    rho = np.stack(ik(*p.T), -1)
    f = numeric.factors(p, rho)
    return float(f[:, 0].min()), float(f[:, -1].max()), float(rho.min()), float(rho.max())


def sampled_joint_box(lo: float, hi: float, sum_max: float | None = None) -> tuple[float, float, float]:
    """(lowest factor, highest factor, lowest assembly margin) over samples of the joint box (and constraint)."""
    _, dk, margin, _ = numeric.model()
    rho = _box_points(lo, hi, sum_max)
    m = margin(*rho.T)
    reachable = m > 0
    p = np.stack(dk(*rho[reachable].T), -1)
    f = numeric.factors(p, rho[reachable])
    return float(f[:, 0].min()), float(f[:, -1].max()) if reachable.all() else float("inf"), float(m.min())


# --------------------------------------------------------------------------- claims


def claims() -> Iterator[Claim]:
    yield from _cube_claims()
    yield from _proposition_claims()
    yield _table3_claim()
    yield from _example_claims()


def _cube_claims() -> Iterator[Claim]:
    yield verdict_from(
        "eq37",
        SECTION_CUBE,
        "The symmetric specification on the cube W_p",
        "min_{p in W_p} {mu_min(p), 1/mu_max(p)} >= mu",
        "(15) with [mu, 1/mu] over the p-bounded cube p_x, p_y, p_z in [p_min, p_max]",
        holds=True,
        method="symbolic",
        evidence="a definition, (35) with W_rho replaced by the cube",
    )
    q = qaxis()
    domain = {mu: (sp.Rational(1, 10), sp.Rational(95, 100))}
    yield compare(
        "eq38",
        SECTION_CUBE,
        "Joint values of the cube's vertices Q+, Q- for the bounds [mu, 1/mu]",
        sp.Matrix([printed.EQ38["Q+"], *printed.EQ38["Q-"]]),
        sp.Matrix([q["rho_Q+"], gi.rho_q_of_chi().subs(chi, (1 / mu - 1) / 2), gi.rho_q_of_chi().subs(chi, 1 - mu)]),
        derivation=(
            "Q-axis technique (16) with [mu, 1/mu]: chi1 = (mu-1)/2, chi2 = min{(1/mu-1)/2, 1-mu}; rho(Q+) = rho(chi1), "
            "rho(Q-) = rho(chi2) = max of rho at the two candidates since rho(chi) decreases (eq7-monotone)"
        ),
        domain=domain,
    )
    # (39): joint range of the cube [p_min, p_max]^3 is [p_min + sqrt(1 - 2 max(p_min^2, p_max^2)), p_max + 1]
    a, b = sp.symbols("a b", real=True)
    low_corner = cp.pose("Q")[1][0].subs(cp.a, a)
    s_point = cp.pose("S")[1][0].subs(cp.a, b)
    gap = sp.simplify((1 + q["p_Q+"]) - q["rho_Q+"])
    outside = [sp.N(gap.subs(mu, v)) for v in (sp.Rational(1, 5), sp.Rational(1, 2), sp.Rational(9, 10))]
    dominated = sp.simplify(sp.Abs(q["p_Q-"].subs(mu, sp.Rational(1, 2))) - q["p_Q+"].subs(mu, sp.Rational(1, 2)))
    yield verdict_from(
        "eq39",
        SECTION_CUBE,
        "The cube with vertices Q+, Q- maps into rho in [rho(Q-), p(Q+) + 1], and p(Q+) + 1 > rho(Q+)",
        printed.EQ39,
        f"min joint = {text(low_corner)} at a = p_min (vertex Q-); max joint = {text(s_point)} at b = p_max (face point S+)",
        holds=all(v > 0 for v in outside) and dominated >= 0,
        method="symbolic",
        evidence=(
            "on the cube, rho_x = p_x + sqrt(1 - p_y^2 - p_z^2) is smallest at p_x = p_min with |p_y|, |p_z| largest, which is "
            "Q- when |p_min| >= p_max (true for the symmetric bounds: chi2 >= |chi1| since 1 - mu and (1/mu - 1)/2 both exceed "
            f"(1 - mu)/2; at mu = 1/2 |p_min| - p_max = {text(dominated)}), and largest at p_x = p_max, p_y = p_z = 0, i.e. p_max + 1; "
            f"(1 + p(Q+)) - rho(Q+) = {text(gap)} evaluates to {[f'{float(v):.4f}' for v in outside]} at mu = 1/5, 1/2, 9/10"
        ),
    )
    threshold = gi.strategy1_threshold()
    check = check_equal(printed.STRATEGY1_THRESHOLD, threshold)
    yield verdict_from(
        "sec5.3-threshold",
        SECTION_CUBE,
        "Strategy 1 puts parallel singularities in W_rho for mu <= 1 - sqrt(sqrt(1.5) - 1) ~ 0.53",
        printed.STRATEGY1_THRESHOLD,
        threshold,
        holds=check.equal,
        method=check.method,
        evidence=(
            "1 + p(Q+) = sqrt(3/2) (the flat singularity P2 on the Q-axis, Table 1) solved for mu with p(Q+) = p((mu-1)/2); "
            f"W_rho is singular-free iff rho_max < sqrt(3/2) (claim sec5.2-singular-free); printed vs derived: {check.evidence}"
        ),
    )
    star = gi.constants()["mu_star"][0]
    yield verdict_from(
        "sec5.3-strategy2-0.54",
        SECTION_CUBE,
        "Strategy 2: W_rho out of specification (outside the cube) iff mu < 0.54",
        f"out of specification if mu < {printed.STRATEGY2_THRESHOLD}",
        f"W_rho = Q-axis joint limits meets [mu, 1/mu] iff rho(Q-) >= the R- bound of (36b), i.e. mu >= mu* = {gi.digits(star, 10)}",
        holds=rounds_to(gi.digits(star, 10), printed.STRATEGY2_THRESHOLD),
        method="symbolic",
        evidence=(
            "strategy 2 keeps the Q-axis limits of (38); for mu > 1/2 the Q- bound (3mu-1)/sqrt(6mu^2-4mu+2) of (38) is the "
            "larger, and it is below the R- bound of (36b) exactly for mu < mu* (claim mu-star), where mu_max(R-) > 1/mu"
        ),
    )


def _proposition_claims() -> Iterator[Claim]:
    rows1, rows2, rowsc, ok1, ok2, okc = [], [], [], True, True, True
    tolerance = 1e-9
    for m in MU_GRID:
        value = sp.Float(m, 30)
        s1, s2, s3 = (unit_design(k, value) for k in (1, 2, 3))
        # Proposition 1: the cube with vertices Q+, Q- (strategy 1's cube) stays within [mu, 1/mu]
        low, high, *_ = sampled_cube(float(s1["p_min"]), float(s1["p_max"]))
        ok1 &= low >= m * (1 - tolerance) and high <= (1 / m) * (1 + tolerance)
        rows1.append(f"{m}: [{low:.6f}, {high:.6f}]")
        # Proposition 2: the cube [p(Q-), rho(Q+) - 1] fits W_rho of the Q-axis limits, and a grown one does not
        lo, hi = float(s2["rho_min"]), float(s2["rho_max"])
        _, _, rmin, rmax = sampled_cube(float(s2["p_min"]), float(s2["p_max"]))
        fits = rmin >= lo - 1e-12 and rmax <= hi + 1e-12
        eps = 1e-4
        _, _, gmin, _ = sampled_cube(float(s2["p_min"]) - eps, float(s2["p_max"]))
        _, _, _, gmax = sampled_cube(float(s2["p_min"]), float(s2["p_max"]) + eps)
        ok2 &= fits and gmin < lo and gmax > hi
        rows2.append(f"{m}: fits {fits}, grown down leaves {gmin < lo}, grown up leaves {gmax > hi}")
        # Corollary: strategy 3's W_rho meets the bounds, and so does its cube
        jl, jh, _ = sampled_joint_box(float(s3["rho_min"]), float(s3["rho_max"]))
        cl, ch, *_ = sampled_cube(float(s3["p_min"]), float(s3["p_max"]))
        okc &= jl >= m * (1 - tolerance) and jh <= (1 / m) * (1 + tolerance) and cl >= jl - tolerance and ch <= jh + tolerance
        rowsc.append(f"{m}: W_rho [{jl:.6f}, {jh:.6f}], cube [{cl:.6f}, {ch:.6f}]")
    sampling = f"sampled on {GRID}x{GRID} grids per face and an 11^3 interior grid, mu in {MU_GRID[0]}..{MU_GRID[-1]} ({len(MU_GRID)} values)"
    yield certified.proposition_claim(
        "prop1",
        SECTION_CUBE,
        "Proposition 1: bounds [mu, 1/mu] at Q+, Q- hold throughout the cube with those vertices (and vice versa)",
        "if mu(p) in [mu, 1/mu] at Q+, Q- then throughout W_p with vertices Q+, Q- (and vice versa)",
        ok1,
        f"{sampling}; range over each cube: " + "; ".join(rows1) + ". The converse holds since Q+, Q- are vertices of the cube",
    )
    yield certified.proposition_claim(
        "prop2",
        SECTION_CUBE,
        "Proposition 2: the largest cube in W_rho(Q+, Q-) has vertices Q*+ and Q-, p(Q*+) = rho(Q+) - 1",
        "largest cube enclosed in W_rho has vertices Q*+ in [Q+Q-] and Q-, p(Q*+) = rho(Q+) - 1",
        ok2,
        f"{sampling}, joint values of the cube by (3): " + "; ".join(rows2) + ". Placements off the diagonal are checked in the tests",
    )
    yield certified.proposition_claim(
        "corollary",
        SECTION_CUBE,
        "Corollary: bounds satisfied within W_rho(Q+, Q-) hold within the cube with vertices Q*+, Q-",
        "if [mu, 1/mu] holds in W_rho(Q+, Q-) then in W_p(Q*+, Q-), p(Q*+) = rho(Q+) - 1",
        okc,
        f"{sampling}: " + "; ".join(rowsc),
    )


def _step_one_vertices(strategy: int) -> dict[sp.Expr, sp.Expr]:
    """Table 3, step (i): the vertices Q+, Q- of each strategy as closed forms in mu.

    Strategies 1 and 2 take them from the Q-axis technique (16); strategy 3 from the bounds (38)
    over the whole W_rho, whose Q- is the larger of the Q- and R- bounds.
    """
    if strategy in (1, 2):
        q = qaxis()
        return {printed.rho_Qp: q["rho_Q+"], printed.rho_Qm: q["rho_Q-"], printed.p_Qp: q["p_Q+"], printed.p_Qm: q["p_Q-"]}
    lim = gi.symmetric_limits()
    vertex = cp.coordinate_of_limit("Q")
    rho_minus = sp.Max(lim["Q-"], lim["R-"])
    return {printed.rho_Qp: lim["Q+"], printed.rho_Qm: rho_minus, printed.p_Qp: vertex.subs(cp.r, lim["Q+"]), printed.p_Qm: vertex.subs(cp.r, rho_minus)}


def _table3_row(strategy: int) -> list[sp.Expr]:
    """(rho_min, rho_max, p_min, p_max) of a strategy from the geometry, not from Table 3.

    Strategy 1 keeps the cube with vertices Q+, Q- and takes the joint range it spans by (3):
    its smallest value at the vertex Q- and its largest at the face point (p(Q+), 0, 0) (eq. 39).
    Strategies 2 and 3 keep the joint limits of Q+, Q- and the largest cube inside them (Proposition 2):
    its upper vertex has the coordinate of the face point S+ at rho_max, by (1).
    """
    v = _step_one_vertices(strategy)
    ik_x = kinematics.inverse_kinematics().subs(dict.fromkeys(kinematics.S, 1)).subs(L, 1)[0]

    def at(point: tuple[sp.Expr, ...]) -> sp.Expr:
        return ik_x.subs(dict(zip(P, point)))

    p_minus, p_plus = v[printed.p_Qm], v[printed.p_Qp]
    if strategy == 1:
        return [at((p_minus, p_minus, p_minus)), at((p_plus, 0, 0)), p_minus, p_plus]
    return [v[printed.rho_Qm], v[printed.rho_Qp], p_minus, cp.coordinate_of_limit("S").subs(cp.r, v[printed.rho_Qp])]


def _table3_claim() -> Claim:
    paper = sp.Matrix([list(printed.TABLE3[k][0]) for k in (1, 2, 3)])
    substituted = sp.Matrix([[e.subs(_step_one_vertices(k)) for e in printed.TABLE3[k][0]] for k in (1, 2, 3)])
    derived = sp.Matrix([_table3_row(k) for k in (1, 2, 3)])
    check = check_equal(substituted, derived, {mu: (sp.Rational(1, 5), sp.Rational(95, 100))})
    threshold_values = {1: sp.N(gi.strategy1_threshold(), 20), 2: gi.digits(gi.constants()["mu_star"][0], 20)}
    thresholds = {k: rounds_to(threshold_values[k], printed.TABLE3_THRESHOLDS[k]) for k in (1, 2)}
    half = {k: [float(sp.N(e.subs(mu, printed.SEC6_MU))) for e in derived.row(k - 1)] for k in (1, 2, 3)}
    return verdict_from(
        "table3",
        SECTION_CUBE,
        "Table 3: joint limits and cube of the three strategies, from the vertices Q+, Q- of step (i)",
        paper,
        derived,
        holds=check.equal and all(thresholds.values()),
        method=check.method,
        evidence=(
            "rows (rho_min, rho_max, p_min, p_max) for strategies 1-3; printed rows with Q+, Q- of step (i) substituted "
            "(Q-axis technique (16) for #1, #2; the W_rho bounds (38) for #3) vs the geometry: #1 the joint range of the "
            "cube by (3) at Q- and at (p(Q+), 0, 0), #2 and #3 the largest cube inside the joint limits (S+ coordinate by (1)); "
            f"{check.evidence}. Remarks: strategy 1's threshold {float(threshold_values[1]):.6f} rounds to "
            f"{printed.TABLE3_THRESHOLDS[1]} ({thresholds[1]}; claim sec5.3-threshold), strategy 2's mu* = "
            f"{float(threshold_values[2]):.6f} rounds to {printed.TABLE3_THRESHOLDS[2]} ({thresholds[2]}; claim "
            "sec5.3-strategy2-0.54); the remarks on the specifications are claims prop1, prop2 and corollary. "
            "Rows #2 and #3 print the same formulas: they differ only in step (i), where #3 raises rho(Q-) to the R- bound "
            "for mu < mu*. At mu = 1/2: " + "; ".join(f"#{k} " + ", ".join(f"{x:.4f}" for x in row) for k, row in half.items())
        ),
    )


def _numbers(value) -> str:
    return f"{float(value):.6f}"


def _example_claims() -> Iterator[Claim]:
    half = printed.SEC6_MU
    designs = {k: unit_design(k, half) for k in (1, 2, 3)}
    q = designs[2]
    spaces = {
        "J-Space0": ((q["rho_min"], q["rho_max"]), joint_space_range(q["rho_min"], q["rho_max"])),
        "C-Space0": ((designs[1]["p_min"], designs[1]["p_max"]), cube_range(designs[1]["p_min"], designs[1]["p_max"])),
        "J-Space1": ((designs[1]["rho_min"], designs[1]["rho_max"]), (joint_space_range(q["rho_min"], q["rho_max"])[0], sp.oo)),
        "C-Space2": ((designs[2]["p_min"], designs[2]["p_max"]), cube_range(designs[2]["p_min"], designs[2]["p_max"])),
        "J-Space3": ((designs[3]["rho_min"], designs[3]["rho_max"]), joint_space_range(designs[3]["rho_min"], designs[3]["rho_max"])),
        "C-Space3": ((designs[3]["p_min"], designs[3]["p_max"]), cube_range(designs[3]["p_min"], designs[3]["p_max"])),
    }
    for name, ((lo, hi), (mlo, mhi)) in spaces.items():
        (plo, phi), pwidth, (pmlo, pmhi) = printed.SEC6[name]
        values = [sp.N(v, 20) for v in (lo, hi, hi - lo, mlo)] + [mhi if mhi == sp.oo else sp.N(mhi, 20)]
        wanted = [plo, phi, pwidth, pmlo, pmhi]
        agree = [rounds_to(v if v != sp.oo else float("inf"), w) for v, w in zip(values, wanted)]
        wrong = [f"{w} (derived {_numbers(v) if v != sp.oo else 'inf'})" for v, w, a in zip(values, wanted, agree) if not a]
        singular = name == "J-Space1" and sp.N(hi) > sp.sqrt(sp.Rational(3, 2))
        yield verdict_from(
            f"sec6-{name}",
            SECTION_EXAMPLE,
            f"Section 6, {name}: range, width and transmission factors (mu in [0.5, 2])",
            f"[{plo}, {phi}], width {pwidth}, mu in [{pmlo}, {pmhi}]",
            f"[{text(sp.nsimplify(lo))}, {text(sp.nsimplify(hi))}] = [{_numbers(lo)}, {_numbers(hi)}], width {_numbers(hi - lo)}, "
            f"mu in [{_numbers(mlo)}, {'inf' if mhi == sp.oo else _numbers(mhi)}]",
            holds=all(agree),
            method="symbolic",
            corrected="; ".join(wrong) or None,
            evidence=(
                "closed forms of Table 3 at mu = 1/2; the mu range from the critical points (W_rho: Q-, Q+, R-, exact above rho_RQ; "
                "cube: its Q-axis vertices, Proposition 1), cross-checked by brute force in tests/test_design.py"
                + ("; W_rho contains the flat singularity (rho_max > sqrt(3/2)), so mu_max is unbounded" if singular else "")
                + (". The printed label 'mu(W_p)' of J-Space0 must read mu(W_rho): [0.50, 2.16] is the joint space's range" if name == "J-Space0" else "")
            ),
        )
    # the software constraint of strategy 1
    s1 = designs[1]
    sum_max = float(3 * q["rho_max"])
    low, high, margin = sampled_joint_box(float(s1["rho_min"]), float(s1["rho_max"]), sum_max)
    plow, phigh = printed.SEC6_SOFTWARE_LIMIT[1]
    small = unit_design(1, sp.Rational(1, 4))  # the same remedy for mu = 1/4
    small_margin = sampled_joint_box(float(small["rho_min"]), float(small["rho_max"]), float(3 * unit_design(2, sp.Rational(1, 4))["rho_max"]))[2]
    yield verdict_from(
        "sec6-software-limit",
        SECTION_EXAMPLE,
        "Strategy 1: the software limit rho_x + rho_y + rho_z <= 3 rho(Q+) removes the singularities and restores [0.50, 2.16]",
        f"rho_x + rho_y + rho_z <= {printed.SEC6_SOFTWARE_LIMIT[0]}: singularity-free, mu in [{plow}, {phigh}]",
        f"lowest assembly margin {margin:.6f} > 0; mu in [{low:.6f}, {high:.6f}]",
        holds=margin > 0 and rounds_to(low, plow) and rounds_to(high, phigh),
        method="numeric",
        evidence=(
            f"J-Space1 cut by the plane, sampled on {GRID}x{GRID} face and plane grids and an interior grid; the runtime's refined "
            f"search gives the same to 1e-4 (tests). Not general: for mu = 1/4 the same limit leaves assembly margin {small_margin:.4f} "
            "<= 0 (singular points remain); the runtime finds the remedy failing below mu ~ 0.293"
        ),
    )
    yield from _table4_claims(designs)


def _bound(value: sp.Expr) -> str:
    return "inf" if value == sp.oo else f"{float(sp.N(value)):.4f}"


def _scale(design: dict[str, sp.Expr]) -> sp.Expr:
    """eta = c / delta_p for c = 1: the link length that makes the unit design's cube edge equal to c."""
    return 1 / (design["p_max"] - design["p_min"])


def _table4_claims(designs: dict[int, dict[str, sp.Expr]]) -> Iterator[Claim]:
    etas = {k: _scale(d) for k, d in designs.items()}
    stated = {k: 1 / (d["rho_max"] - d["rho_min"]) for k, d in designs.items()}
    printed_etas = printed.SEC6_ETA[1]
    match_delta_p = all(rounds_to(sp.N(etas[k], 20), printed_etas[k - 1]) for k in etas)
    match_delta_rho = all(rounds_to(sp.N(stated[k], 20), printed_etas[k - 1]) for k in stated)
    yield verdict_from(
        "sec6-scaling",
        SECTION_EXAMPLE,
        "The scaling factor eta = c/delta_rho (1.553, 1.704, 1.764 for c = 1)",
        f"eta = {printed.SEC6_ETA[0]} = {', '.join(printed_etas)}",
        f"c/delta_rho = {', '.join(_numbers(v) for v in stated.values())}; c/delta_p = {', '.join(_numbers(v) for v in etas.values())}",
        holds=match_delta_rho,
        method="symbolic",
        corrected="eta = c/delta_p (the cube edge over the normalised Cartesian edge), which gives the printed values" if match_delta_p else None,
        evidence="both rules evaluated on the closed-form unit designs at mu = 1/2; only c/delta_p reproduces the printed values and Table 4",
    )
    rows, wrong = [], []
    for k, d in designs.items():
        eta = etas[k]
        lo, hi = d["rho_min"], d["rho_max"]
        cube_mu = cube_range(d["p_min"], d["p_max"])
        joint_mu = None if k == 1 else joint_space_range(lo, hi)
        derived = [eta, eta * lo, eta * hi, eta * (hi - lo), 1 / (eta * (hi - lo)), *cube_mu]
        wanted = [*printed.TABLE4[k][:5], *printed.TABLE4[k][5]]
        if joint_mu is not None:
            derived += list(joint_mu)
            wanted += list(printed.TABLE4[k][6])
        names = ["L", "rho_min", "rho_max", "delta_rho", "c/delta_rho", "mu(W_p) min", "mu(W_p) max", "mu(W_rho) min", "mu(W_rho) max"]
        for n, v, w in zip(names, derived, wanted):
            if not rounds_to(sp.N(v, 20), w):
                wrong.append(f"#{k} {n}: printed {w}, derived {sp.N(v, 8)}")
        rows.append(f"#{k}: " + ", ".join(f"{n} {float(sp.N(v)):.5f}" for n, v in zip(names, derived)) + ("; W_rho singular" if k == 1 else ""))
    yield verdict_from(
        "table4",
        SECTION_EXAMPLE,
        "Table 4: parameters and performances for W_p = 1 x 1 x 1 and 0.5 <= mu <= 2.0",
        "; ".join(f"#{k}: " + ", ".join(map(str, v[:5])) for k, v in printed.TABLE4.items()),
        "; ".join(rows),
        holds=not wrong,
        method="symbolic",
        corrected="; ".join(wrong) or None,
        evidence="closed-form unit designs scaled by eta = c/delta_p; mu ranges from the critical points (brute-force checked in the tests)",
    )
    prototype = printed.PROTOTYPE
    cube = prototype["cube"]
    lengths = [cube * etas[k] for k in (1, 2, 3)]
    s1 = designs[1]
    derived = {
        "L": lengths,
        "rho_min": cube * etas[1] * s1["rho_min"],
        "rho_max": cube * etas[1] * s1["rho_max"],
        "3rho_Q": cube * etas[1] * 3 * designs[2]["rho_max"],
    }
    checks = [rounds_to(sp.N(v, 20), w) for v, w in zip(lengths, prototype["L"])]
    checks += [rounds_to(sp.N(derived[k], 20), prototype[k]) for k in ("rho_min", "rho_max", "3rho_Q")]
    yield verdict_from(
        "sec6-prototype",
        SECTION_EXAMPLE,
        "The prototype: 200 mm cube, [0.5, 2]: links 310.6, 340.9, 352.8 mm; rho in [126.8, 383.8] mm; 3 rho_Q = 1098.1 mm",
        f"L = {', '.join(prototype['L'])} mm; rho_min = {prototype['rho_min']}, rho_max = {prototype['rho_max']}, 3rho_Q = {prototype['3rho_Q']} mm",
        f"L = {', '.join(f'{float(v):.3f}' for v in lengths)} mm; rho_min = {float(derived['rho_min']):.3f}, "
        f"rho_max = {float(derived['rho_max']):.3f}, 3rho_Q = {float(derived['3rho_Q']):.3f} mm",
        holds=all(checks),
        method="symbolic",
        corrected=None if all(checks) else "see derived",
        evidence="Table 3 at mu = 1/2 scaled by 200 mm/delta_p; strategy 1 for the joint limits and the software constraint",
    )
    shorter = 1 - lengths[0] / lengths[2]
    yield verdict_from(
        "sec6-12-percent",
        SECTION_EXAMPLE,
        "Strategy 1 gives links about 12% shorter than strategy 3",
        f"about {printed.SEC6_SHORTER} shorter",
        f"1 - L1/L3 = {float(shorter):.5f}",
        holds=rounds_to(sp.N(shorter, 20), printed.SEC6_SHORTER),
        method="symbolic",
        evidence="ratio of the closed-form link lengths",
    )
    q_axis_low = joint_space_range(designs[2]["rho_min"], designs[2]["rho_max"])[0]  # strategy 1 keeps rho_min of Q-
    ranges = {k: (q_axis_low, sp.oo) if k == 1 else joint_space_range(d["rho_min"], d["rho_max"]) for k, d in designs.items()}
    ordered = sorted(designs, key=lambda k: float(etas[k]))
    nested = all(
        sp.N(ranges[a][0]) <= sp.N(ranges[b][0]) and (ranges[a][1] == sp.oo or sp.N(ranges[a][1]) >= sp.N(ranges[b][1]))
        for a, b in zip(ordered, ordered[1:])
    )
    yield verdict_from(
        "sec6-range-shrinks",
        SECTION_EXAMPLE,
        "The transmission range outside the cube shrinks monotonically as the link length grows",
        "the range is decreased monotonously while the manipulator link length is increased",
        "; ".join(f"#{k}: L = {float(etas[k]):.4f}, mu(W_rho) = [{_bound(ranges[k][0])}, {_bound(ranges[k][1])}]" for k in ordered),
        holds=nested,
        method="symbolic",
        evidence="the three designs of Table 4 ordered by L; each W_rho range is contained in the previous one",
    )
    points = {k: (float(etas[k]), float(sp.N(ranges[k][0])), float("inf") if ranges[k][1] == sp.oo else float(sp.N(ranges[k][1]))) for k in designs}

    def dominates(a, b):  # L smaller, mu_min larger, mu_max smaller are better
        better_or_equal = a[0] <= b[0] and a[1] >= b[1] and a[2] <= b[2]
        return better_or_equal and a != b

    undominated = not any(dominates(points[a], points[b]) for a in points for b in points if a != b)
    yield verdict_from(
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


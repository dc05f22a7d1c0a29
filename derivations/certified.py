"""Claims proved by rigorous enclosure, read from the checked-in derivations/certificates.json.

The certificates are computed by python-flint's arb ball arithmetic in the runtime
(`orthoglide certify --record derivations/certificates.json`, several minutes); the derivations only
read them, so `python -m derivations [--check]` stays fast and never reruns a branch and bound
(the test suite and CI re-verify the propositions' leaves with `orthoglide certify --check`, and
compare the rest with reruns). Verdicts are computed here from the certificate content: the
constants against the derivations' own 75-digit values, the propositions from their leaves and
their undecided and refuted boxes (undecided boxes make the verdict undecided, not
domain-restricted: they are neither proved nor refuted), and the branch conditions of Section
5.2 by evaluating each printed condition at the certified grid points and comparing the branch
it picks with where the certified extreme lies.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from fractions import Fraction
from functools import cache
from pathlib import Path

import mpmath
import sympy as sp

from . import critical_points as cp
from . import global_indices as gi
from . import printed
from .claims import CONFIRMED, NOT_REPRODUCED, UNDECIDED, Claim, verdict_from

SOURCE = Path(__file__).resolve().parent / "certificates.json"
WIDTH = Fraction(1, 10**40)
RECORD = "orthoglide certify --record derivations/certificates.json"
CHECK = "orthoglide certify --check derivations/certificates.json"
PREMISE = {
    "prop1": (
        "the vertex leaves expand from Q+ or Q- and use the hypothesis that the bounds hold there, which the vertices "
        "of the Q-axis technique meet by construction (claim eq16-range)"
    ),
    "corollary": (
        "the vertex leaves expand from Q- or Q*+ and use the hypothesis that the bounds hold within W_rho(Q+, Q-), "
        "which holds both (Q*+ lies on the Q-axis between Q- and Q+)"
    ),
    "prop2": "the lemma leaves use the closed forms rho(Q-) = p(Q-) + sqrt(1 - 2 p(Q-)^2) and rho(Q+) = p(Q*+) + 1 (claim certificate-largest-cube)",
}


@cache
def _record() -> dict:
    return json.loads(SOURCE.read_text(encoding="utf-8"))


def claims() -> Iterator[Claim]:
    data = _record()
    yield _constants_claim(data["constants"])
    yield _singularity_claim(data["singularity"])
    yield from _section_claims(data["sections"]) if "sections" in data else ()


def proposition_claim(kind: str, section: str, title: str, paper: str, sampled_holds: bool, sampled: str) -> Claim:
    """The claim of Proposition 1, 2 or the Corollary: its certificate (derivations/certificates.json), then the sampling.

    Confirmed, with the domain named, when the certificate covers its mu range with no undecided or refuted box
    (and the sampling agrees); a certified counterexample makes it not reproduced; undecided boxes make it undecided.
    """
    c = _record()[kind]
    lo, hi = c["mu_range"]
    domain = f"mu in [{lo}, {hi}] ({float(Fraction(lo)):g} to {float(Fraction(hi)):.7g})"
    tests = ", ".join(f"{k} {v}" for k, v in c["by_test"].items())
    complete = c["holds"] and not c["undecided"] and not c["refuted"] and c["certified"] == len(c["leaves"])
    derived = (
        f"certified for {domain}: {c['certified']} leaves ({tests}), {len(c['undecided'])} undecided, {len(c['refuted'])} refuted"
    )
    evidence = (
        f"branch and bound ({RECORD}): {c['statement']}; boxes {c['box']}; {c['symmetry']}; "
        + (f"{c['branches']}; " if "branches" in c else "")
        + f"{c['boxes_processed']} boxes "
        f"processed, depth {c['depth']}; every leaf is listed as exact rationals with the test that closed it and is "
        f"re-verified without searching by {CHECK} (run by the test suite); {PREMISE[kind]}. Second line of evidence: {sampled}"
    )
    if c["refuted"]:
        verdict, where = NOT_REPRODUCED, None
        evidence += f". Counterexamples: {json.dumps(c['refuted'])[:400]}"
    elif complete and sampled_holds:
        verdict, where = CONFIRMED, domain
    else:
        verdict, where = UNDECIDED, f"{domain}, except the {len(c['undecided'])} undecided boxes the record lists"
        evidence += f". Not complete: {len(c['undecided'])} undecided boxes (neither proved nor refuted)"
    return Claim(id=kind, section=section, title=title, paper=paper, derived=derived, method="certified", verdict=verdict, evidence=evidence, domain=where)


def _singularity_claim(reports: list[dict]) -> Claim:
    """Table 4 / Section 6: W_rho of strategy 1 singular, regular under its software limit; strategies 2, 3 regular."""
    state = {r["label"]: r for r in reports}
    expected = {"strategy 1": False, "strategy 1, software limit": True, "strategy 2": True, "strategy 3": True}
    holds = set(state) == set(expected) and all(state[k]["regular"] is v and (v or state[k]["singular_point"]) for k, v in expected.items())
    def outcome(r: dict) -> str:
        if r["regular"]:
            return "regular"
        if r["singular_point"]:
            return "singular, assembly margin < 0 at rho = (" + ", ".join(f"{float(Fraction(v)):.6f}" for v in r["singular_point"]) + ")"
        return "undecided"

    rows = [f"{k}: {outcome(r)} ({r['boxes_processed']} boxes, {r['undecided']} undecided)" for k, r in state.items()]
    return verdict_from(
        "sec6-singularity-certified",
        "6",
        "The prototype's joint spaces: strategy 1 singular, singularity-free under its software limit; strategies 2, 3 singularity-free",
        "Table 4: mu(W_rho) 'singularity' for #1, finite for #2, #3; the software limit rho_x + rho_y + rho_z <= 3 rho(Q+) removes the singularities",
        "; ".join(rows),
        holds=holds,
        method="certified",
        evidence=(
            f"arb branch and bound ({RECORD}) over the unit joint boxes of mu = 1/2, the design's binary64 limits taken exactly: "
            "on every box of a cover of the set the assembly margin (B^2 - 4AC)/B^2 = 1 - G of eq. (4) is proved > 0 (no parallel "
            "singularity, det J^-1 != 0) and the axial parts p_i - rho_i of the bars < 0 (no serial singularity), Taylor models of "
            "the generated expressions; boxes off the set (beyond the software limit, or off rho_x <= rho_y <= rho_z by symmetry) "
            "dropped. A singular set is shown by a point of the set itself (inside the box, within the limit) where the margin is "
            "certainly negative: the margin is 4 at rho = (1, 1, 1), so it vanishes in between (strategy 1: the corner "
            "(rho_max, rho_max, rho_max))"
        ),
    )


def _constants_claim(enclosures: dict[str, dict[str, str]]) -> Claim:
    values = gi.constants()
    rows, ok = [], True
    with mpmath.workdps(gi.DIGITS + 15):
        for name, e in enclosures.items():
            lower, upper = Fraction(e["lower"]), Fraction(e["upper"])
            inside = mpmath.mpf(e["lower"]) <= values[name][0] <= mpmath.mpf(e["upper"])
            narrow = upper - lower < WIDTH
            ok &= inside and narrow
            rows.append(f"{name} in [{e['lower']}, {e['upper']}] (width {e['width']}; derived value inside: {inside}): {e['method']}")
    missing = set(values) - set(enclosures)
    decimals = min(len(e["lower"].split(".")[1]) for e in enclosures.values())
    return verdict_from(
        "constants-certified",
        "5.2",
        "The named constants enclosed in certified balls of width below 1e-40",
        "mu* ~ 0.5387, rho_SR, rho_RQ, mu_min at both, rho_min(mu*), rho_max(mu*), strategy 1's threshold",
        "; ".join(rows),
        holds=ok and not missing,
        method="certified",
        evidence=(
            f"arb ball arithmetic at 256 bits ({RECORD}): interval Newton N(X) = m - f(m)/f'(X) with f' enclosed by "
            f"arb_series; 0 not in f'(X) and N(X) inside X prove the root unique in X; bounds rounded outward to {decimals} decimals"
            + (f"; missing: {', '.join(sorted(missing))}" if missing else "")
        ),
    )



# --------------------------------------------------------------------------- Section 5.2 from the certified extremes

F = Fraction
ATTAINED = F(1, 10**12)  # an extreme certified to lie this close to a bound it attains counts as meeting it (stated in the claims)
FAMILY_OF_BRANCH = {"S-": "face-", "R-": "edge-", "Q-": "Q-", "Q+": "Q+"}  # the family of points each branch of (27) names
DIGITS = 30


def _places(value: F, up: bool, places: int = 8) -> str:
    """`value` to `places` decimals, rounded up or down (an enclosure shown shorter stays an enclosure)."""
    scaled = value * 10**places
    n = -((-scaled.numerator) // scaled.denominator) if up else scaled.numerator // scaled.denominator
    sign, digits = ("-" if n < 0 else ""), str(abs(n)).rjust(places + 1, "0")
    return f"{sign}{digits[:-places]}.{digits[-places:]}"


def _shown(enclosure: dict) -> str:
    """'[lower, upper]' of a recorded enclosure to 8 decimals, rounded outward."""
    return f"[{_places(F(enclosure['lower']), up=False)}, {_places(F(enclosure['upper']), up=True)}]"


def _mp(x: object) -> mpmath.mpf:
    q = F(str(x))
    return mpmath.mpf(q.numerator) / q.denominator


def _value(expr: sp.Expr, point: dict) -> mpmath.mpf:
    return mpmath.mpf(str(sp.N(expr.subs({k: sp.Rational(str(v)) for k, v in point.items()}), DIGITS)))


def _curve_qq(rho_max: F) -> mpmath.mpf | None:
    """phi_QQ(rho_max): the rho_min on the printed curve (28b) for this rho_max (None off its domain)."""
    f = sp.lambdify(printed.rho_min, printed.EQ28B - sp.Rational(str(rho_max)) ** 2, "mpmath")
    with mpmath.workdps(DIGITS):
        lo, hi = mpmath.sqrt(mpmath.mpf(1) / 2) + mpmath.mpf(10) ** -12, 1 - mpmath.mpf(10) ** -12
        if f(lo) * f(hi) > 0:
            return None
        return mpmath.findroot(f, (lo, hi), solver="anderson")


def _curve_rq(rho_max: F) -> mpmath.mpf:
    """phi_RQ(rho_max) of the printed (30b): rho_min = sqrt of it."""
    return mpmath.sqrt(_value(printed.EQ30B, {printed.rho_max: rho_max}))


def _printed_27(rho_min: F, rho_max: F) -> str:
    """The branch of (27) the printed conditions pick: ]0, rho_SR], ]rho_SR, rho_RQ], ]rho_RQ, phi_QQ(rho_max)], ]phi_QQ, 1[."""
    c = printed.EQ27_CONSTANTS
    if rho_min <= F(c["rho_SR"]):
        return "S-"
    if rho_min <= F(c["rho_RQ"]):
        return "R-"
    qq = _curve_qq(rho_max)
    return "Q-" if qq is None or _mp(rho_min) <= qq else "Q+"


def _printed_29(rho_min: F, rho_max: F) -> str:
    """(29): R- for rho_max below phi_RQ at rho_min, i.e. rho_min <= phi_RQ(rho_max) on the curve (30b); Q+ otherwise."""
    return "R-" if _mp(rho_min) <= _curve_rq(rho_max) else "Q+"


def _certified_branch_max(entry: dict) -> str:
    fam = entry["mu_max"]["family"]
    return {"edge-": "R-", "Q+": "Q+"}.get(fam, fam)


def _r_point_inside(entry: dict, rho_min: F) -> bool:
    """Does the hull of the certified maximisers hold the R- point (rho_min, rho_min, rho_2) of eq. (20)?"""
    box = entry["mu_max"]["box"]
    if box is None:
        return False
    rho2 = _value(cp.other_joint_of_limit("R"), {cp.r: rho_min})
    return any(_mp(a) <= rho2 <= _mp(b) for a, b in box)


def _inside(entry: dict, value: mpmath.mpf) -> bool:
    return entry["upper"] is not None and _mp(entry["lower"]) <= value <= _mp(entry["upper"])


def _grid(sections: dict) -> list[tuple[F, F, dict]]:
    return [(F(g["rho_min"]), F(g["rho_max"]), g) for g in sections["grid"]]


def _section_claims(sections: dict) -> Iterator[Claim]:
    yield _switch_claim(sections)
    yield _shortfall_claim(sections["shortfall"])
    yield _values_claim(sections["at_constants"])
    yield _condition_27_claim(sections)
    yield _condition_29_claim(sections)
    yield _condition_31_claim(sections)
    yield _condition_33_claim(sections)
    yield _range_32_claim(sections)
    yield _symmetric_claim(sections["symmetric"])
    yield _strategy2_claim(sections["strategy2"])


def _switch_rows(sections: dict) -> list[str]:
    return [f"{s['below']} -> {s['above']}: rho_min in [{float(F(s['lower'])):.8f}, {float(F(s['upper'])):.8f}]" for s in sections["switches"]]


def _switch_claim(sections: dict) -> Claim:
    by = {(s["below"], s["above"]): s for s in sections["switches"]}
    face_edge, edge_q, q_q = by[("face-", "edge-")], by[("edge-", "Q-")], by[("Q-", "Q+")]
    c = printed.EQ27_CONSTANTS
    inside = {
        "rho_SR": F(face_edge["lower"]) <= F(c["rho_SR"]) <= F(face_edge["upper"]),
        "rho_RQ": F(edge_q["lower"]) <= F(c["rho_RQ"]) <= F(edge_q["upper"]),
    }
    qq = _curve_qq(F(q_q["rho_max"]))
    qq_inside = qq is not None and _mp(q_q["lower"]) <= qq <= _mp(q_q["upper"])
    rows = _switch_rows(sections)
    return verdict_from(
        "eq27-switches-certified",
        "5.2",
        "The true switch points of mu_min(rho_min) in (27): where the global minimiser leaves S-'s face, R-'s edge and Q-",
        f"vertical lines rho_SR = {c['rho_SR']}, rho_RQ = {c['rho_RQ']}; the curve phi_QQ (28) between Q- and Q+",
        "; ".join(rows),
        holds=all(inside.values()) and qq_inside,
        method="certified",
        corrected=(
            f"the minimiser is on the face rho_i = rho_min (its diagonal through S-) up to rho_min in [{face_edge['lower']}, "
            f"{face_edge['upper']}] (not rho_SR = {c['rho_SR']}), then on the edge rho_i = rho_j = rho_min (through R-) up to "
            f"[{edge_q['lower']}, {edge_q['upper']}] (not rho_RQ = {c['rho_RQ']}), then at Q- up to phi_QQ(rho_max), which the "
            f"certificate confirms (at rho_max = {q_q['rho_max']} the switch lies in [{float(F(q_q['lower'])):.8f}, "
            f"{float(F(q_q['upper'])):.8f}], holding phi_QQ = {mpmath.nstr(qq, 12) if qq is not None else '?'}: {qq_inside})"
        ),
        evidence=(
            f"at rho_max = {q_q['rho_max']}, bisection on rho_min with a certified global minimum of the smallest factor over the "
            f"whole W_rho at each step ({RECORD}): at the lower end of each enclosure every global minimiser lies in the first "
            "family, at the upper end in the second (the hull of the boxes that may hold it is within 1e-3 of that face, edge or "
            "vertex), so a switch lies in between. The families do not depend on rho_max >= 6/5 here: the minimisers lie below "
            f"rho = 0.46. Printed constants inside the enclosures: {inside}"
        ),
    )


def _shortfall_claim(f: dict) -> Claim:
    lower, upper = F(f["lower"]), F(f["upper"])
    return verdict_from(
        "eq27-shortfall-certified",
        "5.2",
        "The largest shortfall of the point formula (27) below the true mu_min",
        "(27) gives mu_min exactly (\"it has been proved\"): the smallest factor over the critical points S-, R-, Q-, Q+",
        f"max over rho_min in [{f['range'][0]}, {f['range'][1]}] of (point formula - mu_min) lies in [{float(lower):.8f}, "
        f"{float(upper):.8f}], the lower end attained at rho_min = {f['at']} (rho_max = {f['rho_max']})",
        holds=upper <= 0,
        method="certified",
        corrected=(
            f"the point formula exceeds the true mu_min by up to [{float(lower):.6f}, {float(upper):.6f}] on rho_min in "
            f"[{f['range'][0]}, {f['range'][1]}]: the minimum lies on the face or edge families, off the points S-, R-"
        ),
        evidence=(
            f"{RECORD}: on each of {f['cells']} cells [r1, r2] of the range, P(r) - mu_min(r) <= max of P over the cell (Taylor "
            "models of the generated point formulas) - certified lower bound of mu_min(r1), since W_rho shrinks as rho_min grows; "
            "cells split where the bound was largest; the lower end is P at a cut minus the upper end of the certified mu_min there"
            + ("" if f["complete"] else "; the refinement budget ran out before the width goal")
        ),
    )


def _values_claim(entries: list[dict]) -> Claim:
    c = printed.EQ27_CONSTANTS
    rows, ok = [], True
    for e in entries:
        key = {"rho_SR": "mu_min_at_rho_SR", "rho_RQ": "mu_min_at_rho_RQ"}[e["name"]]
        value = F(c[key])
        half = F(1, 2 * 10 ** len(c[key].split(".")[1]))
        agrees = F(e["lower"]) - half <= value <= F(e["upper"]) + half
        ok &= agrees
        rows.append(f"mu_min({e['name']}) in [{float(F(e['lower'])):.8f}, {float(F(e['upper'])):.8f}] (printed {c[key]}: {agrees})")
    return verdict_from(
        "eq27-values-certified",
        "5.2",
        "The transmission factors printed at the switch lines: mu_min(rho_SR) = 0.3232, mu_min(rho_RQ) = 0.4210",
        f"mu_min(rho_SR) = {c['mu_min_at_rho_SR']}, mu_min(rho_RQ) = {c['mu_min_at_rho_RQ']}",
        "; ".join(rows),
        holds=ok,
        method="certified",
        corrected="; ".join(rows) + ": the printed values are the point formulas at S-, R-, not the global minima",
        evidence=(
            f"{RECORD}: mu_min is non-decreasing in rho_min, so at the constant it lies between the certified minima at rationals "
            "just below and above the constant's certified enclosure (rho_max = 6/5)"
        ),
    )


def _condition_rows(points: list[tuple[F, F, str, str]]) -> tuple[list[str], list[str]]:
    agree = [f"({float(a):.4g}, {float(b):.4g})" for a, b, p, t in points if p == t]
    disagree = [f"({float(a):.4g}, {float(b):.4g}): printed {p}, certified {t}" for a, b, p, t in points if p != t]
    return agree, disagree


def _condition_27_claim(sections: dict) -> Claim:
    points = []
    for a, b, g in _grid(sections):
        certified = {v: k for k, v in FAMILY_OF_BRANCH.items()}.get(g["mu_min"]["family"], g["mu_min"]["family"])
        points.append((a, b, _printed_27(a, b), certified))
    agree, disagree = _condition_rows(points)
    return verdict_from(
        "eq27-condition-certified",
        "5.2",
        "The branch conditions of (27), checked against certified global minima",
        "; ".join(f"{k} for rho_min in {v}" for k, v in printed.EQ27_REGIONS.items()),
        f"the printed conditions pick the family of the certified minimiser at {len(agree)} of {len(points)} grid points",
        holds=not disagree,
        method="certified",
        corrected="the conditions with the certified switch points (claim eq27-switches-certified): " + "; ".join(_switch_rows(sections)),
        evidence=(
            f"{RECORD}: at each grid point the family of every global minimiser (S-: the face rho_i = rho_min, R-: the edge "
            "rho_i = rho_j = rho_min, Q-, Q+), from the certified hull; printed constants and the curve (28b). Disagreements: "
            + ("; ".join(disagree) or "none") + ". Agreements: " + ", ".join(agree)
        ),
    )


def _condition_29_claim(sections: dict) -> Claim:
    points, values = [], []
    for a, b, g in _grid(sections):
        if g["mu_max"]["upper"] is None:
            continue
        certified = _certified_branch_max(g)
        points.append((a, b, _printed_29(a, b), certified))
        mus = gi.point_mu()
        closed = {"R-": _value(mus["R- max"], {gi.rho_min: a}), "Q+": _value(mus["Q+ max"], {gi.rho_max: b})}
        values.append(_inside(g["mu_max"], closed[certified]) if certified in closed else False)
        if certified == "R-":
            values[-1] &= _r_point_inside(g, a)
    agree, disagree = _condition_rows(points)
    return verdict_from(
        "eq29-condition-certified",
        "5.2",
        "The branch condition of (29), checked against certified global maxima",
        "mu_max = 1/lambda_1(R-) for rho_max in ]1, phi_RQ(rho_min)], 1/lambda_1(Q+) above",
        f"the printed condition picks the certified maximiser at {len(agree)} of {len(points)} grid points; the closed form of "
        f"that point lies in the certified enclosure (and the hull holds the R- point of (20)) at {sum(values)} of {len(values)}",
        holds=not disagree and all(values),
        method="certified",
        evidence=(
            f"{RECORD}: the family of every global maximiser of the largest factor from the certified hull (R-: the edge "
            "rho_i = rho_j = rho_min, Q+: the vertex), against the side of the printed curve (30b). Disagreements: "
            + ("; ".join(disagree) or "none") + ". Agreements: " + ", ".join(agree)
        ),
    )


def _condition_31_claim(sections: dict) -> Claim:
    """(31) as printed: first line (Q-) if rho_max >= phi_QQ(rho_max), which always holds (phi_QQ <= 1 <= rho_max)."""
    points = []
    for a, b, g in _grid(sections):
        fam = g["mu_min"]["family"]
        if a < F(1, 2) or fam not in ("Q-", "Q+"):
            continue  # (31) is stated near the isotropic point, where the minimum is at Q- or Q+
        qq = _curve_qq(b)
        literal = "Q-" if qq is None or _mp(b) >= qq else "Q+"
        corrected = "Q-" if qq is None or _mp(a) <= qq else "Q+"
        points.append((a, b, literal, fam, corrected))
    agree, disagree = _condition_rows([(a, b, p, t) for a, b, p, t, _ in points])
    fixed = all(c == t for *_, t, c in points)
    return verdict_from(
        "eq31-condition-certified",
        "5.2",
        "The branch condition of (31), checked against certified global minima near the isotropic point",
        "first line (Q-) if rho_max >= phi_QQ(rho_max), second (Q+) otherwise",
        f"as printed (always the first line) it picks the certified minimiser at {len(agree)} of {len(points)} grid points "
        "with rho_min >= 1/2",
        holds=not disagree,
        method="certified",
        corrected=(f"first line (Q-) if rho_min <= phi_QQ(rho_max), second (Q+) otherwise: right at all {len(points)} points" if fixed else None),
        evidence=f"{RECORD}: certified families; printed curve (28b). Disagreements: " + ("; ".join(disagree) or "none"),
    )


def _condition_33_claim(sections: dict) -> Claim:
    """(33): first line (Q+) if rho_min <= phi_RQ(rho_max), second (R-) otherwise."""
    points = []
    for a, b, g in _grid(sections):
        if g["mu_max"]["upper"] is None:
            continue
        printed_branch = "Q+" if _mp(a) <= _curve_rq(b) else "R-"
        points.append((a, b, printed_branch, _certified_branch_max(g)))
    agree, disagree = _condition_rows(points)
    reversed_right = all(({"Q+": "R-", "R-": "Q+"}.get(p) == t) for _, _, p, t in points)
    return verdict_from(
        "eq33-condition-certified",
        "5.2",
        "The branch condition of (33), checked against certified global maxima",
        "first line (Q+) if rho_min <= phi_RQ(rho_max), second (R-) otherwise",
        f"the printed condition picks the certified maximiser at {len(agree)} of {len(points)} grid points",
        holds=not disagree,
        method="certified",
        corrected=(
            f"first line (Q+) if rho_min >= phi_RQ(rho_max), second (R-) otherwise: the printed inequality is reversed (right at all "
            f"{len(points)} points)" if reversed_right else None
        ),
        evidence=f"{RECORD}: certified families of the maximisers against the side of the curve (30b). Disagreements: " + ("; ".join(disagree) or "none"),
    )


def _range_32_claim(sections: dict) -> Claim:
    """(32) 'provided that mu_min >= mu(rho_SR) ~ 0.32': the Q- line needs the minimiser at Q-, i.e. rho_min above the switch."""
    by = {(s["below"], s["above"]): s for s in sections["switches"]}
    edge_q = by[("edge-", "Q-")]
    q_value = gi.point_mu()["Q-"]
    at_switch = _value(q_value, {gi.rho_min: F(edge_q["lower"])})
    certified = edge_q["at_lower"]
    fails = _mp(certified["upper"]) < at_switch  # W_rho of the (32) limit for mu^0 = the Q- value has mu_min below mu^0
    threshold = _value(q_value, {gi.rho_min: F(edge_q["upper"])})
    return verdict_from(
        "eq32-range-certified",
        "5.2",
        "The range of (32): the joint limits for mu_min >= mu^0, provided that mu_min >= mu(rho_SR) ~ 0.32",
        "Q-: rho_min >= (3mu - 1)/sqrt(6mu^2 - 4mu + 2), valid for mu^0 >= mu(rho_SR) ~ 0.32",
        f"at mu^0 = {mpmath.nstr(at_switch, 10)} the Q- limit of (32) is rho_min = {float(F(edge_q['lower'])):.8f}, where the "
        f"certified mu_min is at most {float(F(certified['upper'])):.10f} < mu^0 (the minimiser is on the edge through R-)",
        holds=not fails,
        method="certified",
        corrected=f"the Q- line of (32) holds for mu^0 >= {mpmath.nstr(threshold, 8)} (the Q- factor at the certified switch "
        "edge -> Q-, claim eq27-switches-certified), not from 0.32",
        evidence=f"{RECORD}: certified global minimum at the lower end of the enclosure of the edge -> Q- switch (rho_max = {edge_q['rho_max']})",
    )


def _symmetric_claim(entries: list[dict]) -> Claim:
    rows, ok = [], True
    star = gi.constants()["mu_star"][0]
    for e in entries:
        mu = F(e["mu"])
        low, high = e["mu_min"], e["mu_max"]
        # the bounds are attained (at Q+, and at Q- above mu*), so equality with them is not provable by enclosures: within
        # means inside [mu, 1/mu] widened by ATTAINED (the record's outward rounding to 15 decimals alone adds 1e-15)
        within = F(low["lower"]) >= mu - ATTAINED and high["upper"] is not None and F(high["upper"]) <= 1 / mu + ATTAINED
        near = F(high["upper"]) - 1 / mu < F(1, 10**6) if high["upper"] is not None else False  # 1/mu attained
        pair = "(Q+, Q-)" if _mp(mu) >= star else "(Q+, R-)"
        binding_low = low["family"] == "Q-" and F(low["lower"]) - mu < F(1, 10**6)
        binds = near and (binding_low if _mp(mu) >= star else F(low["lower"]) > mu)
        ok &= within and binds
        rows.append(
            f"mu = {mu}: W_rho of (36) has mu_min in {_shown(low)} ({low['family']}), "
            f"mu_max <= {_places(F(high['upper']), up=True)} ({high['family']}): within [mu, 1/mu] {within}, {pair} binding {binds}"
        )
    return verdict_from(
        "eq36-certified",
        "5.2",
        "The symmetric limits (36) keep W_rho within [mu, 1/mu], with the critical pair (Q+, Q-) for mu >= mu*, (Q+, R-) below",
        "only two combinations of critical points: (Q+, Q-) if mu >= mu* and (Q+, R-) if mu < mu*; joint limits (36a), (36b)",
        "; ".join(rows),
        holds=ok,
        method="certified",
        evidence=(
            f"{RECORD}: the limits of (36) from the generated bounds, rounded inward to rationals, and certified mu_min, mu_max over "
            "their W_rho; 'within' = inside [mu, 1/mu] up to 1e-12 (the bounds are attained, so an enclosure cannot prove equality); "
            "'binding' = the bound 1/mu reached by mu_max within 1e-6 and, for mu >= mu*, mu reached by mu_min at Q- "
            "(below mu*, mu_min stays above mu)"
        ),
    )


def _strategy2_claim(entries: list[dict]) -> Claim:
    rows, ok = [], True
    star = gi.constants()["mu_star"][0]
    for e in entries:
        mu = F(e["mu"])
        high = e["mu_max"]
        exceeds = high["upper"] is None or F(high["lower"]) > 1 / mu
        within = high["upper"] is not None and F(high["upper"]) <= 1 / mu + F(1, 10**9) and F(e["mu_min"]["lower"]) >= mu - F(1, 10**9)
        expected_exceeds = _mp(mu) < star
        ok &= exceeds if expected_exceeds else within
        rows.append(f"mu = {mu}: mu(W_rho) up to {_shown(high)} vs 1/mu = {float(1 / mu):.8f}")
    return verdict_from(
        "sec5.3-strategy2-certified",
        "5.3",
        "Strategy 2: the W_rho of the Q-axis vertices Q+, Q- leaves [mu, 1/mu] exactly when mu < mu* ~ 0.54",
        "the rho-bounded workspace defined by Q+, Q- does not satisfy the bounds [mu, 1/mu] if mu < mu* ~ 0.54 (Table 3: if mu < 0.54)",
        "; ".join(rows),
        holds=ok,
        method="certified",
        evidence=(
            f"{RECORD}: strategy 2's unit joint limits as the runtime computes them (binary64, exact), certified extremes over W_rho; "
            f"below mu* = {mpmath.nstr(star, 10)} the certified mu_max exceeds 1/mu, above it stays within (up to 1e-9, the design's "
            "rounding)"
        ),
    )




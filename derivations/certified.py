"""Claims proved by rigorous enclosure, read from the checked-in derivations/certificates.json.

The certificates are computed by python-flint's arb ball arithmetic in the runtime
(`orthoglide certify --record derivations/certificates.json`, about 30 s); the derivations only
read them, so `python -m derivations [--check]` stays fast and never reruns a branch and bound
(the test suite and CI re-verify the recorded leaves with `orthoglide certify --check`). Verdicts are
computed here from the certificate content: the constants against the derivations' own 75-digit
values, the propositions from their leaves and their undecided and refuted boxes.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from fractions import Fraction
from functools import cache
from pathlib import Path

import mpmath

from . import global_indices as gi
from .claims import CONFIRMED, NOT_REPRODUCED, PENDING, Claim, verdict_from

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


def proposition_claim(kind: str, section: str, title: str, paper: str, sampled_holds: bool, sampled: str) -> Claim:
    """The claim of Proposition 1, 2 or the Corollary: its certificate (derivations/certificates.json), then the sampling.

    Confirmed, with the domain named, when the certificate covers its mu range with no undecided or refuted box
    (and the sampling agrees); a certified counterexample makes it not reproduced; undecided boxes leave it pending.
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
        verdict, where = PENDING, None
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
            return "singular, G > 1 at rho = (" + ", ".join(f"{float(Fraction(v)):.6f}" for v in r["singular_point"]) + ")"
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
            f"arb branch and bound ({RECORD}) over the unit joint boxes of mu = 1/2, widened by 1e-12: G = (sum rho^2 - 4)"
            "(sum rho^-2) < 1 (the region R_L of eq. (4), where det J^-1 != 0) on every box, boxes beyond the software limit "
            "dropped; a singular set is shown by a point of the set where a ball evaluation proves G > 1 (strategy 1: the corner "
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
            "arb_series; 0 not in f'(X) and N(X) inside X prove the root unique in X; bounds rounded outward to 60 decimals"
            + (f"; missing: {', '.join(sorted(missing))}" if missing else "")
        ),
    )

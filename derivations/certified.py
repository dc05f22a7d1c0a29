"""Claims proved by rigorous enclosure, read from the checked-in derivations/certificates.json.

The certificates are computed by python-flint's arb ball arithmetic in the runtime
(`orthoglide certify --record derivations/certificates.json`, about 30 s); the derivations only
read them, so `python -m derivations [--check]` stays fast and never reruns a branch and bound
(tests/test_certify.py reruns it at the recorded settings). Verdicts are computed here from the
certificate content: the constants against the derivations' own 75-digit values, the
propositions from the counts of certified, relaxed, undecided and refuted boxes.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from fractions import Fraction
from pathlib import Path

import mpmath

from . import global_indices as gi
from .claims import Claim, verdict_from

SOURCE = Path(__file__).resolve().parent / "certificates.json"
WIDTH = Fraction(1, 10**40)
RECORD = "orthoglide certify --record derivations/certificates.json"
TITLES = {
    "prop1": ("5.3", "Proposition 1 by branch and bound: transmission factors in [mu, 1/mu] over the cube with vertices Q+, Q-"),
    "corollary": ("5.3", "Corollary by branch and bound: transmission factors in [mu, 1/mu] over the cube with vertices Q*+, Q-"),
}


def claims() -> Iterator[Claim]:
    data = json.loads(SOURCE.read_text(encoding="utf-8"))
    yield _constants_claim(data["constants"])
    for kind in ("prop1", "corollary"):
        yield _box_claim(kind, data[kind])
    yield _singularity_claim(data["singularity"])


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


def _box_claim(kind: str, c: dict) -> Claim:
    section, title = TITLES[kind]
    not_certified = len(c["relaxed"]) + len(c["undecided"])
    lo, hi = c["mu_range"]
    eps = c["epsilon"]
    where = (
        f"mu in [{lo}, {hi}] minus {not_certified} boxes at the smallest size (depth {c['max_depth']}), all listed in "
        f"derivations/certificates.json; by nearest cube vertex in t: {c['uncertified_by_nearest_vertex']}; of them "
        f"{len(c['relaxed'])} are certified with the bounds relaxed to [(1 - {eps}) mu, 1/((1 - {eps}) mu)]"
    )
    return verdict_from(
        f"{kind}-certified",
        section,
        title,
        "transmission factors in [mu, 1/mu] throughout the cube, 0 < mu < 1",
        f"{c['certified']} boxes of (mu, t) certified: M - mu^2 I and mu^-2 I - M positive definite (leading minors > 0), "
        f"M = J^-1 J^-T; {len(c['refuted'])} refuted, {len(c['undecided'])} undecided, {len(c['relaxed'])} relaxed",
        holds=c["holds"] and not c["refuted"],
        holds_on=where if not c["refuted"] else None,
        method="certified",
        evidence=(
            f"branch and bound ({RECORD}) over (mu, t), p = p_min(mu) + t (p_max(mu) - p_min(mu)), t in [0, 1]^3, restricted "
            f"to t_x <= t_y <= t_z (permutation symmetry); {c['mu_cells']} initial mu cells, centred form in mu; "
            f"{c['boxes_processed']} boxes processed, depth {c['depth']}. The bound is attained at Q+ (and Q-), so boxes touching "
            "them cannot be decided strictly; a box is refuted when its centre or a Q vertex in it certainly violates the bounds"
        ),
    )
